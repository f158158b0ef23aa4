/* src/cli/cli_output.c -- output files that never destroy what a user names
 * (conventions in cli_output.h). */
/* realpath is an XSI interface: not declared by _POSIX_C_SOURCE alone */
#define _XOPEN_SOURCE 700

#include "cli_output.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

/* Largest buffer; the one used is the target's st_blksize within
 * [OUT_BUFMIN, OUT_BUFSIZE], as stdio does (4 KiB for pipes and devices). */
#define OUT_BUFSIZE 65536
#define OUT_BUFMIN 512
/* Outputs open at the same time (a command has at most a few). */
#define OUT_MAX_TEMPS 32
/* Symbolic links followed before giving up (the kernel's own limit). */
#define OUT_MAX_LINKS 40

struct cli_output {
  int fd;
  int stream;      /* 1: written straight into the target */
  int close_fd;    /* 0 for stdout */
  int dirfd;       /* replace mode: directory of the target */
  int slot;        /* replace mode: index in the temporary registry */
  int failed;      /* errno of the first I/O error, 0 if none */
  char *shown;     /* path as given, for messages */
  char *name;      /* replace mode: target name inside dirfd */
  char *temp;      /* replace mode: temporary name inside dirfd */
  int keep_mode;   /* replace an existing file: keep its permission bits */
  mode_t mode;
  size_t used, written, cap;
  char buf[OUT_BUFSIZE];
};

/* ---- the temporary registry ---------------------------------------------
 * Temporaries to remove if the process is killed by a signal.  This is the
 * one piece of process-wide mutable state in the command, and it has to be:
 * a signal handler receives no argument through which a workspace could
 * reach it.  Protocol (async-signal-safe): a slot is filled first and then
 * published by setting its sig_atomic_t flag; it is withdrawn after the
 * temporary was renamed or removed (the handler may then unlink a name that
 * no longer exists: harmless).  Outputs are opened, committed and discarded
 * by the main thread only. */
static struct {
  int dirfd;
  char name[NAME_MAX + 1];
} temp_slot[OUT_MAX_TEMPS];
static volatile sig_atomic_t temp_used[OUT_MAX_TEMPS];
static volatile sig_atomic_t handlers_installed;

static const int fatal_signals[] = {SIGINT, SIGTERM, SIGHUP, SIGPIPE};
#define N_FATAL_SIGNALS (sizeof fatal_signals / sizeof fatal_signals[0])

/* Only unlinkat and raise: both async-signal-safe.  SA_RESETHAND has put
 * the default action back, so raise() ends the process with the signal. */
static void remove_temps_and_die(int sig) {
  int saved = errno;
  for (int i = 0; i < OUT_MAX_TEMPS; i++)
    if (temp_used[i]) unlinkat(temp_slot[i].dirfd, temp_slot[i].name, 0);
  errno = saved;
  raise(sig);
}

static void install_handlers(void) {
  if (handlers_installed) return;
  for (size_t k = 0; k < N_FATAL_SIGNALS; k++) {
    struct sigaction old, sa;
    if (sigaction(fatal_signals[k], NULL, &old) != 0) continue;
    if (old.sa_handler == SIG_IGN) continue; /* keep a caller's nohup */
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = remove_temps_and_die;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESETHAND | SA_NODEFER;
    sigaction(fatal_signals[k], &sa, NULL);
  }
  handlers_installed = 1;
}

static int register_temp(int dirfd, const char *name) {
  install_handlers();
  for (int i = 0; i < OUT_MAX_TEMPS; i++) {
    if (temp_used[i]) continue;
    temp_slot[i].dirfd = dirfd;
    memcpy(temp_slot[i].name, name, strlen(name) + 1);
    temp_used[i] = 1;
    return i;
  }
  return -1;
}

static void withdraw_temp(int slot) {
  if (slot >= 0) temp_used[slot] = 0;
}

void cli_output_forget_temporaries(void) {
  for (int i = 0; i < OUT_MAX_TEMPS; i++) temp_used[i] = 0;
}

/* ---- names ---------------------------------------------------------------- */

