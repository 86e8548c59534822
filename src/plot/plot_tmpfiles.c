/* Temporary files of the plotters: a private data folder per plotter and
 * the temporary output file of an export, renamed over the target when
 * gnuplot has finished. A registry removes them at exit; a table of
 * published paths lets a SIGTERM or SIGHUP handler remove them too (the
 * handler is installed only while some path exists and only over the
 * default action, and it ends the process by the same signal after). */
#define _GNU_SOURCE
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "plot_internal.h"

static pthread_mutex_t reg_lock = PTHREAD_MUTEX_INITIALIZER;
static PlotTmp *reg_head;
static pthread_once_t reg_once = PTHREAD_ONCE_INIT;

/* {==== Removal that is safe inside a signal handler ====} */

/* Empties a flat folder (open, getdents64, unlinkat: no malloc) and
 * removes it. Unlinking while reading may skip entries: read again until
 * a pass finds nothing. */
static void remove_flat_dir(const char *path)
{
    for (int pass = 0; pass < 8; pass++) {
        int fd = open(path, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
        if (fd < 0) break;
        int removed = 0;
        char buf[4096] __attribute__((aligned(8)));
        ssize_t n;
        while ((n = getdents64(fd, buf, sizeof buf)) > 0) {
            for (ssize_t off = 0; off < n;) {
                struct dirent64 *e = (struct dirent64 *)(buf + off);
                off += e->d_reclen;
                if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0) continue;
                if (unlinkat(fd, e->d_name, 0) == 0) removed = 1;
            }
        }
        close(fd);
        if (!removed) break;
    }
    rmdir(path);
}

/* {==== Paths a signal handler may remove ====} */

#define SIG_SLOTS 128

typedef struct SigPath {
    volatile sig_atomic_t state; /* 0 free, 1 being changed, 2 live */
    pid_t owner;
    int is_dir;
    char path[1100];
} SigPath;

static SigPath sig_paths[SIG_SLOTS];
static int sig_live;        /* published paths (under reg_lock) */
static int sig_installed;   /* bit 0: SIGTERM, bit 1: SIGHUP handled here */
static const int fatal_sigs[2] = {SIGTERM, SIGHUP};

static void on_fatal_signal(int sig)
{
    int saved = errno;
    pid_t me = getpid();
    for (int i = 0; i < SIG_SLOTS; i++) {
        SigPath *s = &sig_paths[i];
        if (s->state != 2 || s->owner != me) continue;
        if (s->is_dir) remove_flat_dir(s->path);
        else unlink(s->path);
    }
    /* end as the signal would have ended the program */
    signal(sig, SIG_DFL);
    raise(sig);
    errno = saved;
}

static void handlers_install(void)
{
    for (int i = 0; i < 2; i++) {
        struct sigaction old, sa;
        if (sigaction(fatal_sigs[i], NULL, &old) != 0) continue;
        if (old.sa_handler != SIG_DFL || (old.sa_flags & SA_SIGINFO)) continue;
        memset(&sa, 0, sizeof sa);
        sa.sa_handler = on_fatal_signal;
        sigemptyset(&sa.sa_mask);
        sigaddset(&sa.sa_mask, SIGTERM);
        sigaddset(&sa.sa_mask, SIGHUP);
        if (sigaction(fatal_sigs[i], &sa, NULL) == 0) sig_installed |= 1 << i;
    }
}

static void handlers_remove(void)
{
    for (int i = 0; i < 2; i++) {
        if (!(sig_installed & (1 << i))) continue;
        struct sigaction cur;
        /* a handler the program installed since then stays */
        if (sigaction(fatal_sigs[i], NULL, &cur) == 0 && cur.sa_handler == on_fatal_signal)
            signal(fatal_sigs[i], SIG_DFL);
    }
    sig_installed = 0;
}

/* Call with reg_lock held. Returns the slot, or -1 when the table is full
 * (the path is then removed at exit only). */
static int publish(const char *path, int is_dir)
{
    for (int i = 0; i < SIG_SLOTS; i++) {
        SigPath *s = &sig_paths[i];
        if (s->state != 0) continue;
        s->state = 1;
        snprintf(s->path, sizeof s->path, "%s", path);
        s->owner = getpid();
        s->is_dir = is_dir;
        __atomic_signal_fence(__ATOMIC_SEQ_CST);
        s->state = 2;
        if (sig_live++ == 0) handlers_install();
        return i;
    }
    return -1;
}

static void unpublish(int *slot)
{
    if (*slot < 0) return;
    sig_paths[*slot].state = 0;
    *slot = -1;
    if (--sig_live == 0) handlers_remove();
}

/* {==== The registry ====} */

static void remove_locked(PlotTmp *t);

void sj_plot_cleanup(void)
{
    pthread_mutex_lock(&reg_lock);
    for (PlotTmp *t = reg_head; t; t = t->next) remove_locked(t);
    pthread_mutex_unlock(&reg_lock);
}

