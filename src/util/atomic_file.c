/* Whole-or-nothing file writes: see atomic_file.h. */
#define _GNU_SOURCE
#include "atomic_file.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "tmp_registry.h"

#define MAX_LINKS 40 /* as the kernel's ELOOP limit */

static int fail(SjErr *err, int code, const char *path, const char *what, int e)
{
    return sj_err(err, code, "cannot write '%.200s': %s%s", path, what ? what : "", strerror(e));
}

/* PREFIX + name, PREFIX being a folder with its final '/' (or ""). */
static char *join(const char *prefix, size_t plen, const char *name)
{
    size_t n = strlen(name);
    char *p = malloc(plen + n + 1);
    if (!p) return NULL;
    memcpy(p, prefix, plen);
    memcpy(p + plen, name, n + 1);
    return p;
}

/* For a path that does not exist: follows dangling symlinks to the file
 * they name, so that the link stays and the new file appears behind it. */
static char *follow_dangling(const char *path)
{
    char *p = strdup(path);
    for (int hop = 0; p && hop < MAX_LINKS; hop++) {
        struct stat st;
        if (lstat(p, &st) != 0 || !S_ISLNK(st.st_mode)) return p;
        char link[PATH_MAX];
        ssize_t n = readlink(p, link, sizeof link - 1);
        if (n < 0) return p;
        link[n] = '\0';
        char *next;
        if (link[0] == '/') {
            next = strdup(link);
        } else {
            const char *slash = strrchr(p, '/');
            next = join(p, slash ? (size_t)(slash - p) + 1 : 0, link);
        }
        free(p);
        p = next;
    }
    if (p) errno = ELOOP;
    free(p);
    return NULL;
}

/* Creates "PREFIX.BASE.sjtmpXXXXXX" (PREFIX: a folder with its final '/',
 * or "" for the current one) with mode 0666 (the umask applies), published
 * in the registry before it exists. */
static int create_tmp(SjAtomicFile *f, const char *prefix, size_t plen, const char *base)
{
    static unsigned counter;
    size_t cap = plen + 240;
    f->tmp = malloc(cap);
    if (!f->tmp) return ENOMEM;
    for (int attempt = 0; attempt < 100; attempt++) {
        struct timespec ts;
        clock_gettime(CLOCK_REALTIME, &ts);
        unsigned r = (unsigned)getpid() * 2654435761u ^ (unsigned)ts.tv_nsec ^
                     (__atomic_add_fetch(&counter, 1, __ATOMIC_RELAXED) * 40503u);
        snprintf(f->tmp, cap, "%.*s.%.200s.sjtmp%06x", (int)plen, prefix, base, r & 0xffffff);
        f->slot = sj_tmp_publish(f->tmp, 0);
        f->fd = open(f->tmp, O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, 0666);
        if (f->fd >= 0) return 0;
        int e = errno;
        sj_tmp_unpublish(f->slot);
        f->slot = -1;
        if (e != EEXIST) {
            free(f->tmp);
            f->tmp = NULL;
            return e;
        }
    }
    free(f->tmp);
    f->tmp = NULL;
    return EEXIST;
}

static void release(SjAtomicFile *f)
{
    if (f->fd >= 0) close(f->fd);
    if (f->tmp) unlink(f->tmp);
    sj_tmp_unpublish(f->slot);
    free(f->tmp);
    free(f->target);
    free(f->path);
    memset(f, 0, sizeof *f);
    f->fd = -1;
    f->slot = -1;
}

static int under_dev_or_proc(const char *p)
{
    return strncmp(p, "/dev/", 5) == 0 || strncmp(p, "/proc/", 6) == 0;
}

/* Chooses where the data goes: in place, or a temporary file beside the
 * regular file the path leads to. */
