/* src/cli/cli_figplot.c -- styled gnuplot figures (cli_figplot.h). */
#include "cli_figplot.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#define FIGPLOT_PATH_MAX 4096

/* Quote s for /bin/sh: '...' with each ' written '\''. */
static int sh_quote(char *out, size_t len, const char *s) {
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

/* s as a gnuplot single-quoted string ('' stands for '). */
static void gp_quoted(FILE *fp, const char *s) {
  fputc('\'', fp);
  for (; *s; s++) {
    if (*s == '\'') fputc('\'', fp);
    fputc(*s, fp);
  }
  fputc('\'', fp);
}

static size_t dir_part(const char *path) {
  const char *slash = strrchr(path, '/');
  return slash ? (size_t)(slash - path + 1) : 0;
}

/* The data path as seen from the PNG's directory (NULL: not expressible). */
static const char *relative_to(const char *path, const char *png,
                               size_t dlen) {
  if (dir_part(path) == dlen && strncmp(path, png, dlen) == 0)
    return path + dlen;
  return path[0] == '/' ? path : NULL;
}

static void write_axes(FILE *fp, const cli_figplot_spec *sp) {
  if (sp->title) {
    fprintf(fp, "set title ");
    gp_quoted(fp, sp->title);
    fputc('\n', fp);
  }
  fprintf(fp, "set xlabel ");
  gp_quoted(fp, sp->xlabel ? sp->xlabel : "");
  fprintf(fp, "\nset ylabel ");
  gp_quoted(fp, sp->ylabel ? sp->ylabel : "");
  fputc('\n', fp);
  if (sp->logx) fprintf(fp, "set logscale x\n");
  if (sp->logy) fprintf(fp, "set logscale y\n");
  if (sp->xmin < sp->xmax)
    fprintf(fp, "set xrange [%.17g:%.17g]\n", sp->xmin, sp->xmax);
  if (sp->ymin < sp->ymax)
    fprintf(fp, "set yrange [%.17g:%.17g]\n", sp->ymin, sp->ymax);
  fprintf(fp, "set key %s box opaque\nset grid\n",
          sp->key ? sp->key : "top right");
}

static void write_series(FILE *fp, const cli_figplot_series *s,
                         const char *data) {
  gp_quoted(fp, data);
  fprintf(fp, " using %s with %s", s->using, s->style);
  if (s->color) fprintf(fp, " lc rgb '%s'", s->color);
  fprintf(fp, " dt %d lw %g", s->dash > 0 ? s->dash : 1,
          s->width > 0 ? s->width : 2.0);
  if (strcmp(s->style, "lines") != 0)
    fprintf(fp, " pt %d ps 0.8", s->point > 0 ? s->point : 7);
  if (s->title && s->title[0]) {
    fprintf(fp, " title ");
    gp_quoted(fp, s->title);
  } else {
    fprintf(fp, " notitle");
  }
}

static void write_script(FILE *fp, const cli_figplot_spec *sp,
                         const cli_figplot_series *series, size_t n,
                         size_t dlen, int cairo) {
  fprintf(fp, "# written by vesflow; `cd` here and run `gnuplot <this file>`"
              " to redraw\nset encoding utf8\n");
  fprintf(fp, "set terminal %s enhanced size %d,%d%s\n",
          cairo ? "pngcairo" : "png", sp->width > 0 ? sp->width : 900,
          sp->height > 0 ? sp->height : 600, cairo ? " font 'Sans,13'" : "");
  /* vesflow passes -e "outfile='<temporary>'"; by hand the final name */
  fprintf(fp, "if (!exists('outfile')) outfile = ");
  gp_quoted(fp, sp->png_path + dlen);
  fprintf(fp, "\nset output outfile\n");
  fprintf(fp, "set datafile commentschars '#'\nset datafile separator '\\t'\n");
  write_axes(fp, sp);
  fprintf(fp, "plot ");
  for (size_t i = 0; i < n; i++) {
    write_series(fp, &series[i],
                 relative_to(series[i].data_path, sp->png_path, dlen));
    fprintf(fp, "%s", i + 1 < n ? ", \\\n     " : "\n");
  }
  fprintf(fp, "set output\n");
}

static int check_request(const cli_figplot_spec *sp,
                         const cli_figplot_series *series, size_t n,
                         size_t dlen, char *err, size_t errlen) {
  if (!sp || !sp->png_path || n == 0 || strchr(sp->png_path, '\'') ||
      strlen(sp->png_path) + 32 > FIGPLOT_PATH_MAX) {
    snprintf(err, errlen, "bad plot request");
    return -1;
  }
  for (size_t i = 0; i < n; i++) {
    const cli_figplot_series *s = &series[i];
    if (!s->data_path || !s->using || !s->style ||
        !relative_to(s->data_path, sp->png_path, dlen) ||
        (s->color && strchr(s->color, '\''))) {
      snprintf(err, errlen, "plot series %zu of '%s': data must be in the "
                            "PNG's directory or absolute", i, sp->png_path);
      return -1;
    }
  }
  return 0;
}

static int run_gnuplot(const char *png, size_t dlen, const char *script,
                       const char *png_tmp, char *err, size_t errlen) {
  char dir[FIGPLOT_PATH_MAX], assign[FIGPLOT_PATH_MAX];
  char q_dir[2 * FIGPLOT_PATH_MAX], q_assign[2 * FIGPLOT_PATH_MAX];
  char q_script[2 * FIGPLOT_PATH_MAX], cmd[7 * FIGPLOT_PATH_MAX];
  snprintf(dir, sizeof dir, "%.*s", (int)(dlen ? dlen : 2), dlen ? png : "./");
  snprintf(assign, sizeof assign, "outfile='%s'", png_tmp + dlen);
  if (sh_quote(q_dir, sizeof q_dir, dir) || sh_quote(q_assign, sizeof q_assign,
                                                     assign) ||
      sh_quote(q_script, sizeof q_script, script + dlen)) {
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

int cli_figplot_png(const cli_figplot_spec *sp,
                    const cli_figplot_series *series, size_t n, char *err,
                    size_t errlen) {
  char script[FIGPLOT_PATH_MAX], png_tmp[FIGPLOT_PATH_MAX];
  struct stat st;
  size_t dlen = sp && sp->png_path ? dir_part(sp->png_path) : 0;
  if (check_request(sp, series, n, dlen, err, errlen) != 0) return -1;
  if (system("command -v gnuplot >/dev/null 2>&1") != 0) {
    snprintf(err, errlen, "gnuplot not found in PATH (install gnuplot-nox, "
                          "e.g. bash scripts/install-deps.sh)");
    return -1;
  }
  int cairo = system("gnuplot -e 'set terminal pngcairo' >/dev/null 2>&1") == 0;
  size_t stem = strlen(sp->png_path);
  if (stem > 4 && strcmp(sp->png_path + stem - 4, ".png") == 0) stem -= 4;
  snprintf(script, sizeof script, "%.*s.gp", (int)stem, sp->png_path);
  snprintf(png_tmp, sizeof png_tmp, "%s.tmp.%ld", sp->png_path,
           (long)getpid());
  FILE *fp = fopen(script, "w");
  if (!fp) {
    snprintf(err, errlen, "cannot write '%s': %s", script, strerror(errno));
    return -1;
  }
  write_script(fp, sp, series, n, dlen, cairo);
  int bad = ferror(fp) != 0;
  bad |= fclose(fp) != 0;
  if (bad) {
    snprintf(err, errlen, "write error on '%s'", script);
    return -1;
  }
  if (run_gnuplot(sp->png_path, dlen, script, png_tmp, err, errlen) != 0) {
    unlink(png_tmp);
    return -1;
  }
  if (stat(png_tmp, &st) != 0 || st.st_size == 0 ||
      rename(png_tmp, sp->png_path) != 0) {
    snprintf(err, errlen, "gnuplot did not produce '%s'", sp->png_path);
    unlink(png_tmp);
    return -1;
  }
  return 0;
}
