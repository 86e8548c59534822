/* skipjet's command line: the TUI (default), `run` for mission scripts,
 * --help and --version. Exit status: 0 success, 1 error, 2 usage, 130
 * interrupted. */
#include <stdio.h>
#include <string.h>

#include <lauxlib.h>

#include "config.h"
#include "earth.h"
#include "flight.h"
#include "lskipjet.h"
#include "script.h"
#include "sweep.h"
#if SJ_HAVE_TUI
#include "tui.h"
#endif

static const char usage[] =
    "usage: skipjet [FILE.lua]              open the TUI (on a scenario file)\n"
    "       skipjet run SCRIPT.lua [ARGS]   run a mission script without a terminal UI\n"
    "       skipjet run -e CODE [ARGS]      run a Lua chunk given on the command line\n"
    "       skipjet sweep PLAN.lua --out DIR [--threads N] [--shard K/N | --shards N] [--resume]\n"
    "                                       run a batch plan (grid, samples, Monte Carlo) into DIR\n"
    "       skipjet merge [--out DIR] DIR...  join the shard folders of one plan\n"
    "       skipjet --help | --version\n";

static void help(void)
{
    printf("skipjet %s - simulate and optimise skip trajectories of a ramjet vehicle\n\n%s\n", SKIPJET_VERSION,
           usage);
    puts("Mission scripts get the full Lua 5.4 standard library, `skipjet` preloaded");
    puts("(local sj = require \"skipjet\"), and `arg` as the lua interpreter gives it.");
    puts("A Lua error prints its message and a traceback and exits 1; Ctrl-C stops a");
    puts("running script or simulation and exits 130.\n");
    puts("Environment:");
    puts("  SKIPJET_DATA      folder with presets and tables (default: the shipped share/skipjet)");
    puts("  SKIPJET_LUA       folder with the skipjet.* Lua modules");
    puts("  SKIPJET_GNUPLOT   the gnuplot program to use for plots (default: gnuplot on PATH)");
    puts("  NO_COLOR          the TUI draws without colours");
    puts("  SKIPJET_PROGRESS  0: no progress lines of long work; 1: plain lines even on a terminal");
    puts("  SKIPJET_PROGRESS_EVERY  seconds between plain progress lines (default 10)");
    puts("  SKIPJET_SHARDS    the shard count of a Kubernetes indexed job (with JOB_COMPLETION_INDEX)");
    puts("  SKIPJET_CHECKPOINT_S  seconds between the checkpoints of a sweep's manifest (default 1)\n");
    puts("Batch plans (skipjet sweep) are read in the scenario files' sandbox; they write");
    puts("points.csv, stats.csv, events.csv and a manifest into DIR, byte-identical whatever");
    puts("the threads, shards (--shard, or Slurm/Kubernetes/MPI variables) and resumes.\n");
    printf("Documentation: man skipjet, and in %s:\n", SKIPJET_DOCDIR);
    puts("  lua-api.md (the Lua API with examples), batch.md (plans, sweeps, shards,");
    puts("  resume, statistics), tui.md (the terminal UI), model.md, optimisers.md, paper.md.");
    printf("Example scripts: %s/examples/\n", SKIPJET_DOCDIR);
    puts("(In the source tree: share/doc/ and scripts/examples/.)");
}

static int report(lua_State *L, int rc)
{
    if (rc == LUA_OK) return 0;
    const char *msg = lua_tostring(L, -1);
    int intr = sj_script_interrupted() || (msg && strstr(msg, "interrupted!"));
    fprintf(stderr, "skipjet: %s\n", msg ? msg : "(error without a message)");
    return intr ? 130 : 1;
}

static int cmd_run(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "skipjet: run needs a script\n%s", usage);
        return 2;
    }
    lua_State *L = sj_script_new();
    if (!L) {
        fprintf(stderr, "skipjet: cannot create a Lua state (out of memory)\n");
        return 1;
    }
    sj_script_catch_sigint(L);
    int rc;
    if (!strcmp(argv[2], "-e")) {
        if (argc < 4) {
            fprintf(stderr, "skipjet: run -e needs a chunk\n");
            lua_close(L);
            return 2;
        }
        lua_createtable(L, argc - 4, 4);
        for (int i = 0; i < argc; i++) lua_pushstring(L, argv[i]), lua_rawseti(L, -2, i - 3);
        lua_setglobal(L, "arg");
        rc = luaL_loadbuffer(L, argv[3], strlen(argv[3]), "=(command line)");
        /* the ARGS after the chunk are its `...` too, as for a script */
        if (rc == LUA_OK && !lua_checkstack(L, argc)) rc = LUA_ERRMEM, lua_pushliteral(L, "too many arguments");
        if (rc == LUA_OK) {
            for (int i = 4; i < argc; i++) lua_pushstring(L, argv[i]);
            rc = sj_script_pcall(L, argc - 4, 0);
        }
    } else {
        rc = sj_script_run_file(L, argv[2], argc, argv, 2);
    }
    int status = report(L, rc);
    fflush(stdout);
    lua_close(L);
    return status;
}

#if !SJ_HAVE_TUI
/* without the TUI: run the scenario and print its summary */
static int cmd_summary(const char *file)
{
    lua_State *L = sj_script_new();
    sj_script_catch_sigint(L);
    const char *code =
        "local sj = require 'skipjet'\n"
        "local sc = arg and arg[1] and sj.load(arg[1]) or sj.preset('fig7')\n"
        "local s = sj.simulate(sc).summary\n"
        "print(string.format('scenario %s (%s): range %.1f km (basic %.1f, descent %.1f), duration %.1f s',"
        " sc.name, sc.mode, s.range/1e3, s.range_basic/1e3, s.range_descent/1e3, s.duration))\n"
        "print(string.format('burns %d, burn time %.1f s, fuel used %.1f kg, mean speed %.1f m/s, end %s',"
        " s.burns, s.burn_time, s.fuel_used, s.mean_speed, s.end_reason))\n";
    lua_createtable(L, 1, 0);
    if (file) lua_pushstring(L, file), lua_rawseti(L, -2, 1);
    lua_setglobal(L, "arg");
    int rc = luaL_loadbuffer(L, code, strlen(code), "=skipjet");
    if (rc == LUA_OK) rc = sj_script_pcall(L, 0, 0);
    int status = report(L, rc);
    lua_close(L);
    return status;
}
#endif

int main(int argc, char **argv)
{
    if (argc > 1 && (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h"))) {
        help();
        return 0;
    }
    if (argc > 1 && (!strcmp(argv[1], "--version") || !strcmp(argv[1], "-V"))) {
        printf("skipjet %s\n", SKIPJET_VERSION);
        return 0;
    }
    if (argc > 1 && !strcmp(argv[1], "run")) return cmd_run(argc, argv);
    if (argc > 1 && !strcmp(argv[1], "sweep")) return sj_cmd_sweep(argc, argv);
    if (argc > 1 && !strcmp(argv[1], "merge")) return sj_cmd_merge(argc, argv);
    if (argc > 2 || (argc == 2 && argv[1][0] == '-')) {
        fprintf(stderr, "skipjet: unknown arguments\n%s", usage);
        return 2;
    }
#if SJ_HAVE_TUI
    return sj_tui_main(argc > 1 ? argv[1] : NULL);
#else
    return cmd_summary(argc > 1 ? argv[1] : NULL);
#endif
}