static int set_err(char *err, size_t len, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
static int set_err(char *err, size_t len, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  if (err && len) vsnprintf(err, len, fmt, ap);
  va_end(ap);
  return -1;
}

static char *dup_n(const char *s, size_t n) {
  char *d = malloc(n + 1);
  if (d) {
    memcpy(d, s, n);
    d[n] = '\0';
  }
  return d;
}

/* Split path into its directory ("." if none, "/" for the root) and its
 * last component (possibly empty: "adir/").  Both newly allocated. */
static int split_path(const char *path, char **dir, char **base) {
  const char *slash = strrchr(path, '/');
  if (!slash) *dir = dup_n(".", 1);
  else if (slash == path) *dir = dup_n("/", 1);
  else *dir = dup_n(path, (size_t)(slash - path));
  *base = dup_n(slash ? slash + 1 : path, strlen(slash ? slash + 1 : path));
  if (*dir && *base) return 0;
  free(*dir);
  free(*base);
  return -1;
}

/* dir + "/" + rel, newly allocated (rel itself if absolute). */
static char *join_path(const char *dir, const char *rel) {
  if (rel[0] == '/') return dup_n(rel, strlen(rel));
  size_t a = strlen(dir), b = strlen(rel);
  char *p = malloc(a + b + 2);
  if (p) {
    memcpy(p, dir, a);
    p[a] = '/';
    memcpy(p + a + 1, rel, b + 1);
  }
  return p;
}

/* Follow symbolic links from path to what they finally name, which may not
 * exist (a dangling link, or a new path).  Newly allocated; NULL with errno
 * on a loop or an unreadable link. */
static char *resolve_links(const char *path) {
  char *cur = dup_n(path, strlen(path));
  for (int depth = 0; cur && depth < OUT_MAX_LINKS; depth++) {
    struct stat st;
    if (lstat(cur, &st) != 0 || !S_ISLNK(st.st_mode)) return cur;
    char *link = malloc((size_t)st.st_size + 2), *dir, *base;
    ssize_t n = link ? readlink(cur, link, (size_t)st.st_size + 1) : -1;
    if (n < 0 || n > st.st_size || split_path(cur, &dir, &base) != 0) {
      free(link);
      free(cur);
      return NULL;
    }
    link[n] = '\0';
    free(cur);
    cur = join_path(dir, link);
    free(dir);
    free(base);
    free(link);
  }
  free(cur);
  errno = ELOOP;
  return NULL;
}

/* What to open for path.  A device, FIFO or socket at the end of the links
 * is opened through path itself: the kernel follows links that have no
 * textual target (/dev/stdout -> /proc/self/fd/1 -> "pipe:[...]").  Anything
 * else is resolved by resolve_links, so a regular file at the end of a link
 * is replaced there and the link stays.  Newly allocated, NULL with errno. */
static char *resolve_target(const char *path) {
  struct stat st;
  if (stat(path, &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode))
    return dup_n(path, strlen(path));
  return resolve_links(path);
}

/* FNV-1a, 32 bits: tells shortened temporary names of long targets apart. */
static uint32_t fnv1a(const char *s) {
  uint32_t h = 2166136261u;
  for (; *s; s++) h = (h ^ (unsigned char)*s) * 16777619u;
  return h;
}

/* ".<name>.tmp.<pid>.<k>" in out (NAME_MAX + 1 bytes); a name too long
 * for that keeps its first bytes and gets "-<hash of the full name>". */
static void temp_name(char *out, const char *name, int k) {
  char tail[64], hash[16];
  snprintf(tail, sizeof tail, ".tmp.%ld.%d", (long)getpid(), k);
  size_t room = NAME_MAX - 1 - strlen(tail), keep = strlen(name);
  hash[0] = '\0';
  if (keep > room) {
    snprintf(hash, sizeof hash, "-%08lx", (unsigned long)fnv1a(name));
    keep = room - strlen(hash);
  }
  size_t used = 0;
  out[used++] = '.';
  memcpy(out + used, name, keep);
  used += keep;
  memcpy(out + used, hash, strlen(hash));
  used += strlen(hash);
  memcpy(out + used, tail, strlen(tail) + 1);
}

/* ---- classification -------------------------------------------------------- */

typedef enum { TARGET_NEW, TARGET_FILE, TARGET_STREAM, TARGET_SOCKET } target_kind;

/* What the resolved path names; -1 with the reason in err if refused. */
static int classify(const char *shown, const char *resolved, struct stat *st,
                    char *err, size_t len) {
  if (stat(resolved, st) != 0) {
    if (errno == ENOENT) return TARGET_NEW;
    return set_err(err, len, "cannot write '%s': %s", shown, strerror(errno));
  }
  if (S_ISDIR(st->st_mode))
    return set_err(err, len, "cannot write '%s': is a directory", shown);
  if (S_ISREG(st->st_mode)) return TARGET_FILE;
  if (S_ISCHR(st->st_mode) || S_ISFIFO(st->st_mode)) return TARGET_STREAM;
  if (S_ISSOCK(st->st_mode)) return TARGET_SOCKET;
  return set_err(err, len, "refusing to write '%s': a block device or other "
                           "special file", shown);
}

static cli_output *new_output(const char *shown) {
  cli_output *out = calloc(1, sizeof *out);
  if (!out) return NULL;
  out->shown = dup_n(shown, strlen(shown));
  out->dirfd = -1;
  out->slot = -1;
  out->fd = -1;
  if (!out->shown) {
    free(out);
    return NULL;
  }
  return out;
}

static void free_output(cli_output *out) {
  if (out->dirfd >= 0) close(out->dirfd);
  free(out->shown);
  free(out->name);
  free(out->temp);
  free(out);
}

static int connect_socket(const char *path) {
  struct sockaddr_un sa;
  if (strlen(path) >= sizeof sa.sun_path) {
    errno = ENAMETOOLONG;
    return -1;
  }
  memset(&sa, 0, sizeof sa);
  sa.sun_family = AF_UNIX;
  memcpy(sa.sun_path, path, strlen(path) + 1);
  int fd = socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd >= 0 && connect(fd, (struct sockaddr *)&sa, sizeof sa) != 0) {
    int e = errno;
    close(fd);
    errno = e;
    fd = -1;
  }
  return fd;
}

