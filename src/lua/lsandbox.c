/* The sandbox for scenario files: an environment of pure functions whose
 * cost is linear in their input, and budgets of instructions, memory and
 * wall-clock time that the file can neither catch nor outlast.
 *
 * Why each part:
 * - A count hook spends the instruction budget; once it is spent, the hook
 *   fires on every instruction and raises again, so an error caught by the
 *   file's own pcall is raised anew at the next instruction, and the
 *   sandbox's pcall re-raises a spent budget as soon as it returns.
 * - A call hook checks the clock and the host's cancel flag before every
 *   call, C functions included: with string.rep, string.dump and the
 *   pattern functions (exponential backtracking, quadratic plain find)
 *   left out, and the memory budget bounding every string and table, no
 *   single call of the sandbox runs long, so the deadline holds.
 * - Strings' methods resolve through the string metatable, which the whole
 *   state shares: while the file runs, its __index is the sandbox's string
 *   table, so ("x").rep is nil there too.
 * - The garbage collector is stopped while the file runs, so that no
 *   finalizer of the host runs under the file's budgets or environment;
 *   the memory budget's refusal makes Lua collect (without finalizers) and
 *   try again. */
#define _GNU_SOURCE
#include "lsandbox.h"

#include <errno.h>
#include <fcntl.h>
#include <lauxlib.h>
#include <lualib.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "lscenario.h"
#include "lskipjet.h"

#define HOOK_STEP 1000 /* instructions between two count hooks */

enum { OVER_NONE, OVER_INSTRUCTIONS, OVER_MEMORY, OVER_TIME, OVER_CANCEL };

typedef struct Sandbox {
    long long instructions, memory;
    double seconds;
    long long left;            /* instructions left */
    struct timespec deadline;  /* CLOCK_MONOTONIC */
    atomic_int *cancel;        /* the host's flag, or NULL */
    int over;                  /* which budget stopped the chunk */
    int refused;               /* the memory budget refused an allocation */
    lua_Alloc f;               /* the state's allocator, wrapped */
    void *ud;
    long long used;            /* bytes allocated since the start */
} Sandbox;

static const char SANDBOX_KEY = 's';

static Sandbox *current(lua_State *L)
{
    lua_rawgetp(L, LUA_REGISTRYINDEX, &SANDBOX_KEY);
    Sandbox *s = lua_touserdata(L, -1);
    lua_pop(L, 1);
    return s;
}

static int past(const struct timespec *t)
{
    struct timespec now;
    clock_gettime(CLOCK_MONOTONIC, &now);
    return now.tv_sec > t->tv_sec || (now.tv_sec == t->tv_sec && now.tv_nsec >= t->tv_nsec);
}

/* Marks the budget that is spent, if any; returns s->over. */
static int check(Sandbox *s)
{
    if (s->over) return s->over;
    if (s->cancel && atomic_load(s->cancel)) s->over = OVER_CANCEL;
    else if (s->left <= 0) s->over = OVER_INSTRUCTIONS;
    else if (past(&s->deadline)) s->over = OVER_TIME;
    return s->over;
}

static const char *over_message(lua_State *L, const Sandbox *s)
{
    switch (s->over) {
    case OVER_INSTRUCTIONS:
        return lua_pushfstring(L, "exceeded its budget of %I instructions", (lua_Integer)s->instructions);
    case OVER_MEMORY:
        if (s->memory % (1 << 20) == 0)
            return lua_pushfstring(L, "exceeded its memory budget of %I MiB", (lua_Integer)(s->memory >> 20));
        return lua_pushfstring(L, "exceeded its memory budget of %I bytes", (lua_Integer)s->memory);
    case OVER_TIME:
        return lua_pushfstring(L, "exceeded its budget of %f s of wall-clock time", s->seconds);
    default:
        return lua_pushliteral(L, "interrupted!");
    }
}

static int raise_over(lua_State *L, Sandbox *s)
{
    over_message(L, s);
    return lua_error(L);
}

static void hook(lua_State *L, lua_Debug *ar)
{
    Sandbox *s = current(L);
    if (!s) return;
    if (ar->event == LUA_HOOKCOUNT) s->left -= s->over ? 1 : HOOK_STEP;
    if (!check(s)) return;
    /* from now on, every instruction raises */
    lua_sethook(L, hook, LUA_MASKCOUNT | LUA_MASKCALL, 1);
    raise_over(L, s);
}

