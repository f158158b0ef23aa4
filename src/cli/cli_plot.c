/* src/cli/cli_plot.c -- gnuplot driver (see cli_plot.h).
 *
 * The script is written into the PNG's directory and gnuplot is run there,
 * so data files in that directory are referred to by their base name: the
 * folder (results/, say) can be moved and the script still redraws it. */
#include "cli_plot.h"

#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include "cli_output.h"

void cli_plot_gp_string(FILE *fp, const char *s) {
  fputc('\'', fp);
  for (; *s; s++) {
    if (*s == '\'') fputc('\'', fp);
    fputc(*s, fp);
  }
  fputc('\'', fp);
}

static int gnuplot_available(void) {
  return system("command -v gnuplot >/dev/null 2>&1") == 0;
}

static int has_pngcairo(void) {
  return system("gnuplot -e 'set terminal pngcairo' >/dev/null 2>&1") == 0;
}

size_t cli_plot_dir_len(const char *path) {
  const char *slash = strrchr(path, '/');
  return slash ? (size_t)(slash - path + 1) : 0;
}

const char *cli_plot_seen_from(const char *path, const char *png, size_t dlen) {
  if (cli_plot_dir_len(path) == dlen && strncmp(path, png, dlen) == 0)
    return path + dlen;
  if (path[0] == '/') return path;
  return NULL;
}

void cli_plot_preamble(FILE *fp, const char *png_path, size_t dlen,
                       int cairo, int width, int height) {
  fprintf(fp, "# written by vesflow; `cd` here and run `gnuplot <this file>`"
              " to redraw\n");
  fprintf(fp, "set encoding utf8\n");
  /* enhanced text: labels may use _{sub} and ^{sup} (cli_plot.h) */
  fprintf(fp, "set terminal %s enhanced size %d,%d%s\n",
          cairo ? "pngcairo" : "png", width > 0 ? width : 900,
          height > 0 ? height : 600, cairo ? " font 'Sans,13'" : "");
  /* vesflow sets outfile = '-' and takes the image from gnuplot's standard
   * output (cli_output.h decides where it goes); run by hand the script
   * writes the final name. */
  fprintf(fp, "if (!exists('outfile')) outfile = ");
  cli_plot_gp_string(fp, png_path + dlen);
  fprintf(fp, "\nif (outfile eq '-') { set output } else { set output outfile }\n");
  fprintf(fp, "set datafile commentschars '#'\nset datafile separator '\\t'\n");
}

/* The script's text, built in memory so that it can go both to the .gp
 * output (whatever that is) and to gnuplot's standard input. */
static char *script_text(cli_plot_script_fn write, const void *ctx,
                         size_t dlen, size_t *len) {
  char *text = NULL;
  FILE *fp = open_memstream(&text, len);
  if (!fp) return NULL;
  fprintf(fp, "outfile = '-'\n"); /* seen by gnuplot, not in the .gp */
  write(fp, dlen, has_pngcairo(), ctx);
  if (fclose(fp) != 0) {
    free(text);
    return NULL;
  }
  return text;
}

/* Child side: cd to the PNG's directory (data are named relative to it),
 * script on stdin, image on stdout. */
static void exec_gnuplot(const char *dir, int script_fd, int png_fd) {
  cli_output_forget_temporaries();
  if (chdir(dir) != 0 || dup2(script_fd, STDIN_FILENO) < 0 ||
      dup2(png_fd, STDOUT_FILENO) < 0)
    _exit(127);
  execlp("gnuplot", "gnuplot", (char *)NULL);
  _exit(127);
}

/* Write all of text to fd, with SIGPIPE ignored meanwhile (gnuplot may stop
 * reading on an error; its exit status says so). */
static void feed(int fd, const char *text, size_t len) {
  struct sigaction ign, old;
  memset(&ign, 0, sizeof ign);
  ign.sa_handler = SIG_IGN;
  sigemptyset(&ign.sa_mask);
  sigaction(SIGPIPE, &ign, &old);
  while (len > 0) {
    ssize_t k = write(fd, text, len);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) break;
    text += k;
    len -= (size_t)k;
  }
  sigaction(SIGPIPE, &old, NULL);
}

