/* "pagmo:NAME": the population-based minimisers of pagmo2 (a C++ library)
 * on the same composite functional, box, budget, progress and cancel as
 * the other methods. This header is the C side of a thin C++ translation
 * unit (pagmo_method.cpp, pagmo_algos.cpp); without pagmo in the build,
 * pagmo_none.c answers every call with an error that says how to build
 * it. Internal to the optimiser. */
#ifndef SJ_PAGMO_METHOD_H
#define SJ_PAGMO_METHOD_H

#include "optim_internal.h"

#ifdef __cplusplus
extern "C" {
#endif

/* sj_opt_pagmo_available and sj_opt_pagmo_names: minimize.h */

/* Checks an algorithm name after "pagmo:" ("cmaes", any case): SJ_OK, or
 * SJ_EINVAL with the known names (or how to build with pagmo) in the
 * message. canon (size >= 32), when not NULL, receives the lower-case
 * name. */
int sj_opt_pagmo_check(const char *name, char *canon, SjErr *err);

/* Runs the algorithm `name` (canonical) from x0; SJ_OK or a negative
 * error with err set. */
int sj_opt_pagmo(SjOptRun *r, const double *x0, const char *name, SjErr *err);

#ifdef __cplusplus
}
#endif

#endif