static void *budget_alloc(void *ud, void *ptr, size_t osize, size_t nsize)
{
    Sandbox *s = ud;
    long long delta = (long long)nsize - (ptr ? (long long)osize : 0);
    if (nsize > 0 && delta > 0 && s->used + delta > s->memory) {
        s->refused = 1;
        return NULL; /* Lua collects and tries again, then raises a memory error */
    }
    void *p = s->f(s->ud, ptr, osize, nsize);
    if (p || nsize == 0) s->used += delta;
    return p;
}

/* pcall that re-raises a spent budget instead of returning it */
static int sandbox_pcall(lua_State *L)
{
    luaL_checkany(L, 1);
    lua_pushboolean(L, 1);
    lua_insert(L, 1);
    int st = lua_pcall(L, lua_gettop(L) - 2, LUA_MULTRET, 0);
    Sandbox *s = current(L);
    if (s && st == LUA_ERRMEM && s->refused && !s->over) s->over = OVER_MEMORY;
    if (s && check(s)) return raise_over(L, s);
    if (st == LUA_ERRMEM) return lua_error(L); /* out of memory is not the file's to catch */
    if (st != LUA_OK) {
        lua_pushboolean(L, 0);
        lua_replace(L, 1);
    }
    return lua_gettop(L);
}

/* {==== the environment ====} */

static void copy_fields(lua_State *L, const char *lib, const char *const *names)
{
    lua_newtable(L);
    lua_getglobal(L, lib);
    for (int i = 0; names[i]; i++) {
        lua_getfield(L, -1, names[i]);
        lua_setfield(L, -3, names[i]);
    }
    lua_pop(L, 1);
}

/* the string functions of the sandbox: each linear in its arguments */
static const char *const string_names[] = {"byte", "char", "format", "len", "lower",
                                           "reverse", "sub", "upper", NULL};

static void push_sandbox(lua_State *L)
{
    static const char *const base[] = {"assert", "error", "ipairs", "next", "pairs", "select", "tonumber",
                                       "tostring", "type", "rawequal", "rawlen", NULL};
    static const char *const tab[] = {"concat", "insert", "remove", "unpack", NULL};
    static const char *const math_[] = {"abs", "ceil", "cos", "deg", "exp", "floor", "fmod", "huge", "log",
                                        "max", "min", "pi", "rad", "sin", "sqrt", "tan", "tointeger",
                                        "type", "ult", "maxinteger", "mininteger", "atan", "asin", "acos",
                                        "modf", NULL};
    luaL_checkstack(L, 4, "sandbox");
    lua_newtable(L);
    for (int i = 0; base[i]; i++) {
        lua_getglobal(L, base[i]);
        lua_setfield(L, -2, base[i]);
    }
    lua_pushcfunction(L, sandbox_pcall);
    lua_setfield(L, -2, "pcall");
    copy_fields(L, "string", string_names);
    lua_setfield(L, -2, "string");
    copy_fields(L, "table", tab);
    lua_setfield(L, -2, "table");
    copy_fields(L, "math", math_);
    lua_setfield(L, -2, "math");
}

/* {==== running a chunk ====} */

static void fill(Sandbox *s, const SjlBudgets *b, atomic_int *cancel)
{
    memset(s, 0, sizeof *s);
    s->instructions = b && b->instructions > 0 ? b->instructions : SJL_SANDBOX_INSTRUCTIONS;
    s->memory = b && b->memory > 0 ? b->memory : SJL_SANDBOX_MEMORY;
    s->seconds = b && b->seconds > 0 ? b->seconds : SJL_SANDBOX_SECONDS;
    s->left = s->instructions;
    s->cancel = cancel;
    clock_gettime(CLOCK_MONOTONIC, &s->deadline);
    double whole = (double)(long long)s->seconds;
    s->deadline.tv_sec += (time_t)whole;
    s->deadline.tv_nsec += (long)((s->seconds - whole) * 1e9);
    if (s->deadline.tv_nsec >= 1000000000L) s->deadline.tv_sec++, s->deadline.tv_nsec -= 1000000000L;
}

