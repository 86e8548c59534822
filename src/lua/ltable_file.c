/* Table files of a scenario (engine.isp_table = "my-engine.csv"): where
 * they are found and how they are read. A scenario file's tables are found
 * in its own folder and, because the file is untrusted data, only there and
 * below: no ".." component, and the resolved path (symbolic links
 * followed) must stay inside the folder; so are a sweep plan's. A script's
 * tables (sj.scenario in a script or the console) are found from the
 * current directory, any path allowed. The folder and the rule are the
 * state's (sjl_table_dir_set). */
#define _GNU_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "lsandbox.h"
#include "lscenario.h"

static const char DIR_KEY = 'd';     /* registry: the folder (string) or nil */
static const char SANDBOX_KEY = 's'; /* registry: boolean */

void sjl_table_dir_save(lua_State *L)
{
    lua_rawgetp(L, LUA_REGISTRYINDEX, &DIR_KEY);
    lua_rawgetp(L, LUA_REGISTRYINDEX, &SANDBOX_KEY);
}

static void set_dir(lua_State *L, int dir, int sandbox)
{
    lua_pushvalue(L, dir);
    lua_rawsetp(L, LUA_REGISTRYINDEX, &DIR_KEY);
    lua_pushvalue(L, sandbox);
    lua_rawsetp(L, LUA_REGISTRYINDEX, &SANDBOX_KEY);
}

void sjl_table_dir_restore(lua_State *L, int saved)
{
    saved = lua_absindex(L, saved);
    set_dir(L, saved, saved + 1);
}

void sjl_table_dir_set(lua_State *L, const char *file, int sandboxed)
{
    const char *slash = file ? strrchr(file, '/') : NULL;
    if (!file) lua_pushnil(L);
    else if (!slash) lua_pushliteral(L, ".");
    else if (slash == file) lua_pushliteral(L, "/");
    else lua_pushlstring(L, file, (size_t)(slash - file));
    lua_pushboolean(L, sandboxed);
    set_dir(L, -2, -1);
    lua_pop(L, 2);
}

/* a ".." component anywhere in the path */
static int has_dotdot(const char *p)
{
    for (const char *s = p; (s = strstr(s, "..")) != NULL; s += 2)
        if ((s == p || s[-1] == '/') && (s[2] == 0 || s[2] == '/')) return 1;
    return 0;
}

/* Resolves the user's path into buf; pushes a message and returns -1 when
 * the path is not allowed. */
static int resolve(lua_State *L, const char *field, const char *path, char *buf, size_t n)
{
    lua_rawgetp(L, LUA_REGISTRYINDEX, &DIR_KEY);
    const char *dir = lua_tostring(L, -1);
    lua_rawgetp(L, LUA_REGISTRYINDEX, &SANDBOX_KEY);
    int sandboxed = lua_toboolean(L, -1);
    lua_pop(L, 1);
    if (path[0] == '/' || !dir) snprintf(buf, n, "%s", path);
    else snprintf(buf, n, "%s/%s", dir, path);
    if (!sandboxed) {
        lua_pop(L, 1);
        return 0;
    }
    if (has_dotdot(path)) {
        lua_pop(L, 1);
        lua_pushfstring(L, "%s: \"%s\": a scenario or plan file reads tables only from its own folder and below (no ..)",
                        field, path);
        return -1;
    }
    char rdir[PATH_MAX], rfile[PATH_MAX];
    int inside = 0;
    if (realpath(dir ? dir : ".", rdir) && realpath(buf, rfile)) {
        size_t k = strlen(rdir);
        inside = !strncmp(rfile, rdir, k) && (rfile[k] == '/' || (k == 1 && rdir[0] == '/'));
    } else if (errno == ENOENT && path[0] != '/') {
        inside = 1; /* a relative path without "..": the open says it is missing */
    }
    lua_pop(L, 1);
    if (!inside) {
        lua_pushfstring(L, "%s: \"%s\": a scenario or plan file reads tables only from its own folder and below", field,
                        path);
        return -1;
    }
    return 0;
}

/* Reads the regular file at path (at most SJ_GRID_FILE_MAX bytes) onto
 * the stack; pushes a message and returns -1 on failure. */
static int read_file(lua_State *L, const char *field, const char *shown, const char *path)
{
    int fd = open(path, O_RDONLY | O_CLOEXEC | O_NONBLOCK); /* a FIFO must not block the open */
    if (fd < 0) {
        lua_pushfstring(L, "%s: cannot open \"%s\": %s", field, shown, strerror(errno));
        return -1;
    }
    struct stat st;
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        close(fd);
        lua_pushfstring(L, "%s: cannot open \"%s\": not a regular file", field, shown);
        return -1;
    }
    if (st.st_size > SJ_GRID_FILE_MAX) {
        close(fd);
        lua_pushfstring(L, "%s: \"%s\": a table file may have at most %d KiB (it has %I bytes)", field, shown,
                        SJ_GRID_FILE_MAX >> 10, (lua_Integer)st.st_size);
        return -1;
    }
    luaL_Buffer b;
    size_t cap = (size_t)st.st_size + 1, len = 0;
    char *p = luaL_buffinitsize(L, &b, cap);
    int e = 0, grew = 0;
    for (;;) {
        ssize_t r = read(fd, p + len, cap - len);
        if (r < 0 && errno == EINTR) continue;
        if (r <= 0) {
            e = r < 0 ? errno : 0;
            break;
        }
        len += (size_t)r;
        if (len == cap) { /* the file grew since fstat */
            grew = 1;
            break;
        }
    }
    close(fd);
    if (e || grew) {
        luaL_pushresultsize(&b, 0);
        lua_pop(L, 1);
        if (grew)
            lua_pushfstring(L, "%s: \"%s\": a table file may have at most %d KiB", field, shown, SJ_GRID_FILE_MAX >> 10);
        else
            lua_pushfstring(L, "%s: cannot read \"%s\": %s", field, shown, strerror(e));
        return -1;
    }
    luaL_pushresultsize(&b, len);
    return 0;
}

int sjl_table_file(lua_State *L, const char *field, int idx, SjGrid *g)
{
    size_t plen;
    const char *path = lua_tolstring(L, idx, &plen);
    char shown[64], full[PATH_MAX];
    sjl_printable(path, plen, shown, sizeof shown);
    if (plen == 0 || strlen(path) != plen || plen >= PATH_MAX - 1) {
        lua_pushfstring(L, "%s: \"%s\": not a file name", field, shown);
        return -1;
    }
    if (resolve(L, field, path, full, sizeof full) || read_file(L, field, shown, full)) return -1;
    size_t len;
    const char *text = lua_tolstring(L, -1, &len);
    SjErr err;
    int rc = sj_grid_parse_csv(text, len, field, shown, g, &err);
    lua_pop(L, 1);
    if (rc) {
        lua_pushstring(L, err.msg);
        return -1;
    }
    return 0;
}