static int open_target(SjAtomicFile *f, int flags, SjErr *err)
{
    struct stat st;
    int exists = stat(f->path, &st) == 0;
    if (!exists && errno != ENOENT) return fail(err, SJ_EIO, f->path, NULL, errno);
    if (exists && S_ISDIR(st.st_mode)) return fail(err, SJ_EINVAL, f->path, NULL, EISDIR);
    f->in_place = exists && (!S_ISREG(st.st_mode) || under_dev_or_proc(f->path));
    if (f->in_place) {
        f->target = strdup(f->path);
        if (!f->target) return fail(err, SJ_ENOMEM, f->path, NULL, ENOMEM);
        if (flags & SJ_AFILE_NEED_PATH) {
            /* the writer needs a name: a private file, copied in at commit */
            const char *tmpdir = getenv("TMPDIR");
            char prefix[PATH_MAX];
            snprintf(prefix, sizeof prefix, "%s/", tmpdir && *tmpdir ? tmpdir : "/tmp");
            int e = create_tmp(f, prefix, strlen(prefix), "skipjet-out");
            return e ? fail(err, SJ_EIO, f->path, "cannot create a temporary file: ", e) : SJ_OK;
        }
        f->fd = open(f->path, O_WRONLY | O_APPEND | O_NOCTTY | O_CLOEXEC);
        return f->fd < 0 ? fail(err, SJ_EIO, f->path, NULL, errno) : SJ_OK;
    }
    f->target = exists ? realpath(f->path, NULL) : follow_dangling(f->path);
    if (!f->target) return fail(err, SJ_EIO, f->path, NULL, errno);
    const char *slash = strrchr(f->target, '/');
    const char *base = slash ? slash + 1 : f->target;
    if (!*base) return fail(err, SJ_EINVAL, f->path, "not a file name: ", EINVAL);
    int e = create_tmp(f, f->target, slash ? (size_t)(slash - f->target) + 1 : 0, base);
    if (e) return fail(err, SJ_EIO, f->path, "cannot create a temporary file beside it: ", e);
    if (exists) {
        f->mode = st.st_mode & 07777;
        if (fchmod(f->fd, f->mode) != 0) return fail(err, SJ_EIO, f->path, NULL, errno);
        /* the owner too, where the process may (root); otherwise ours */
        if (fchown(f->fd, st.st_uid, st.st_gid) != 0 && fchown(f->fd, (uid_t)-1, st.st_gid) != 0) {
            /* not allowed: the file becomes ours, as with any editor's save */
        }
    }
    return SJ_OK;
}

int sj_afile_open(SjAtomicFile *f, const char *path, int flags, SjErr *err)
{
    memset(f, 0, sizeof *f);
    f->fd = -1;
    f->slot = -1;
    if (!path || !*path) return sj_err(err, SJ_EINVAL, "cannot write '': not a file name");
    f->path = strdup(path);
    if (!f->path) return sj_err(err, SJ_ENOMEM, "cannot write '%.200s': out of memory", path);
    int rc = open_target(f, flags, err);
    if (rc != SJ_OK) release(f);
    return rc;
}

static int write_all(int fd, const void *buf, size_t n)
{
    const char *p = buf;
    while (n > 0) {
        ssize_t w = write(fd, p, n);
        if (w < 0 && errno == EINTR) continue;
        if (w < 0) return errno;
        if (w == 0) return EIO;
        p += w;
        n -= (size_t)w;
    }
    return 0;
}

int sj_afile_write(SjAtomicFile *f, const void *buf, size_t n, SjErr *err)
{
    int e = write_all(f->fd, buf, n);
    return e ? fail(err, SJ_EIO, f->path, NULL, e) : SJ_OK;
}

/* Copies the temporary file into the in-place target. */
static int copy_into_target(SjAtomicFile *f)
{
    int out = open(f->target, O_WRONLY | O_APPEND | O_NOCTTY | O_CLOEXEC);
    if (out < 0) return errno;
    int e = lseek(f->fd, 0, SEEK_SET) < 0 ? errno : 0;
    char buf[65536];
    while (!e) {
        ssize_t r = read(f->fd, buf, sizeof buf);
        if (r < 0 && errno == EINTR) continue;
        if (r < 0) e = errno;
        if (r <= 0) break;
        e = write_all(out, buf, (size_t)r);
    }
    if (close(out) != 0 && !e) e = errno;
    return e;
}

int sj_afile_commit(SjAtomicFile *f, SjErr *err)
{
    int e = 0;
    if (f->in_place && !f->tmp) {
        /* a pipe or terminal cannot be synced: only a failed close counts */
        int fd = f->fd;
        f->fd = -1;
        if (close(fd) != 0 && errno != EINTR) e = errno;
    } else if (f->in_place) {
        e = copy_into_target(f);
    } else {
        if (fsync(f->fd) != 0) e = errno;
        int fd = f->fd;
        f->fd = -1;
        if (close(fd) != 0 && !e) e = errno;
        if (!e && rename(f->tmp, f->target) != 0) e = errno;
        if (!e) {
            free(f->tmp); /* renamed: nothing to remove */
            f->tmp = NULL;
            /* the rename itself reaches the disk with the folder */
            const char *slash = strrchr(f->target, '/');
            char *dir = slash ? strndup(f->target, (size_t)(slash - f->target) + 1) : strdup(".");
            int dfd = dir ? open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC) : -1;
            if (dfd >= 0) {
                fsync(dfd);
                close(dfd);
            }
            free(dir);
        }
    }
    int rc = e ? fail(err, e == ENOMEM ? SJ_ENOMEM : SJ_EIO, f->path, NULL, e) : SJ_OK;
    release(f);
    return rc;
}

void sj_afile_abort(SjAtomicFile *f)
{
    release(f);
}

int sj_write_file(const char *path, const void *data, size_t n, SjErr *err)
{
    SjAtomicFile f;
    int rc = sj_afile_open(&f, path, 0, err);
    if (rc != SJ_OK) return rc;
    rc = sj_afile_write(&f, data, n, err);
    if (rc != SJ_OK) {
        sj_afile_abort(&f);
        return rc;
    }
    return sj_afile_commit(&f, err);
}
