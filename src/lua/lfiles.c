/* sj.write_file, sj.mkdir, sj.isatty: what mission scripts need of the
 * file system, so that they neither shell out (os.execute("mkdir -p"),
 * io.popen("test -t 2")) nor write half files. */
#define _GNU_SOURCE
#include <errno.h>
#include <lauxlib.h>
#include <lualib.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "atomic_file.h"
#include "lskipjet.h"

/* sj.write_file(path, data): data is a string or a list of strings (and
 * numbers), written one after the other; the file is written whole or not
 * at all (atomic_file.h). Returns the number of bytes. */
static int l_write_file(lua_State *L)
{
    const char *path = luaL_checkstring(L, 1);
    int list = lua_istable(L, 2);
    if (!list) luaL_checkstring(L, 2);
    lua_Integer n = list ? luaL_len(L, 2) : 1;
    for (lua_Integer i = 1; list && i <= n; i++) {
        int t = lua_geti(L, 2, i);
        if (t != LUA_TSTRING && t != LUA_TNUMBER)
            return luaL_error(L, "write_file: data[%I] must be a string (got %s)", i, luaL_typename(L, -1));
        lua_pop(L, 1);
    }
    /* the parts are checked: nothing below raises until commit or abort */
    SjErr err = {0};
    SjAtomicFile f;
    int rc = sj_afile_open(&f, path, 0, &err);
    size_t total = 0;
    for (lua_Integer i = 1; rc == SJ_OK && i <= n; i++) {
        size_t len;
        if (list) lua_geti(L, 2, i);
        const char *s = lua_tolstring(L, list ? -1 : 2, &len);
        rc = sj_afile_write(&f, s, len, &err);
        total += len;
        if (list) lua_pop(L, 1);
    }
    if (rc == SJ_OK) rc = sj_afile_commit(&f, &err);
    else sj_afile_abort(&f);
    if (rc != SJ_OK) return luaL_error(L, "write_file: %s", err.msg);
    lua_pushinteger(L, (lua_Integer)total);
    return 1;
}

/* sj.mkdir(path): creates the folder and its missing parents (mode 0777
 * less the umask); a folder that exists already is fine. Returns path. */
static int l_mkdir(lua_State *L)
{
    size_t len;
    const char *path = luaL_checklstring(L, 1, &len);
    if (!len) return luaL_error(L, "mkdir: empty path");
    char *p = malloc(len + 1);
    if (!p) return luaL_error(L, "mkdir: out of memory");
    memcpy(p, path, len + 1);
    int e = 0;
    for (char *s = p + 1; !e; s++) {
        if (*s != '/' && *s != '\0') continue;
        char c = *s;
        *s = '\0';
        struct stat st;
        if (mkdir(p, 0777) != 0 && errno != EEXIST) e = errno;
        else if (stat(p, &st) != 0) e = errno;
        else if (!S_ISDIR(st.st_mode)) e = ENOTDIR;
        *s = c;
        if (!c) break;
    }
    if (e) {
        lua_pushfstring(L, "mkdir: cannot create '%s': %s", p, strerror(e));
        free(p);
        return lua_error(L);
    }
    free(p);
    lua_settop(L, 1);
    return 1;
}

/* sj.isatty(stream): stream is io.stdin/io.stdout/io.stderr (or any open
 * Lua file), a descriptor number, or "stdin"/"stdout"/"stderr". */
static int l_isatty(lua_State *L)
{
    int fd = -1;
    luaL_Stream *s = luaL_testudata(L, 1, LUA_FILEHANDLE);
    if (s) {
        if (!s->closef) return luaL_argerror(L, 1, "closed file");
        fd = fileno(s->f);
    } else if (lua_type(L, 1) == LUA_TNUMBER) {
        fd = (int)luaL_checkinteger(L, 1);
    } else {
        static const char *const names[] = {"stdin", "stdout", "stderr", NULL};
        fd = luaL_checkoption(L, 1, NULL, names);
    }
    lua_pushboolean(L, fd >= 0 && isatty(fd));
    return 1;
}

void sjl_open_files(lua_State *L)
{
    static const luaL_Reg f[] = {
        {"write_file", l_write_file}, {"mkdir", l_mkdir}, {"isatty", l_isatty}, {NULL, NULL}};
    luaL_setfuncs(L, f, 0);
}
