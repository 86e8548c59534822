/* The "pagmo:NAME" methods when skipjet is built without pagmo2: every
 * call says so and how to build it. */
#include "front.h"
#include "pagmo_method.h"

#define SJ_PAGMO_HOW "skipjet was built without pagmo (install libpagmo-dev and reconfigure " \
                     "with -Dpagmo=enabled)"

int sj_opt_pagmo_available(void)
{
    return 0;
}

const char *sj_opt_pagmo_names(void)
{
    return "";
}

int sj_opt_pagmo_check(const char *name, char *canon, SjErr *err)
{
    (void)canon;
    return sj_err(err, SJ_EINVAL, "pagmo:%s needs pagmo: " SJ_PAGMO_HOW, name ? name : "");
}

int sj_opt_pagmo(SjOptRun *r, const double *x0, const char *name, SjErr *err)
{
    (void)r, (void)x0;
    return sj_err(err, SJ_EINVAL, "opts.method: pagmo:%s needs pagmo: " SJ_PAGMO_HOW, name);
}

int sj_front_hypervolume(const double *pts, int n, int m, const double *ref, double *hv,
                         const char *field, SjErr *err)
{
    (void)pts, (void)n, (void)m, (void)ref;
    *hv = 0;
    return sj_err(err, SJ_EINVAL, "%s: the hypervolume needs pagmo: " SJ_PAGMO_HOW, field);
}