/* Straight into a device or FIFO (no O_CREAT, no O_TRUNC: nothing is
 * replaced), or a connected socket. */
static int open_stream(cli_output *out, const char *resolved, int kind,
                       char *err, size_t len) {
  out->stream = 1;
  out->close_fd = 1;
  out->fd = kind == TARGET_SOCKET
                ? connect_socket(resolved)
                : open(resolved, O_WRONLY | O_NOCTTY | O_CLOEXEC);
  if (out->fd < 0)
    return set_err(err, len, "cannot write '%s': %s", out->shown, strerror(errno));
  struct stat st;
  if (fstat(out->fd, &st) != 0 || S_ISREG(st.st_mode) || S_ISDIR(st.st_mode))
    return set_err(err, len, "cannot write '%s': it changed while opened", out->shown);
  return 0;
}

/* The temporary next to the target, created with O_EXCL (never clobbers
 * anything), mode 0666 filtered by the umask like fopen(path, "w"). */
static int open_temp(cli_output *out, const char *resolved, char *err,
                     size_t len) {
  char *dir, tmp[NAME_MAX + 1];
  if (split_path(resolved, &dir, &out->name) != 0)
    return set_err(err, len, "out of memory");
  if (out->name[0] == '\0' || strlen(out->name) > NAME_MAX) {
    free(dir);
    return set_err(err, len, "cannot write '%s': %s", out->shown,
                   out->name[0] ? strerror(ENAMETOOLONG) : "names a directory");
  }
  out->dirfd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  free(dir);
  if (out->dirfd < 0)
    return set_err(err, len, "cannot write '%s': %s", out->shown, strerror(errno));
  for (int k = 0; k < 100 && out->fd < 0; k++) {
    temp_name(tmp, out->name, k);
    out->fd = openat(out->dirfd, tmp, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (out->fd < 0 && errno != EEXIST)
      return set_err(err, len, "cannot write '%s': %s", out->shown, strerror(errno));
  }
  if (out->fd < 0 || !(out->temp = dup_n(tmp, strlen(tmp))))
    return set_err(err, len, "cannot write '%s': no free temporary name", out->shown);
  out->slot = register_temp(out->dirfd, tmp);
  if (out->slot < 0)
    return set_err(err, len, "cannot write '%s': too many open outputs", out->shown);
  return 0;
}

static void set_capacity(cli_output *out) {
  struct stat st;
  long blk = fstat(out->fd, &st) == 0 ? (long)st.st_blksize : 4096;
  out->cap = blk < OUT_BUFMIN ? OUT_BUFMIN : blk > OUT_BUFSIZE ? OUT_BUFSIZE : (size_t)blk;
}

static void close_failed_open(cli_output *out) {
  if (out->temp) unlinkat(out->dirfd, out->temp, 0);
  withdraw_temp(out->slot);
  if (out->fd >= 0) close(out->fd);
  free_output(out);
}

cli_output *cli_output_open(const char *path, char *err, size_t errlen) {
  int to_stdout = !path || strcmp(path, "-") == 0;
  cli_output *out = new_output(to_stdout ? "stdout" : path);
  if (!out) {
    set_err(err, errlen, "out of memory");
    return NULL;
  }
  if (to_stdout) {
    out->stream = 1;
    out->fd = STDOUT_FILENO;
    set_capacity(out);
    return out;
  }
  struct stat st;
  char *resolved = resolve_target(path);
  int kind = resolved ? classify(path, resolved, &st, err, errlen)
                      : set_err(err, errlen, "cannot write '%s': %s", path,
                                strerror(errno));
  int bad = kind < 0;
  if (!bad && (kind == TARGET_STREAM || kind == TARGET_SOCKET))
    bad = open_stream(out, resolved, kind, err, errlen) != 0;
  else if (!bad)
    bad = open_temp(out, resolved, err, errlen) != 0;
  if (!bad && kind == TARGET_FILE) {
    out->keep_mode = 1;
    out->mode = st.st_mode & 07777;
  }
  free(resolved);
  if (bad) {
    close_failed_open(out);
    return NULL;
  }
  set_capacity(out);
  return out;
}

int cli_output_probe(const char *path, char *err, size_t errlen) {
  if (!path || strcmp(path, "-") == 0) return 0;
  struct stat st;
  char *resolved = resolve_target(path);
  int kind = resolved ? classify(path, resolved, &st, err, errlen)
                      : set_err(err, errlen, "cannot write '%s': %s", path,
                                strerror(errno));
  int r = kind < 0 ? -1 : 0;
  if (r == 0 && kind != TARGET_NEW && kind != TARGET_FILE) {
    if (access(resolved, W_OK) != 0)
      r = set_err(err, errlen, "cannot write '%s': %s", path, strerror(errno));
  } else if (r == 0) {
    cli_output *out = cli_output_open(path, err, errlen);
    r = out ? 0 : -1;
    cli_output_discard(out);
  }
  free(resolved);
  return r;
}

/* ---- writing ---------------------------------------------------------------- */

static int write_all(cli_output *out, const char *p, size_t n) {
  while (n > 0) {
    ssize_t k = write(out->fd, p, n);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) {
      out->failed = k < 0 ? errno : EIO;
      return -1;
    }
    p += k;
    n -= (size_t)k;
    out->written += (size_t)k;
  }
  return 0;
}

