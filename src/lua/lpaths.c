/* Where the binding finds shipped files: presets and tables (share/skipjet)
 * and the skipjet.* Lua modules. $SKIPJET_DATA / $SKIPJET_LUA first; then,
 * for a program or skipjet.so that runs from its build tree, the source
 * tree it was built from; else the install folders of config.h. No build
 * path is compiled in: meson writes the file skipjet-uninstalled (the
 * source root, one line) at the build root, and a binary that finds it a
 * few folders above itself is running uninstalled. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <limits.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "config.h"
#include "lskipjet.h"

/* how far above the binary the build root may be (build/src/lua/skipjet.so) */
enum { MARKER_MAX_UP = 3 };

static int is_file(const char *p)
{
    struct stat st;
    return stat(p, &st) == 0 && S_ISREG(st.st_mode);
}

static int is_dir(const char *p)
{
    struct stat st;
    return stat(p, &st) == 0 && S_ISDIR(st.st_mode);
}

/* Reads the source root from the marker in the folder of `file` or up to
 * MARKER_MAX_UP folders above it. 0 when found (root written into out). */
static int root_from_marker(const char *file, char *out, size_t n)
{
    char dir[PATH_MAX], marker[PATH_MAX + 32];
    if (!realpath(file, dir)) return -1;
    for (int up = 0; up <= MARKER_MAX_UP; up++) {
        char *slash = strrchr(dir, '/');
        if (!slash || slash == dir) return -1;
        *slash = 0;
        snprintf(marker, sizeof marker, "%s/skipjet-uninstalled", dir);
        FILE *f = fopen(marker, "r");
        if (!f) continue;
        char *line = fgets(out, (int)n, f);
        fclose(f);
        if (!line) return -1;
        out[strcspn(out, "\n")] = 0;
        snprintf(marker, sizeof marker, "%s/share/skipjet", out);
        return out[0] == '/' && is_dir(marker) ? 0 : -1;
    }
    return -1;
}

static char source_root[PATH_MAX];
static pthread_once_t source_once = PTHREAD_ONCE_INIT;

/* the file holding this code (skipjet.so, or the program), then the
 * running program (a host that links the binding statically) */
static void find_source_root(void)
{
    Dl_info info;
    if (dladdr((void *)luaopen_skipjet, &info) && info.dli_fname && strchr(info.dli_fname, '/') &&
        root_from_marker(info.dli_fname, source_root, sizeof source_root) == 0)
        return;
    if (root_from_marker("/proc/self/exe", source_root, sizeof source_root) == 0) return;
    source_root[0] = 0;
}

static int find_in(const char *env, const char *src_sub, const char *installed, const char *rel, char *buf,
                   size_t n)
{
    const char *e = getenv(env);
    if (e && *e) {
        snprintf(buf, n, "%s/%s", e, rel);
        if (is_file(buf)) return 0;
    }
    pthread_once(&source_once, find_source_root);
    if (source_root[0]) {
        snprintf(buf, n, "%s/%s/%s", source_root, src_sub, rel);
        if (is_file(buf)) return 0;
    }
    snprintf(buf, n, "%s/%s", installed, rel);
    return is_file(buf) ? 0 : -1;
}

int sjl_find_data(const char *rel, char *buf, size_t n)
{
    return find_in("SKIPJET_DATA", "share/skipjet", SKIPJET_DATADIR, rel, buf, n);
}

int sjl_find_lua(const char *rel, char *buf, size_t n)
{
    return find_in("SKIPJET_LUA", "lua", SKIPJET_LUADIR, rel, buf, n);
}
