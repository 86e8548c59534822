/* A minimal TAP producer for skipjet's C tests: each check prints one
 * "ok N - name" or "not ok N - name" line; tap_done() prints the plan and
 * returns the exit status; tap_skip() marks a check that does not apply,
 * tap_skip_all() a whole test. meson runs these with protocol 'tap'. */
#ifndef SJ_TAP_H
#define SJ_TAP_H

#include <math.h>
#include <stdarg.h>
#include <stdio.h>

static int tap_n, tap_fail;

static inline int tap_ok(int cond, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));
static inline int tap_ok(int cond, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    printf("%sok %d - ", cond ? "" : "not ", ++tap_n);
    vprintf(fmt, ap);
    printf("\n");
    va_end(ap);
    if (!cond) tap_fail++;
    fflush(stdout);
    return cond;
}

/* |got - want| <= tol * max(|want|, floor) ; prints both on failure */
static inline int tap_close(double got, double want, double rtol, const char *what)
{
    double scale = fabs(want) > 1e-300 ? fabs(want) : 1.0;
    double rel = fabs(got - want) / scale;
    int ok = isfinite(got) && rel <= rtol;
    tap_ok(ok, "%s: got %.12g want %.12g (rel %.3g <= %.3g)", what, got, want, rel, rtol);
    return ok;
}

static inline void tap_diag(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
static inline void tap_diag(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    printf("# ");
    vprintf(fmt, ap);
    printf("\n");
    va_end(ap);
}

/* A check that does not apply here: "ok N - what # SKIP why" (counted as
 * skipped, never as passed). */
static inline void tap_skip(const char *what, const char *why)
{
    printf("ok %d - %s # SKIP %s\n", ++tap_n, what, why);
    fflush(stdout);
}

/* The whole test does not apply here: the plan "1..0 # SKIP why", before
 * any check; main returns its value. */
static inline int tap_skip_all(const char *why)
{
    printf("1..0 # SKIP %s\n", why);
    return 0;
}

static inline int tap_done(void)
{
    printf("1..%d\n", tap_n);
    return tap_fail ? 1 : 0;
}

#endif