/* A failed output stays failed; errno tells why. */
static int still_failed(const cli_output *out) {
  errno = out->failed;
  return -1;
}

int cli_output_flush(cli_output *out) {
  if (out->failed) return still_failed(out);
  size_t n = out->used;
  out->used = 0;
  return write_all(out, out->buf, n);
}

int cli_output_write(cli_output *out, const void *data, size_t len) {
  if (out->failed) return still_failed(out);
  if (out->used + len > out->cap && cli_output_flush(out) != 0) return -1;
  if (len > out->cap) return write_all(out, data, len);
  memcpy(out->buf + out->used, data, len);
  out->used += len;
  return 0;
}

size_t cli_output_written(const cli_output *out) { return out->written; }
size_t cli_output_pending(const cli_output *out) { return out->used; }
int cli_output_is_stream(const cli_output *out) { return out->stream; }
const char *cli_output_name(const cli_output *out) { return out->shown; }

int cli_output_fd(cli_output *out) {
  return cli_output_flush(out) == 0 ? out->fd : -1;
}

long long cli_output_size(cli_output *out) {
  struct stat st;
  if (out->stream || fstat(out->fd, &st) != 0) return -1;
  return (long long)st.st_size;
}

/* ---- commit / discard ------------------------------------------------------- */

static int commit_stream(cli_output *out, char *err, size_t errlen) {
  int bad = cli_output_flush(out) != 0;
  if (out->close_fd && close(out->fd) != 0 && !bad) {
    bad = 1;
    out->failed = errno;
  }
  if (bad)
    set_err(err, errlen, "write error on '%s': %s", out->shown, strerror(out->failed));
  free_output(out);
  return bad ? -1 : 0;
}

