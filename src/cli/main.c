/* src/cli/main.c -- `vesflow <command> [options]`: the command table and
 * the dispatcher.  To add a command: one entry below + one file
 * src/cli/cmd_<name>.c (declare its function in cli.h). */
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "vesflow/version.h"

static const cli_command commands[] = {
    {"shape", "the fixed-V* shape family as a table: axes, bending energy, "
              "Keller-Skalak factors",
     "--vstar V [--f3 deviatoric|full] [--points N] [--eta-in X] "
     "[--eta-mb Y] [-o FILE]",
     NULL, cli_cmd_shape},
};
static const size_t ncommands = sizeof commands / sizeof commands[0];

static void print_usage(FILE *fp) {
  fprintf(fp,
          "usage: vesflow <command> [options]\n"
          "       vesflow <command> --help\n"
          "       vesflow --help | --version\n\n"
          "Bifurcation and stability analysis of fluid vesicles in shear flow\n"
          "(Noguchi & Gompper, PRL 98, 128103 (2007)).\n\ncommands:\n");
  for (size_t i = 0; i < ncommands; i++)
    fprintf(fp, "  %-14s %s\n", commands[i].name, commands[i].summary);
  fprintf(fp, "\nTables are TSV on stdout or -o FILE: '#' header lines with "
              "the version,\nevery parameter and '# columns:' names, then "
              "tab-separated rows.\n"
              "exit status: 0 success, 1 numerical failure (partial output "
              "kept),\n             2 bad input (nothing written)\n");
}

int main(int argc, char **argv) {
  if (argc < 2) {
    print_usage(stderr);
    return CLI_EXIT_USAGE;
  }
  if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0 ||
      strcmp(argv[1], "help") == 0) {
    print_usage(stdout);
    return CLI_EXIT_OK;
  }
  if (strcmp(argv[1], "--version") == 0) {
    printf("vesflow %s\n", VESFLOW_VERSION);
    return CLI_EXIT_OK;
  }
  for (size_t i = 0; i < ncommands; i++)
    if (strcmp(argv[1], commands[i].name) == 0)
      return commands[i].fn(&commands[i], argc - 1, argv + 1);
  fprintf(stderr, "vesflow: unknown command '%s' (see 'vesflow --help')\n",
          argv[1]);
  return CLI_EXIT_USAGE;
}
