/* The method names the TUI completes (sj_opt_method_name) are the names
 * sj_opt_method_check accepts: every listed name passes the check, the
 * list has no repeats, it holds adaptive, NLopt's subplex and (exactly
 * when pagmo is built) pagmo's CMA-ES and NSGA-II, and every
 * derivative-free NLopt algorithm the check takes is listed. TAP. */
#include <nlopt.h>
#include <stdio.h>
#include <string.h>

#include "minimize.h"
#include "tap.h"

#define MAXN 256

int main(void)
{
    static char names[MAXN][64];
    int n = 0;
    while (n < MAXN && sj_opt_method_name(n, names[n], sizeof names[n])) n++;
    tap_ok(n > 10 && n < MAXN, "the list ends (%d names)", n);
    int bad = 0, dup = 0;
    for (int i = 0; i < n; i++) {
        SjErr e = {0};
        if (sj_opt_method_check(names[i], &e) != SJ_OK) bad++, tap_diag("refused: %s: %s", names[i], e.msg);
        for (int j = 0; j < i; j++) dup += !strcmp(names[i], names[j]);
    }
    tap_ok(bad == 0, "every listed name passes sj_opt_method_check (%d refused)", bad);
    tap_ok(dup == 0, "no name listed twice (%d)", dup);
    int has_ad = 0, has_sb = 0, has_cma = 0, has_ns = 0;
    for (int i = 0; i < n; i++) {
        has_ad |= !strcmp(names[i], "adaptive");
        has_sb |= !strcmp(names[i], "nlopt:LN_SBPLX");
        has_cma |= !strcmp(names[i], "pagmo:cmaes");
        has_ns |= !strcmp(names[i], "pagmo:nsga2");
    }
    tap_ok(has_ad && has_sb, "adaptive and nlopt:LN_SBPLX are listed");
    tap_ok(has_cma == sj_opt_pagmo_available() && has_ns == sj_opt_pagmo_available(),
           "pagmo:cmaes and pagmo:nsga2 are listed exactly when pagmo is built (%d)",
           sj_opt_pagmo_available());
    /* independently: NLopt's own algorithms, each accepted one listed */
    int missing = 0;
    for (int a = 0; a < NLOPT_NUM_ALGORITHMS; a++) {
        char full[64];
        snprintf(full, sizeof full, "nlopt:%s", nlopt_algorithm_to_string((nlopt_algorithm)a));
        if (sj_opt_method_check(full, NULL) != SJ_OK) continue;
        int found = 0;
        for (int i = 0; i < n && !found; i++) found = !strcmp(names[i], full);
        if (!found) missing++, tap_diag("not listed: %s", full);
    }
    tap_ok(missing == 0, "every NLopt algorithm the check accepts is listed (%d missing)", missing);
    SjErr e = {0};
    tap_ok(sj_opt_method_check("nope", &e) != SJ_OK && strstr(e.msg, "'nope'"),
           "an unknown name is refused naming it: %s", e.msg);
    char buf[64] = "x";
    tap_ok(!sj_opt_method_name(n, buf, sizeof buf) && !sj_opt_method_name(n + 5, buf, sizeof buf),
           "past the end: 0");
    return tap_done();
}