/* What the run changes in the state, to be put back afterwards. */
typedef struct Saved {
    void *outer;     /* the sandbox this one runs in, if any */
    lua_Hook hook;
    int mask, count;
    int gc_running;
    int str_mt;      /* stack index of the string metatable, 0: none */
    int str_index;   /* stack index of its original __index */
} Saved;

static void enter(lua_State *L, Sandbox *s, Saved *sv, int env)
{
    sv->outer = current(L);
    sv->hook = lua_gethook(L);
    sv->mask = lua_gethookmask(L);
    sv->count = lua_gethookcount(L);
    sv->gc_running = lua_gc(L, LUA_GCISRUNNING);
    sv->str_mt = sv->str_index = 0;
    lua_pushliteral(L, "");
    if (lua_getmetatable(L, -1)) {
        lua_remove(L, -2);
        sv->str_mt = lua_gettop(L);
        lua_getfield(L, sv->str_mt, "__index");
        sv->str_index = lua_gettop(L);
        lua_getfield(L, env, "string");
        lua_setfield(L, sv->str_mt, "__index");
    } else {
        lua_pop(L, 1);
    }
    lua_pushlightuserdata(L, s);
    lua_rawsetp(L, LUA_REGISTRYINDEX, &SANDBOX_KEY);
    lua_gc(L, LUA_GCSTOP);
    s->f = lua_getallocf(L, &s->ud);
    lua_setallocf(L, budget_alloc, s);
    lua_sethook(L, hook, LUA_MASKCOUNT | LUA_MASKCALL, HOOK_STEP);
}

static void leave(lua_State *L, Sandbox *s, const Saved *sv)
{
    lua_sethook(L, sv->hook, sv->mask, sv->count);
    lua_setallocf(L, s->f, s->ud);
    if (sv->gc_running) lua_gc(L, LUA_GCRESTART);
    lua_pushlightuserdata(L, sv->outer);
    lua_rawsetp(L, LUA_REGISTRYINDEX, &SANDBOX_KEY);
    if (sv->str_mt) {
        lua_pushvalue(L, sv->str_index);
        lua_setfield(L, sv->str_mt, "__index");
    }
}

/* sjl_run_sandboxed with the fields of the table at extra (an absolute
 * index; 0: none) added to the sandbox */
static int run_sandboxed_with(lua_State *L, const SjlBudgets *b, int extra)
{
    if (!lua_checkstack(L, 8)) return LUA_ERRMEM;
    int fn = lua_gettop(L);
    push_sandbox(L);
    if (extra) {
        lua_pushnil(L);
        while (lua_next(L, extra)) {
            lua_pushvalue(L, -2);
            lua_insert(L, -2);
            lua_rawset(L, -4);
        }
    }
    lua_pushvalue(L, -1);
    if (!lua_setupvalue(L, fn, 1)) lua_pop(L, 1);
    int env = lua_gettop(L);
    Sandbox s;
    fill(&s, b, sjl_get_cancel(L));
    Saved sv;
    enter(L, &s, &sv, env);
    lua_pushvalue(L, fn);
    int rc = lua_pcall(L, 0, 1, 0);
    leave(L, &s, &sv);
    if (rc == LUA_ERRMEM && s.refused && !s.over) s.over = OVER_MEMORY;
    /* stack: fn env [mt index] result */
    if (rc != LUA_OK && s.over) {
        lua_pop(L, 1);
        over_message(L, &s);
    }
    lua_replace(L, fn);
    lua_settop(L, fn);
    return rc;
}

int sjl_run_sandboxed(lua_State *L, const SjlBudgets *b)
{
    return run_sandboxed_with(L, b, 0);
}

/* {==== scenario files ====} */

/* The file's stem as a scenario name: cut to the name's 63 bytes (at a
 * UTF-8 boundary), control characters as '_'. */
static const char *stem(lua_State *L, const char *path)
{
    const char *b = strrchr(path, '/');
    b = b ? b + 1 : path;
    const char *dot = strrchr(b, '.');
    size_t n = dot && dot > b ? (size_t)(dot - b) : strlen(b);
    char name[sizeof((SjScenario *)0)->name];
    if (n >= sizeof name) {
        n = sizeof name - 1;
        while (n > 0 && ((unsigned char)b[n] & 0xC0) == 0x80) n--; /* b[n] continues a character */
    }
    for (size_t i = 0; i < n; i++) name[i] = (unsigned char)b[i] < 32 || b[i] == 127 ? '_' : b[i];
    return lua_pushlstring(L, name, n);
}