/* Everything of the temporary on disk: data, kept permission bits. */
static int sync_temp(cli_output *out) {
  int bad = cli_output_flush(out) != 0;
  if (!bad && out->keep_mode && fchmod(out->fd, out->mode) != 0) bad = 1;
  if (!bad && fsync(out->fd) != 0) bad = 1;
  if (bad && !out->failed) out->failed = errno;
  if (close(out->fd) != 0 && !bad) {
    out->failed = errno;
    bad = 1;
  }
  return bad ? -1 : 0;
}

int cli_output_commit(cli_output *out, char *err, size_t errlen) {
  if (out->stream) return commit_stream(out, err, errlen);
  int bad = sync_temp(out) != 0;
  if (bad) {
    set_err(err, errlen, "write error on '%s': %s", out->shown, strerror(out->failed));
  } else if (renameat(out->dirfd, out->temp, out->dirfd, out->name) != 0) {
    set_err(err, errlen, "cannot rename onto '%s': %s", out->shown, strerror(errno));
    bad = 1;
  } else {
    fsync(out->dirfd); /* the rename itself reaches the disk */
  }
  if (bad) unlinkat(out->dirfd, out->temp, 0);
  withdraw_temp(out->slot);
  free_output(out);
  return bad ? -1 : 0;
}

void cli_output_discard(cli_output *out) {
  if (!out) return;
  if (out->stream) {
    cli_output_flush(out);
    if (out->close_fd) close(out->fd);
  } else {
    close(out->fd);
    unlinkat(out->dirfd, out->temp, 0);
    withdraw_temp(out->slot);
  }
  free_output(out);
}

/* ---- names of several outputs ----------------------------------------------- */

/* Real path of the directory of what path finally names, plus its name:
 * the identity of a file that does not exist yet.  Newly allocated. */
static char *canonical_new_path(const char *path) {
  char *resolved = resolve_links(path), *dir = NULL, *base = NULL, *out = NULL;
  if (resolved && split_path(resolved, &dir, &base) == 0) {
    char *real = realpath(dir, NULL);
    if (real) out = join_path(real, base);
    free(real);
  }
  free(resolved);
  free(dir);
  free(base);
  return out;
}

int cli_output_same_file(const char *a, const char *b) {
  int a_out = !a || strcmp(a, "-") == 0, b_out = !b || strcmp(b, "-") == 0;
  if (a_out || b_out) return 0; /* stdout twice: concatenated, as asked */
  struct stat sa, sb;
  int ea = stat(a, &sa) == 0, eb = stat(b, &sb) == 0;
  if (ea && eb)
    return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino && !S_ISCHR(sa.st_mode);
  if (ea || eb) return 0;
  char *ca = canonical_new_path(a), *cb = canonical_new_path(b);
  int same = ca && cb ? strcmp(ca, cb) == 0 : strcmp(a, b) == 0;
  free(ca);
  free(cb);
  return same;
}

char *cli_output_derived(const char *prefix, const char *suffix, char *err,
                         size_t errlen) {
  size_t np = strlen(prefix), ns = strlen(suffix);
  struct stat st;
  const char *slash = strrchr(prefix, '/');
  const char *last = slash ? slash + 1 : prefix;
  if (np == 0 || prefix[np - 1] == '/' || strcmp(last, ".") == 0 ||
      strcmp(last, "..") == 0 || (stat(prefix, &st) == 0 && S_ISDIR(st.st_mode))) {
    set_err(err, errlen, "PREFIX '%s' names a directory; give a file name "
                         "prefix such as '%s%sresult'", prefix, prefix,
            np && prefix[np - 1] == '/' ? "" : "/");
    return NULL;
  }
  if (np + ns >= PATH_MAX || strlen(last) + ns > NAME_MAX) {
    if (np + ns >= PATH_MAX)
      set_err(err, errlen, "PREFIX too long: with '%s' appended it exceeds "
                           "PATH_MAX (%d bytes)", suffix, PATH_MAX);
    else
      set_err(err, errlen, "PREFIX too long: with '%s' appended its last name "
                           "exceeds NAME_MAX (%d bytes)", suffix, NAME_MAX);
    return NULL;
  }
  char *p = malloc(np + ns + 1);
  if (!p) {
    set_err(err, errlen, "out of memory");
    return NULL;
  }
  memcpy(p, prefix, np);
  memcpy(p + np, suffix, ns + 1);
  return p;
}
