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

#include "tui_lua.h"
#include "tui_model.h"
#include "tui_recover.h"

typedef struct {
    Tui *t;
    const char *path;
} FileCall;

static int p_open(lua_State *L)
{
    FileCall *c = lua_touserdata(L, 1);
    lua_pushstring(L, c->path);
    tui_lua_helper(L, c->t, "load", 1, 1);
    tui_model_accept_top(L, c->t, ACCEPT_FILE);
    return 0;
}

int tui_file_open(Tui *t, const char *path)
{
    FileCall c = {t, path};
    if (tui_protect(t, p_open, &c, "open") != 0) return -1;
    snprintf(t->file, sizeof t->file, "%s", path);
    t->file_new = 0;
    tui_msg(t, 0, "opened %s", path);
    tui_recover_start(t, 1);
    return 0;
}

/* writes text to path through a temporary file in the same folder renamed
 * over it: the file is written whole or not at all; mode < 0 keeps the
 * temporary file's 0600 */
static int write_atomic(const char *path, const char *head, const char *text, int mode, int *err)
{
    char tmp[1100];
    const char *slash = strrchr(path, '/');
    if (slash) snprintf(tmp, sizeof tmp, "%.*s/.%s.XXXXXX", (int)(slash - path), path, slash + 1);
    else snprintf(tmp, sizeof tmp, ".%s.XXXXXX", path);
    int fd = mkstemp(tmp);
    if (fd < 0) {
        *err = errno;
        return -1;
    }
    if (mode >= 0) fchmod(fd, (mode_t)mode);
    FILE *f = fdopen(fd, "w");
    int ok = f != NULL;
    if (ok) {
        ok = fputs(head, f) >= 0 && fputs(text, f) >= 0;
        ok = fflush(f) == 0 && ok;
        ok = fsync(fd) == 0 && ok;
        ok = fclose(f) == 0 && ok;
    } else {
        close(fd);
    }
    *err = errno;
    if (!ok || rename(tmp, path) != 0) {
        if (ok) *err = errno;
        unlink(tmp);
        return -1;
    }
    return 0;
}

static int p_saved(lua_State *L)
{
    tui_model_mark_saved(L, lua_touserdata(L, 1));
    return 0;
}

int tui_file_write_private(const char *path, const char *head, const char *text)
{
    int e = 0;
    return write_atomic(path, head, text, -1, &e);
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
    int e = 0;
    int rc = write_atomic(path, head, src, 0644, &e);
    free(src);
    if (rc != 0) {
        tui_msg(t, 1, "save: cannot write '%s': %s", path, strerror(e));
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
