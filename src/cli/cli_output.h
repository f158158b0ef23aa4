/* src/cli/cli_output.h -- every file the vesflow command writes (tables,
 * gnuplot scripts, PNG images) goes through this module, so that nothing a
 * user names is ever destroyed.
 *
 * What a target path gets, decided when it is opened (lstat, then stat of
 * the resolved target):
 *   new path or regular file   written to a temporary file in the same
 *                              directory, fsync'ed and renamed over the
 *                              target on commit (atomic: a failed or
 *                              interrupted run leaves the old file or none);
 *                              an existing file keeps its permission bits
 *   symbolic link              resolved (also a dangling link whose target
 *                              directory exists); the TARGET is handled as
 *                              above or below, the link itself stays
 *   character device, FIFO,    written straight into it: opened without
 *   socket, NULL or "-"        O_CREAT/O_TRUNC (a socket is connected), no
 *                              temporary, no rename ("-" is stdout); what was
 *                              written cannot be taken back
 *   directory, block device    refused (cli_output_open returns NULL)
 *
 * Temporary names are "<dir>/.<name>.tmp.<pid>.<k>"; when <name> is too
 * long for NAME_MAX it is shortened and an FNV-1a hash of the full name is
 * appended, so every legal target name has a legal temporary.  Temporaries
 * are registered with a handler of SIGINT, SIGTERM, SIGHUP and SIGPIPE that
 * removes them before the process dies of the signal.
 *
 * Writes are buffered here (no stdio): a flush always writes the whole
 * buffer, and only at the boundary between two cli_output_write calls, so
 * a caller that writes one line per call knows which lines reached the
 * target (cli_output_written, cli_output_pending). */
#ifndef VESFLOW_CLI_OUTPUT_H
#define VESFLOW_CLI_OUTPUT_H

#include <stddef.h>

typedef struct cli_output cli_output;

/* Open path (NULL or "-" = stdout) for writing.  Returns NULL with a
 * one-line reason in err (not prefixed by an option name) if the target is
 * a directory or block device, its directory does not exist, or the
 * temporary / the stream cannot be opened. */
cli_output *cli_output_open(const char *path, char *err, size_t errlen);

/* Check without creating or opening anything visible that path could be
 * opened: the same classification as cli_output_open, the directory of a
 * replaced target writable, a stream target writable.  0, or -1 with the
 * reason in err.  Used to refuse a bad name before any work (a FIFO must
 * not be opened by a probe: its reader would see end of file). */
int cli_output_probe(const char *path, char *err, size_t errlen);

/* Buffered write of len bytes.  0, or -1 on an I/O error (errno kept; the
 * output is then failed and cli_output_commit reports it). */
int cli_output_write(cli_output *out, const void *data, size_t len);

/* Write whatever is buffered.  0 or -1. */
int cli_output_flush(cli_output *out);

/* Bytes that reached the target (or its temporary) so far, and bytes still
 * in the buffer. */
size_t cli_output_written(const cli_output *out);
size_t cli_output_pending(const cli_output *out);

/* The file descriptor, after a flush (for a child process such as gnuplot
 * writing its image to its standard output); -1 if the output failed. */
int cli_output_fd(cli_output *out);

/* 1 if the target is written straight into (stdout, device, FIFO, socket),
 * 0 if through a temporary that commit renames. */
int cli_output_is_stream(const cli_output *out);

/* Size of what has been written so far to a temporary (fstat; -1 for a
 * stream or on error). */
long long cli_output_size(cli_output *out);

/* The path as given ("stdout" for stdout), for messages. */
const char *cli_output_name(const cli_output *out);

/* Flush, fsync and rename the temporary over the target (streams: flush
 * and close); frees out.  0, or -1 with a one-line reason in err (the
 * temporary is then removed). */
int cli_output_commit(cli_output *out, char *err, size_t errlen);

/* Remove the temporary (streams: flush what is buffered, then close);
 * frees out.  NULL is a no-op. */
void cli_output_discard(cli_output *out);

/* In a child process between fork and exec: forget the parent's
 * temporaries, so that a signal arriving there cannot remove them. */
void cli_output_forget_temporaries(void);

/* Do paths a and b name the same file?  Existing files are compared by
 * device and inode (after following links), new paths by the real path of
 * their directory plus their name; "-"/NULL (stdout) twice or the same
 * character device twice (e.g. /dev/null) are not a collision.  Returns 1
 * if they collide, else 0. */
int cli_output_same_file(const char *a, const char *b);

/* prefix + suffix in newly allocated storage (free() it), for outputs
 * derived from one -o PREFIX.  NULL with a one-line reason in err if the
 * prefix is empty, ends in '/' or names a directory, or the result would
 * not fit PATH_MAX or its last component NAME_MAX (or out of memory). */
char *cli_output_derived(const char *prefix, const char *suffix, char *err,
                         size_t errlen);

#endif