static void reg_init(void)
{
    atexit(sj_plot_cleanup);
}

void plot_tmp_init(PlotTmp *t)
{
    memset(t, 0, sizeof *t);
    t->dir_slot = t->out_slot = -1;
}

void plot_tmp_register(PlotTmp *t)
{
    pthread_once(&reg_once, reg_init);
    pthread_mutex_lock(&reg_lock);
    t->next = reg_head;
    reg_head = t;
    pthread_mutex_unlock(&reg_lock);
}

void plot_tmp_unregister(PlotTmp *t)
{
    pthread_mutex_lock(&reg_lock);
    for (PlotTmp **q = &reg_head; *q; q = &(*q)->next) {
        if (*q == t) {
            *q = t->next;
            break;
        }
    }
    pthread_mutex_unlock(&reg_lock);
}

/* {==== Creating and removing ====} */

int plot_tmp_dir(PlotTmp *t, SjErr *err)
{
    struct stat st;
    if (t->dir[0] && t->owner == getpid() && stat(t->dir, &st) == 0) return SJ_OK;
    const char *base = getenv("TMPDIR");
    if (!base || !*base) base = "/tmp";
    pthread_mutex_lock(&reg_lock);
    unpublish(&t->dir_slot); /* a folder someone else removed */
    snprintf(t->dir, sizeof t->dir, "%s/skipjet-plot-XXXXXX", base);
    char *d = mkdtemp(t->dir);
    if (d) {
        t->owner = getpid();
        t->dir_slot = publish(t->dir, 1);
    } else {
        t->dir[0] = '\0';
    }
    pthread_mutex_unlock(&reg_lock);
    if (!d)
        return sj_err(err, SJ_EIO, "plot: cannot create a temporary folder in '%.200s': %s",
                      base, strerror(errno));
    return SJ_OK;
}

/* Fails cleanly when the folder is missing or read-only. */
int plot_tmp_output(PlotTmp *t, const char *path, SjErr *err)
{
    const char *slash = strrchr(path, '/');
    const char *base = slash ? slash + 1 : path;
    if (!*base) return sj_err(err, SJ_EINVAL, "plot.path: '%.200s' is not a file name", path);
    int dirlen = slash ? (int)(slash - path) + 1 : 0;
    static unsigned counter; /* shared by the plotters of all threads */
    for (int attempt = 0; attempt < 100; attempt++) {
        unsigned r = (unsigned)getpid() * 2654435761u ^ (unsigned)time(NULL) ^
                     (__atomic_add_fetch(&counter, 1, __ATOMIC_RELAXED) * 40503u);
        char name[sizeof t->out];
        snprintf(name, sizeof name, "%.*s.%.180s.sjtmp%06x", dirlen, path, base, r & 0xffffff);
        /* published before it exists, so that no signal finds it unknown */
        pthread_mutex_lock(&reg_lock);
        snprintf(t->out, sizeof t->out, "%s", name);
        t->out_slot = publish(name, 0);
        pthread_mutex_unlock(&reg_lock);
        int fd = open(name, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0) {
            close(fd);
            return SJ_OK;
        }
        int e = errno;
        pthread_mutex_lock(&reg_lock);
        unpublish(&t->out_slot);
        t->out[0] = '\0';
        pthread_mutex_unlock(&reg_lock);
        if (e != EEXIST)
            return sj_err(err, SJ_EIO, "plot: cannot write '%.200s': %s", path, strerror(e));
    }
    return sj_err(err, SJ_EIO, "plot: cannot create a temporary file next to '%.200s'", path);
}

int plot_tmp_finish_output(PlotTmp *t, const char *path, int rc, SjErr *err)
{
    struct stat st;
    if (rc == SJ_OK && (stat(t->out, &st) != 0 || st.st_size == 0))
        rc = sj_err(err, SJ_EIO, "plot: gnuplot wrote nothing to '%.200s'", path);
    if (rc == SJ_OK && rename(t->out, path) != 0)
        rc = sj_err(err, SJ_EIO, "plot: cannot write '%.200s': %s", path, strerror(errno));
    if (rc < 0) unlink(t->out);
    pthread_mutex_lock(&reg_lock);
    unpublish(&t->out_slot);
    t->out[0] = '\0';
    pthread_mutex_unlock(&reg_lock);
    return rc;
}

static void remove_locked(PlotTmp *t)
{
    pid_t me = getpid();
    if (t->out[0] && t->owner == me) unlink(t->out);
    unpublish(&t->out_slot);
    t->out[0] = '\0';
    if (t->dir[0] && t->owner == me) {
        remove_flat_dir(t->dir);
        unpublish(&t->dir_slot);
        t->dir[0] = '\0';
    }
}

void plot_tmp_remove(PlotTmp *t)
{
    pthread_mutex_lock(&reg_lock);
    remove_locked(t);
    pthread_mutex_unlock(&reg_lock);
}
