/* The recovery file (see tui_recover.h). */
#define _POSIX_C_SOURCE 200809L
#include "tui_recover.h"

#include <errno.h>
#include <limits.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "sj_clock.h"
#include "tui_files.h"
#include "tui_model.h"
#include "tui_prompt.h"

/* $XDG_STATE_HOME/skipjet/recovery (made as needed), or -1 */
static int recovery_dir(char *buf, size_t n)
{
    const char *xdg = getenv("XDG_STATE_HOME"), *home = getenv("HOME");
    int w;
    if (xdg && *xdg) w = snprintf(buf, n, "%s/skipjet/recovery", xdg);
    else if (home && *home) w = snprintf(buf, n, "%s/.local/state/skipjet/recovery", home);
    else return -1;
    if (w < 0 || (size_t)w >= n) return -1;
    for (char *p = buf + 1; *p; p++) {
        if (*p != '/') continue;
        *p = 0;
        mkdir(buf, 0700);
        *p = '/';
    }
    return mkdir(buf, 0700) == 0 || errno == EEXIST ? 0 : -1;
}

/* the recovery file's name for the scenario: its file's absolute path with
 * '/' as '%' (a file not there yet: made absolute from the working
 * folder), or "%preset%NAME" */
static int recovery_path(const Tui *t, char *buf, size_t n)
{
    char dir[PATH_MAX], abs[PATH_MAX], key[PATH_MAX + 1100];
    if (recovery_dir(dir, sizeof dir) != 0) return -1;
    if (!t->file[0]) snprintf(key, sizeof key, "/preset/%s", t->name);
    else if (realpath(t->file, abs)) snprintf(key, sizeof key, "%s", abs);
    else if (t->file[0] == '/' || !getcwd(abs, sizeof abs)) snprintf(key, sizeof key, "%s", t->file);
    else snprintf(key, sizeof key, "%s/%s", abs, t->file);
    for (char *p = key; *p; p++)
        if (*p == '/') *p = '%';
    int w = snprintf(buf, n, "%s/%s.lua", dir, key);
    return w < 0 || (size_t)w >= n ? -1 : 0;
}

/* the pid in an existing recovery file's first line, 0 if none */
static long owner_pid(const char *path)
{
    FILE *f = fopen(path, "r");
    if (!f) return 0;
    long pid = 0;
    if (fscanf(f, "-- skipjet recovery file, pid %ld", &pid) != 1) pid = 0;
    fclose(f);
    return pid;
}

static void write_now(Tui *t)
{
    char *src = tui_model_source(t);
    if (!src) return;
    char head[PATH_MAX + 160];
    time_t now = time(NULL);
    char when[32];
    strftime(when, sizeof when, "%Y-%m-%d %H:%M:%S", localtime(&now));
    snprintf(head, sizeof head, "-- skipjet recovery file, pid %ld, %s, unsaved changes of %s\n", (long)getpid(),
             when, t->file[0] ? t->file : "a preset");
    for (char *p = head; p[1]; p++) /* one comment line whatever the file's name holds */
        if ((unsigned char)*p < 32) *p = '?';
    if (tui_file_write_private(t->recover.path, head, src) == 0) t->recover.written = t->changes;
    free(src);
}

static void remove_file(Tui *t)
{
    if (t->recover.path[0] && t->recover.exists) unlink(t->recover.path);
    t->recover.exists = 0;
}

void tui_recover_start(Tui *t, int offer)
{
    TuiRecover *r = &t->recover;
    remove_file(t);
    r->path[0] = 0;
    r->due = 0;
    r->written = t->changes;
    if (recovery_path(t, r->path, sizeof r->path) != 0) {
        r->path[0] = 0;
        return;
    }
    struct stat st;
    if (!offer || stat(r->path, &st) != 0) return;
    long pid = owner_pid(r->path);
    if (pid > 0 && pid != (long)getpid() && kill((pid_t)pid, 0) == 0) {
        tui_msg(t, 1, "%s is open in another skipjet (pid %ld): no recovery file for this session",
                t->file[0] ? t->file : t->name, pid);
        r->path[0] = 0;
        return;
    }
    r->exists = 1;
    char when[32], label[160];
    strftime(when, sizeof when, "%d %b %H:%M", localtime(&st.st_mtime));
    const char *slash = strrchr(t->file, '/');
    snprintf(label, sizeof label, "Recover the unsaved changes of %.50s from %s? (y/n) ",
             t->file[0] ? (slash ? slash + 1 : t->file) : t->name, when);
    tui_prompt(t, PR_RECOVER_CONFIRM, label, "");
}

void tui_recover_answer(Tui *t, int yes)
{
    TuiRecover *r = &t->recover;
    if (!yes) {
        remove_file(t);
        tui_msg(t, 0, "recovery file removed");
        return;
    }
    if (tui_model_load(t, r->path, ACCEPT_EDIT, "recover") == 0)
        tui_msg(t, 0, "recovered the unsaved changes (u undoes them, Ctrl-S saves)");
}

int tui_recover_tick(Tui *t)
{
    TuiRecover *r = &t->recover;
    if (!r->path[0] || (t->mode == MODE_PROMPT && t->prompt == PR_RECOVER_CONFIRM)) return -1;
    if (!t->dirty) {
        remove_file(t);
        r->due = 0;
        r->written = t->changes;
        return -1;
    }
    if (r->written == t->changes) return -1;
    double now = sj_monotonic_s();
    if (r->due == 0) r->due = now + TUI_RECOVER_DELAY;
    if (now < r->due) return (int)((r->due - now) * 1e3) + 1;
    write_now(t);
    r->exists = 1;
    r->due = 0;
    return -1;
}

void tui_recover_finish(Tui *t)
{
    if (!t->recover.path[0]) return;
    if (t->quit_signal && t->dirty) {
        if (t->recover.written != t->changes || !t->recover.exists) write_now(t);
        return;
    }
    remove_file(t);
}