/* Reads a whole regular file of at most SJL_SANDBOX_SOURCE_MAX bytes into
 * a Lua string on the stack; returns NULL with a message pushed. */
static const char *read_source(lua_State *L, const char *path, size_t *len)
{
    /* O_NONBLOCK: a FIFO must not block the open */
    int fd = open(path, O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) {
        lua_pushfstring(L, "cannot open %s: %s", path, strerror(errno));
        return NULL;
    }
    struct stat st;
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        close(fd);
        lua_pushfstring(L, "cannot open %s: not a regular file", path);
        return NULL;
    }
    if (st.st_size > SJL_SANDBOX_SOURCE_MAX) {
        close(fd);
        lua_pushfstring(L, "%s: a scenario file may have at most %d MiB of source (it has %I bytes)", path,
                        SJL_SANDBOX_SOURCE_MAX >> 20, (lua_Integer)st.st_size);
        return NULL;
    }
    luaL_Buffer buf;
    char *p = luaL_buffinitsize(L, &buf, (size_t)st.st_size + 1);
    size_t n = 0, cap = (size_t)st.st_size + 1;
    for (;;) {
        ssize_t r = read(fd, p + n, cap - n);
        if (r < 0 && errno == EINTR) continue;
        if (r < 0) {
            int e = errno;
            close(fd);
            lua_pushfstring(L, "cannot read %s: %s", path, strerror(e));
            return NULL;
        }
        if (r == 0) break;
        n += (size_t)r;
        if (n == cap) { /* the file grew since fstat */
            close(fd);
            lua_pushfstring(L, "%s: a scenario file may have at most %d MiB of source", path,
                            SJL_SANDBOX_SOURCE_MAX >> 20);
            return NULL;
        }
    }
    close(fd);
    luaL_pushresultsize(&buf, n);
    return lua_tolstring(L, -1, len);
}

int sjl_dofile_sandboxed(lua_State *L, const char *path, int extra)
{
    if (extra) extra = lua_absindex(L, extra);
    luaL_checkstack(L, 4, "sandbox");
    size_t len;
    const char *src = read_source(L, path, &len);
    if (!src) return LUA_ERRFILE;
    const char *chunkname = lua_pushfstring(L, "@%s", path);
    int rc = luaL_loadbufferx(L, src, len, chunkname, "t");
    lua_remove(L, -2);
    lua_remove(L, -2);
    if (rc == LUA_OK) rc = run_sandboxed_with(L, NULL, extra);
    if (rc != LUA_OK) {
        /* runtime errors carry "path:line:" already; the budgets' do not */
        const char *m = lua_tostring(L, -1);
        if (!m) m = "(error object is not a string)";
        if (strncmp(m, path, strlen(path)) != 0) {
            lua_pushfstring(L, "%s: %s", path, m);
            lua_remove(L, -2);
        }
    }
    return rc;
}

/* Loads the chunk text at the top (chunk name chunkname), runs it in the
 * sandbox and leaves its result in place of the text; raises with label. */
static void run_text(lua_State *L, const char *chunkname, const char *label, const SjlBudgets *b)
{
    size_t len;
    const char *src = lua_tolstring(L, -1, &len);
    if (luaL_loadbufferx(L, src, len, chunkname, "t") != LUA_OK) lua_error(L);
    lua_remove(L, -2);
    if (sjl_run_sandboxed(L, b) != LUA_OK) {
        /* runtime errors carry "path:line:" already; the budgets' do not */
        const char *m = lua_tostring(L, -1);
        if (!m) m = "(error object is not a string)";
        if (strncmp(m, chunkname + 1, strlen(chunkname + 1)) != 0)
            m = lua_pushfstring(L, "%s: %s%s", label, strncmp(m, "exceeded", 8) ? "" : "scenario file ", m);
        lua_pushstring(L, m);
        lua_error(L);
    }
    if (!lua_istable(L, -1))
        luaL_error(L, "%s: a scenario file must return a table (got %s)", label, luaL_typename(L, -1));
}

