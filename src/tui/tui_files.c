/* The TUI's files (see tui_files.h). */
#define _POSIX_C_SOURCE 200809L
#include "tui_files.h"

#include <errno.h>
#include <lauxlib.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "atomic_file.h"
#include "tui_lua.h"
#include "tui_model.h"
#include "tui_recover.h"

typedef struct {
    Tui *t;
    const char *path;
} FileCall;

int tui_file_open(Tui *t, const char *path)
{
    if (tui_model_load(t, path, ACCEPT_FILE, "open") != 0) return -1;
    snprintf(t->file, sizeof t->file, "%s", path);
    t->file_new = 0;
    tui_msg(t, 0, "opened %s", path);
    tui_recover_start(t, 1);
    return 0;
}

/* head and text to path, whole or not at all, the way every file of
 * skipjet is written (atomic_file.h: symlinks written through, an existing
 * file's mode kept, a new one 0666 less the umask); a private file gets
 * 0600 whatever the umask */
static int write_whole(const char *path, const char *head, const char *text, int private_,
                       SjErr *err)
{
    SjAtomicFile f;
    int rc = sj_afile_open(&f, path, 0, err);
    if (rc != SJ_OK) return rc;
    if (private_ && !f.in_place && fchmod(f.fd, 0600) != 0)
        rc = sj_err(err, SJ_EIO, "cannot write '%s': %s", path, strerror(errno));
    if (rc == SJ_OK) rc = sj_afile_write(&f, head, strlen(head), err);
    if (rc == SJ_OK) rc = sj_afile_write(&f, text, strlen(text), err);
    if (rc != SJ_OK) {
        sj_afile_abort(&f);
        return rc;
    }
    return sj_afile_commit(&f, err);
}

static int p_saved(lua_State *L)
{
    tui_model_mark_saved(L, lua_touserdata(L, 1));
    return 0;
}

int tui_file_write_private(const char *path, const char *head, const char *text)
{
    SjErr e;
    return write_whole(path, head, text, 1, &e) == SJ_OK ? 0 : -1;
}

int tui_file_save(Tui *t, const char *path)
{
    char *src = tui_model_source(t);
    if (!src) {
        tui_msg(t, 1, "save: out of memory");
        return -1;
    }
    char head[200];
    snprintf(head, sizeof head, "-- skipjet scenario \"%s\" (saved from the TUI; load with sj.load)\n", t->name);
    SjErr e;
    int rc = write_whole(path, head, src, 0, &e);
    free(src);
    if (rc != SJ_OK) {
        tui_msg(t, 1, "save: %s", e.msg);
        return -1;
    }
    int renamed = strcmp(t->file, path) != 0;
    snprintf(t->file, sizeof t->file, "%s", path);
    t->file_new = 0;
    tui_protect(t, p_saved, t, "save");
    if (renamed) tui_recover_start(t, 0);
    tui_msg(t, 0, "saved %s", path);
    return 0;
}

static int p_csv(lua_State *L)
{
    FileCall *c = lua_touserdata(L, 1);
    tui_lua_get(L, c->t, "traj");
    if (lua_isnil(L, -1)) return luaL_error(L, "csv: no trajectory yet");
    lua_getfield(L, -1, "csv");
    lua_insert(L, -2);
    lua_pushstring(L, c->path);
    lua_call(L, 2, 0);
    return 0;
}

int tui_file_csv(Tui *t, const char *path)
{
    FileCall c = {t, path};
    if (tui_protect(t, p_csv, &c, "") != 0) return -1;
    tui_msg(t, 0, "wrote %s (%zu rows)", path, t->run ? t->run->tr.n : (size_t)0);
    return 0;
}
