/* Files written whole or not at all, the way every writer of skipjet
 * writes (trajectory CSV, plot exports, the TUI's saves):
 *
 * - A regular file (or a new one) is written to a temporary file in the
 *   same folder, flushed to disk (fsync), and renamed over the target, so
 *   a reader sees the old content or the new, never a part.
 * - A symlink is followed to the file it names (also when that does not
 *   exist yet): the link stays and the edit reaches the real file.
 * - A new file gets 0666 & ~umask, like any program's; an existing one
 *   keeps its mode (and, where the process may, its owner and group).
 * - A FIFO, a terminal, a device or any other non-regular target, and any
 *   path under /dev or /proc (/dev/stdout even when it is redirected to a
 *   file), is written in place (opened for appending), never replaced.
 * - The temporary file is removed on every error, on SIGTERM and SIGHUP
 *   (tmp_registry.h), and at exit.
 *
 *     SjAtomicFile f;
 *     if (sj_afile_open(&f, path, 0, &err)) return error;
 *     ... sj_afile_write(&f, buf, n, &err) ...   (or write(f.fd, ...))
 *     if (sj_afile_commit(&f, &err)) return error;   (or sj_afile_abort)
 */
#ifndef SJ_ATOMIC_FILE_H
#define SJ_ATOMIC_FILE_H

#include <stddef.h>
#include <sys/types.h>

#include "sj_error.h"

enum {
    /* Another program writes the data to f.tmp by name (gnuplot's `set
     * output`): a non-regular target then gets a temporary file in $TMPDIR
     * that commit copies into it. Without it, f.tmp is NULL for those. */
    SJ_AFILE_NEED_PATH = 1,
};

typedef struct SjAtomicFile {
    int fd;         /* write here (the temporary file, or the target in place) */
    char *path;     /* the path as given, for messages */
    char *tmp;      /* the temporary file's path, NULL when writing in place */
    char *target;   /* the file that receives the data (symlinks followed) */
    int in_place;   /* the target is not a regular file: no rename */
    int slot;       /* tmp's slot in the registry */
    mode_t mode;    /* the mode the target ends with */
} SjAtomicFile;

/* Prepares the write of path. Returns SJ_OK, or SJ_EIO/SJ_EINVAL/SJ_ENOMEM
 * with err "cannot write 'PATH': REASON". */
int sj_afile_open(SjAtomicFile *f, const char *path, int flags, SjErr *err);

/* Writes all n bytes (retrying short writes and EINTR). */
int sj_afile_write(SjAtomicFile *f, const void *buf, size_t n, SjErr *err);

/* Flushes to disk, puts the file in place and releases f. On failure the
 * temporary file is removed and the target is as it was. */
int sj_afile_commit(SjAtomicFile *f, SjErr *err);

/* Drops what was written: removes the temporary file, releases f. */
void sj_afile_abort(SjAtomicFile *f);

/* The whole file at once. */
int sj_write_file(const char *path, const void *data, size_t n, SjErr *err);

#endif
