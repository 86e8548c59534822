/* Temporary files of the plotters: a private data folder per plotter and
 * the output of an export, which gnuplot writes to a temporary file that
 * atomic_file.h puts in place (symlinks followed, modes kept, FIFOs and
 * devices written in place). Both are published in tmp_registry.h, whose
 * SIGTERM/SIGHUP handler and exit remove them; a registry of plotters
 * removes the folders at exit too. */
#define _GNU_SOURCE
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "atomic_file.h"
#include "plot_internal.h"
#include "tmp_registry.h"

static pthread_mutex_t reg_lock = PTHREAD_MUTEX_INITIALIZER;
static PlotTmp *reg_head;
static pthread_once_t reg_once = PTHREAD_ONCE_INIT;

/* Empties a flat folder and removes it. */
static void remove_flat_dir(const char *path)
{
    DIR *d = opendir(path);
    if (d) {
        struct dirent *e;
        char file[1100];
        while ((e = readdir(d)) != NULL) {
            if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0) continue;
            snprintf(file, sizeof file, "%s/%s", path, e->d_name);
            unlink(file);
        }
        closedir(d);
    }
    rmdir(path);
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
    t->dir_slot = -1;
    t->out.fd = -1;
    t->out.slot = -1;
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
    sj_tmp_unpublish(t->dir_slot); /* a folder someone else removed */
    snprintf(t->dir, sizeof t->dir, "%s/skipjet-plot-XXXXXX", base);
    char *d = mkdtemp(t->dir);
    int e = errno;
    t->dir_slot = d ? sj_tmp_publish(t->dir, 1) : -1;
    if (d) t->owner = getpid();
    else t->dir[0] = '\0';
    pthread_mutex_unlock(&reg_lock);
    if (!d)
        return sj_err(err, SJ_EIO, "plot: cannot create a temporary folder in '%.200s': %s",
                      base, strerror(e));
    return SJ_OK;
}

int plot_tmp_output(PlotTmp *t, const char *path, SjErr *err)
{
    SjErr e = {0};
    pthread_mutex_lock(&reg_lock);
    int rc = sj_afile_open(&t->out, path, SJ_AFILE_NEED_PATH, &e);
    t->out_open = rc == SJ_OK;
    pthread_mutex_unlock(&reg_lock);
    return rc == SJ_OK ? SJ_OK : sj_err(err, rc, "plot: %s", e.msg);
}

int plot_tmp_finish_output(PlotTmp *t, const char *path, int rc, SjErr *err)
{
    (void)path;
    pthread_mutex_lock(&reg_lock);
    if (!t->out_open) {
        pthread_mutex_unlock(&reg_lock);
        return rc;
    }
    struct stat st;
    if (rc == SJ_OK && (stat(t->out.tmp, &st) != 0 || st.st_size == 0))
        rc = sj_err(err, SJ_EIO, "plot: gnuplot wrote nothing to '%.200s'", t->out.path);
    SjErr e = {0};
    if (rc == SJ_OK) {
        int c = sj_afile_commit(&t->out, &e);
        if (c != SJ_OK) rc = sj_err(err, c, "plot: %s", e.msg);
    } else {
        sj_afile_abort(&t->out);
    }
    t->out_open = 0;
    pthread_mutex_unlock(&reg_lock);
    return rc;
}

static void remove_locked(PlotTmp *t)
{
    if (t->out_open && t->owner == getpid()) {
        sj_afile_abort(&t->out);
        t->out_open = 0;
    }
    if (t->dir[0] && t->owner == getpid()) {
        remove_flat_dir(t->dir);
        sj_tmp_unpublish(t->dir_slot);
        t->dir_slot = -1;
        t->dir[0] = '\0';
    }
}

void plot_tmp_remove(PlotTmp *t)
{
    pthread_mutex_lock(&reg_lock);
    remove_locked(t);
    pthread_mutex_unlock(&reg_lock);
}
