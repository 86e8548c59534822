/* The batch command lines: `skipjet sweep PLAN.lua --out DIR ...` and
 * `skipjet merge [--out DIR] DIR...` (see share/doc/batch.md). Each
 * returns the program's exit status: 0 done, 1 error, 2 usage, 130
 * interrupted (a resume goes on from there). */
#ifndef SJ_SWEEP_H
#define SJ_SWEEP_H

int sj_cmd_sweep(int argc, char **argv);
int sj_cmd_merge(int argc, char **argv);

extern const char sj_sweep_usage[];

#endif
