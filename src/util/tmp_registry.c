/* The table of temporary paths and its SIGTERM/SIGHUP handler. The handler
 * only reads the table and calls unlink/rmdir/getdents64 (no malloc, no
 * lock); writers fill a slot before marking it live. */
#define _GNU_SOURCE
#include "tmp_registry.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define SLOTS 128

typedef struct Slot {
    volatile sig_atomic_t state; /* 0 free, 1 being filled, 2 live */
    pid_t owner;                 /* a forked child does not remove its parent's */
    int is_dir;
    char path[SJ_TMP_PATH_MAX];
} Slot;

static Slot slots[SLOTS];
static pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;
static pthread_once_t once = PTHREAD_ONCE_INIT;
static int live;      /* published slots (under lock) */
static int installed; /* bit i: fatal[i] is handled here */
static const int fatal[2] = {SIGTERM, SIGHUP};

/* Empties a flat folder and removes it. Unlinking while reading may skip
 * entries: read again until a pass removes nothing. */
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

void sj_tmp_remove_all(void)
{
    int saved = errno;
    pid_t me = getpid();
    for (int i = 0; i < SLOTS; i++) {
        Slot *s = &slots[i];
        if (s->state != 2 || s->owner != me) continue;
        if (s->is_dir) remove_flat_dir(s->path);
        else unlink(s->path);
    }
    errno = saved;
}

static void on_fatal(int sig)
{
    sj_tmp_remove_all();
    /* end as the signal would have ended the program */
    signal(sig, SIG_DFL);
    raise(sig);
}

static void install(void)
{
    for (int i = 0; i < 2; i++) {
        struct sigaction old, sa;
        if (sigaction(fatal[i], NULL, &old) != 0) continue;
        if (old.sa_handler != SIG_DFL || (old.sa_flags & SA_SIGINFO)) continue;
        memset(&sa, 0, sizeof sa);
        sa.sa_handler = on_fatal;
        sigemptyset(&sa.sa_mask);
        sigaddset(&sa.sa_mask, SIGTERM);
        sigaddset(&sa.sa_mask, SIGHUP);
        if (sigaction(fatal[i], &sa, NULL) == 0) installed |= 1 << i;
    }
}

static void uninstall(void)
{
    for (int i = 0; i < 2; i++) {
        if (!(installed & (1 << i))) continue;
        struct sigaction cur;
        /* a handler the program installed since then stays */
        if (sigaction(fatal[i], NULL, &cur) == 0 && cur.sa_handler == on_fatal) signal(fatal[i], SIG_DFL);
    }
    installed = 0;
}

static void at_exit(void)
{
    sj_tmp_remove_all();
}

static void init(void)
{
    atexit(at_exit);
}

int sj_tmp_publish(const char *path, int is_dir)
{
    if (strlen(path) >= SJ_TMP_PATH_MAX) return -1;
    pthread_once(&once, init);
    pthread_mutex_lock(&lock);
    int slot = -1;
    for (int i = 0; i < SLOTS && slot < 0; i++) {
        Slot *s = &slots[i];
        if (s->state != 0) continue;
        s->state = 1;
        snprintf(s->path, sizeof s->path, "%s", path);
        s->owner = getpid();
        s->is_dir = is_dir;
        __atomic_signal_fence(__ATOMIC_SEQ_CST);
        s->state = 2;
        if (live++ == 0) install();
        slot = i;
    }
    pthread_mutex_unlock(&lock);
    return slot;
}

void sj_tmp_unpublish(int slot)
{
    if (slot < 0 || slot >= SLOTS) return;
    pthread_mutex_lock(&lock);
    if (slots[slot].state == 2) {
        slots[slot].state = 0;
        if (--live == 0) uninstall();
    }
    pthread_mutex_unlock(&lock);
}