/* gnuplot reading text, in directory dir, its image going to png_fd.
 * Signals are blocked across fork so that the child cannot run the
 * parent's handler before it forgot the parent's temporaries. */
static int run_gnuplot(const char *dir, const char *text, size_t len,
                       int png_fd) {
  int pipefd[2], status = -1;
  sigset_t all, old;
  if (pipe(pipefd) != 0) return -1;
  sigfillset(&all);
  sigprocmask(SIG_BLOCK, &all, &old);
  pid_t pid = fork();
  if (pid == 0) {
    close(pipefd[1]);
    sigprocmask(SIG_SETMASK, &old, NULL);
    exec_gnuplot(dir, pipefd[0], png_fd);
  }
  sigprocmask(SIG_SETMASK, &old, NULL);
  close(pipefd[0]);
  if (pid > 0) feed(pipefd[1], text, len);
  close(pipefd[1]);
  while (pid > 0 && waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return pid > 0 && WIFEXITED(status) && WEXITSTATUS(status) == 0 ? 0 : -1;
}

/* <stem>.gp next to <stem>.png (newly allocated). */
static char *script_path(const char *png_path) {
  size_t stem = strlen(png_path);
  if (stem > 4 && strcmp(png_path + stem - 4, ".png") == 0) stem -= 4;
  char *p = malloc(stem + 4);
  if (p) {
    memcpy(p, png_path, stem);
    memcpy(p + stem, ".gp", 4);
  }
  return p;
}

/* Write the script (minus its first line, which only gnuplot sees). */
static int write_script(const char *path, const char *text, size_t len,
                        char *err, size_t errlen) {
  const char *body = memchr(text, '\n', len);
  body = body ? body + 1 : text + len;
  cli_output *out = cli_output_open(path, err, errlen);
  if (!out) return -1;
  if (cli_output_write(out, body, len - (size_t)(body - text)) != 0) {
    /* the commit below reports the error and removes the temporary */
  }
  return cli_output_commit(out, err, errlen);
}

/* The image: gnuplot into png (a temporary or the stream), then the
 * script, then the image committed: a failed gnuplot run leaves neither
 * (a regular file's old contents stay). */
static int render_image(cli_output *png, const char *png_path, size_t dlen,
                        const char *script, const char *text, size_t len,
                        char *err, size_t errlen) {
  char *dir = dlen ? strndup(png_path, dlen) : strdup(".");
  int fd = cli_output_fd(png);
  int r = dir && fd >= 0 ? run_gnuplot(dir, text, len, fd) : -1;
  free(dir);
  if (r != 0) {
    snprintf(err, errlen, "gnuplot failed on '%s' (its message is above)",
             png_path);
    cli_output_discard(png);
    return -1;
  }
  if (!cli_output_is_stream(png) && cli_output_size(png) <= 0) {
    snprintf(err, errlen, "gnuplot did not produce '%s'", png_path);
    cli_output_discard(png);
    return -1;
  }
  if (write_script(script, text, len, err, errlen) != 0) {
    cli_output_discard(png);
    return -1;
  }
  return cli_output_commit(png, err, errlen);
}

int cli_plot_render(const char *png_path, cli_plot_script_fn write,
                    const void *ctx, char *err, size_t errlen) {
  size_t dlen = cli_plot_dir_len(png_path), len = 0;
  if (!gnuplot_available()) {
    snprintf(err, errlen, "gnuplot not found in PATH (install gnuplot-nox, "
                          "e.g. bash scripts/install-deps.sh)");
    return -1;
  }
  char *script = script_path(png_path);
  char *text = script ? script_text(write, ctx, dlen, &len) : NULL;
  cli_output *png = text ? cli_output_open(png_path, err, errlen) : NULL;
  int r = -1;
  if (!text) snprintf(err, errlen, "out of memory");
  else if (png)
    r = render_image(png, png_path, dlen, script, text, len, err, errlen);
  free(script);
  free(text);
  return r;
}

void cli_plot_labels(FILE *fp, const char *title, const char *xlabel,
                     const char *ylabel) {
  if (title) {
    fprintf(fp, "set title ");
    cli_plot_gp_string(fp, title);
    fputc('\n', fp);
  }
  fprintf(fp, "set xlabel ");
  cli_plot_gp_string(fp, xlabel ? xlabel : "");
  fprintf(fp, "\nset ylabel ");
  cli_plot_gp_string(fp, ylabel ? ylabel : "");
  fputc('\n', fp);
}

/* ---- cli_plot_png: plain line plots ------------------------------------- */

typedef struct {
  const cli_plot_spec *spec;
  const cli_plot_series *series;
  size_t nseries;
} line_plot;

static void write_line_plot(FILE *fp, size_t dlen, int cairo, const void *ctx) {
  const line_plot *lp = ctx;
  const cli_plot_spec *spec = lp->spec;
  cli_plot_preamble(fp, spec->png_path, dlen, cairo, spec->width, spec->height);
  cli_plot_labels(fp, spec->title, spec->xlabel, spec->ylabel);
  fprintf(fp, "set key top right box opaque\nset grid\n");
  fprintf(fp, "plot ");
  for (size_t i = 0; i < lp->nseries; i++) {
    const cli_plot_series *sr = &lp->series[i];
    cli_plot_gp_string(fp, cli_plot_seen_from(sr->data_path, spec->png_path, dlen));
    fprintf(fp, " using %s:%s with lines lw 2 title ", sr->x_expr, sr->y_expr);
    cli_plot_gp_string(fp, sr->title ? sr->title : "");
    fprintf(fp, "%s", i + 1 < lp->nseries ? ", \\\n     " : "\n");
  }
  fprintf(fp, "set output\n");
}

int cli_plot_png(const cli_plot_spec *spec, const cli_plot_series *series,
                 size_t nseries, char *err, size_t errlen) {
  size_t dlen = cli_plot_dir_len(spec->png_path);
  if (nseries == 0) {
    snprintf(err, errlen, "bad plot request for '%s'", spec->png_path);
    return -1;
  }
  /* every name that goes into the script must be expressible there */
  for (size_t i = 0; i < nseries; i++) {
    if (!cli_plot_seen_from(series[i].data_path, spec->png_path, dlen)) {
      snprintf(err, errlen, "plot data '%s' must be in the PNG's directory "
                            "or absolute", series[i].data_path);
      return -1;
    }
  }
  line_plot lp = {spec, series, nseries};
  return cli_plot_render(spec->png_path, write_line_plot, &lp, err, errlen);
}

/* ---- reading a table's header ---------------------------------------------- */

int cli_plot_tsv_column(const char *path, const char *name) {
  FILE *fp = fopen(path, "r");
  char *line = NULL;
  size_t cap = 0;
  int found = 0;
  while (fp && !found && getline(&line, &cap, fp) > 0 && line[0] == '#') {
    if (strncmp(line, "# columns:\t", 11) != 0) continue;
    int k = 0;
    for (char *f = strtok(line + 11, "\t\r\n"); f && !found; f = strtok(NULL, "\t\r\n")) {
      k++;
      if (strcmp(f, name) == 0) found = k;
    }
    break;
  }
  free(line);
  if (fp) fclose(fp);
  return found;
}

void cli_plot_log_tics(FILE *fp, char axis) {
  fprintf(fp, "set %ctics add (", axis);
  for (int e = -3; e <= 5; e++)
    fprintf(fp, "%s'%g' %g, '%g' %g", e > -3 ? ", " : "", 2 * pow(10, e), 2 * pow(10, e),
            5 * pow(10, e), 5 * pow(10, e));
  fprintf(fp, ")\n");
}