static int validate(lua_State *L)
{
    if (sjl_toscenario_msg(L, 1, &(SjScenario){0})) return lua_error(L);
    sjl_pushscenario_from(L, 1);
    return 1;
}

/* The table at the top -> a scenario object in its place; the tables it
 * names as files are found from the folder of `file` (NULL: the current
 * directory), sandboxed. */
static void validate_and_push(lua_State *L, const char *label, const char *file)
{
    luaL_checkstack(L, 6, "scenario");
    int t = lua_gettop(L);
    sjl_table_dir_save(L);
    sjl_table_dir_set(L, file, 1);
    lua_pushcfunction(L, validate);
    lua_pushvalue(L, t);
    int rc = lua_pcall(L, 1, 1, 0);
    sjl_table_dir_restore(L, t + 1);
    if (rc != LUA_OK) luaL_error(L, "%s: %s", label, lua_tostring(L, -1));
    lua_replace(L, t);
    lua_settop(L, t);
}

int sjl_load_scenario_file(lua_State *L, const char *path, const char *label, const SjlBudgets *b)
{
    if (!label) label = path;
    size_t len;
    if (!read_source(L, path, &len)) return lua_error(L);
    const char *chunkname = lua_pushfstring(L, "@%s", path);
    lua_insert(L, -2);
    run_text(L, chunkname, label, b);
    lua_remove(L, -2); /* the chunk name */
    lua_getfield(L, -1, "name");
    int has_name = !lua_isnil(L, -1);
    lua_pop(L, 1);
    if (!has_name) {
        stem(L, path);
        lua_setfield(L, -2, "name");
    }
    validate_and_push(L, label, path);
    return 1;
}

int sjl_load_source(lua_State *L, const char *src, size_t len, const char *label, const SjlBudgets *b)
{
    const char *chunkname = lua_pushfstring(L, "=%s", label);
    lua_pushlstring(L, src, len);
    run_text(L, chunkname, label, b);
    lua_remove(L, -2);
    validate_and_push(L, label, NULL);
    return 1;
}

/* {==== loading in a state of its own ====} */

typedef struct Isolated {
    const char *path;
    const SjlBudgets *b;
    char *src;
} Isolated;

static int isolated_main(lua_State *L)
{
    Isolated *job = lua_touserdata(L, 1);
    sjl_load_scenario_file(L, job->path, job->path, job->b);
    size_t len;
    const char *s = luaL_tolstring(L, -1, &len);
    job->src = malloc(len + 1);
    if (!job->src) return luaL_error(L, "%s: out of memory", job->path);
    memcpy(job->src, s, len + 1);
    return 0;
}

int sjl_load_isolated(const char *path, const SjlBudgets *b, atomic_int *cancel, char **src, SjErr *err)
{
    *src = NULL;
    lua_State *L = luaL_newstate();
    if (!L) return sj_err(err, SJ_ENOMEM, "%.200s: out of memory", path);
    static const luaL_Reg libs[] = {{LUA_GNAME, luaopen_base},       {LUA_STRLIBNAME, luaopen_string},
                                    {LUA_TABLIBNAME, luaopen_table}, {LUA_MATHLIBNAME, luaopen_math},
                                    {"skipjet", luaopen_skipjet},    {NULL, NULL}};
    for (const luaL_Reg *l = libs; l->name; l++) {
        luaL_requiref(L, l->name, l->func, 1);
        lua_pop(L, 1);
    }
    sjl_set_cancel(L, cancel);
    Isolated job = {path, b, NULL};
    lua_pushcfunction(L, isolated_main);
    lua_pushlightuserdata(L, &job);
    int rc = lua_pcall(L, 1, 0, 0);
    if (rc != LUA_OK) {
        const char *m = lua_tostring(L, -1);
        sj_err(err, cancel && atomic_load(cancel) ? SJ_EINTR : SJ_EINVAL, "%s", m ? m : "(error object is not a string)");
        free(job.src);
        job.src = NULL;
    }
    lua_close(L);
    *src = job.src;
    return job.src ? SJ_OK : (err ? err->code : SJ_EINVAL);
}
