/* src/cli/cli_plot.c -- gnuplot driver (see cli_plot.h).
 *
 * The script is written into the PNG's directory and gnuplot is run there,
 * so data files in that directory are referred to by their base name: the
 * folder (results/, say) can be moved and the script still redraws it. */
#include "cli_plot.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#define CLI_PLOT_PATH_MAX 4096

/* Quote s for /bin/sh: wrap in '...', each ' becomes '\''. */
static int shell_quote(char *out, size_t len, const char *s) {
  size_t k = 0;
  if (len < 3) return -1;
  out[k++] = '\'';
  for (; *s; s++) {
    if (*s == '\'') {
      if (k + 5 >= len) return -1;
      memcpy(out + k, "'\\''", 4);
      k += 4;
    } else {
      if (k + 2 >= len) return -1;
      out[k++] = *s;
    }
  }
  out[k++] = '\'';
  out[k] = '\0';
  return 0;
}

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
  /* vesflow passes -e "outfile='<temporary>'" and renames the image on
   * success; run by hand the script writes the final name. */
  fprintf(fp, "if (!exists('outfile')) outfile = ");
  cli_plot_gp_string(fp, png_path + dlen);
  fprintf(fp, "\nset output outfile\n");
  fprintf(fp, "set datafile commentschars '#'\nset datafile separator '\\t'\n");
}

/* cd <dir> && gnuplot -e "outfile='<tmp>'" <script>, all names relative. */
static int run_gnuplot(const char *png_path, size_t dlen, const char *script,
                       const char *png_tmp, char *err, size_t errlen) {
  char dir[CLI_PLOT_PATH_MAX], assign[CLI_PLOT_PATH_MAX];
  char q_dir[2 * CLI_PLOT_PATH_MAX], q_assign[2 * CLI_PLOT_PATH_MAX];
  char q_script[2 * CLI_PLOT_PATH_MAX], cmd[7 * CLI_PLOT_PATH_MAX];
  snprintf(dir, sizeof dir, "%.*s", (int)(dlen ? dlen : 2),
           dlen ? png_path : "./");
  snprintf(assign, sizeof assign, "outfile='%s'", png_tmp + dlen);
  if (shell_quote(q_dir, sizeof q_dir, dir) != 0 ||
      shell_quote(q_assign, sizeof q_assign, assign) != 0 ||
      shell_quote(q_script, sizeof q_script, script + dlen) != 0) {
    snprintf(err, errlen, "plot path too long");
    return -1;
  }
  snprintf(cmd, sizeof cmd, "cd %s && gnuplot -e %s %s", q_dir, q_assign,
           q_script);
  if (system(cmd) != 0) {
    snprintf(err, errlen, "gnuplot failed on '%s' (its message is above)",
             script);
    return -1;
  }
  return 0;
}

int cli_plot_render(const char *png_path, cli_plot_script_fn write,
                    const void *ctx, char *err, size_t errlen) {
  char script[CLI_PLOT_PATH_MAX], png_tmp[CLI_PLOT_PATH_MAX];
  struct stat st;
  size_t dlen = cli_plot_dir_len(png_path);
  size_t stem = strlen(png_path);
  if (strchr(png_path, '\'') || stem + 32 > CLI_PLOT_PATH_MAX) {
    snprintf(err, errlen, "bad plot request for '%s'", png_path);
    return -1;
  }
  if (!gnuplot_available()) {
    snprintf(err, errlen, "gnuplot not found in PATH (install gnuplot-nox, "
                          "e.g. bash scripts/install-deps.sh)");
    return -1;
  }
  if (stem > 4 && strcmp(png_path + stem - 4, ".png") == 0) stem -= 4;
  snprintf(script, sizeof script, "%.*s.gp", (int)stem, png_path);
  snprintf(png_tmp, sizeof png_tmp, "%s.tmp.%ld", png_path, (long)getpid());
  FILE *fp = fopen(script, "w");
  if (!fp) {
    snprintf(err, errlen, "cannot write '%s': %s", script, strerror(errno));
    return -1;
  }
  write(fp, dlen, has_pngcairo(), ctx);
  int failed = ferror(fp) != 0;
  failed |= fclose(fp) != 0;
  if (failed) {
    snprintf(err, errlen, "write error on '%s'", script);
    return -1;
  }
  if (run_gnuplot(png_path, dlen, script, png_tmp, err, errlen) != 0) {
    unlink(png_tmp);
    return -1;
  }
  if (stat(png_tmp, &st) != 0 || st.st_size == 0 ||
      rename(png_tmp, png_path) != 0) {
    snprintf(err, errlen, "gnuplot did not produce '%s'", png_path);
    unlink(png_tmp);
    return -1;
  }
  return 0;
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
