/* The paper's composite functional (src/core/optim/penalty.h) against
 * values worked out by hand:
 *   Phi_comp = (1 + Phi) [ sum k_j (phi_j/eps_j)^2
 *                        + sum k'_j (psi_j/eps'_j + |psi_j/eps'_j|)^2 + 1 ]. */
#include <math.h>
#include <string.h>

#include "penalty.h"
#include "tap.h"

int main(void)
{
    SjPenalty p;
    SjErr err = {0};

    /* no constraints: Phi_comp = 1 + Phi */
    tap_ok(sj_penalty_init(&p, 0, NULL, NULL, &err) == SJ_OK, "no constraints");
    tap_close(sj_penalty_composite(&p, 0.25, NULL), 1.25, 1e-15, "Phi = 0.25 -> 1.25");

    /* one equality (eps 0.1, k 2) and two inequalities (eps' 0.5, k' 1 and 3) */
    SjConstraint con[3] = {
        {SJ_CON_EQ, 0.1, 2, "eq"},
        {SJ_CON_LE, 0.5, 1, "le1"},
        {SJ_CON_LE, 0.5, 3, "le2"},
    };
    tap_ok(sj_penalty_init(&p, 3, con, "constraints", &err) == SJ_OK, "three constraints");

    /* phi = 0.3 -> 2 (3)^2 = 18; psi1 = 1 -> 1 (2 + 2)^2 = 16;
     * psi2 = -4 (holds) -> 0; bracket 18 + 16 + 0 + 1 = 35; Phi0 = 1.5 */
    double c1[3] = {0.3, 1.0, -4.0};
    tap_close(sj_penalty_sum(&p, c1), 34, 1e-14, "penalty sum 2*9 + 1*16 + 0 = 34");
    tap_close(sj_penalty_composite(&p, 0.5, c1), 1.5 * 35, 1e-14, "Phi_comp = 1.5 * 35 = 52.5");

    /* equality takes either sign: phi = -0.3 costs the same */
    double c2[3] = {-0.3, 0, 0};
    tap_close(sj_penalty_composite(&p, 0, c2), 1 * (18 + 1), 1e-14,
              "phi = -0.3 -> (1 + 0)(18 + 1) = 19; psi = 0 costs nothing");

    /* inequality just violated: psi2 = 0.25 -> 3 (0.5 + 0.5)^2 = 3 */
    double c3[3] = {0, -1, 0.25};
    tap_close(sj_penalty_composite(&p, 1, c3), 2 * (3 + 1), 1e-14, "psi2 = 0.25 -> 2 * 4 = 8");

    /* holds to epsilon */
    tap_ok(sj_penalty_holds(&p, 0, 0.1) && !sj_penalty_holds(&p, 0, -0.11),
           "|phi| <= eps holds, |phi| > eps does not");
    tap_ok(sj_penalty_holds(&p, 1, 0.5) && sj_penalty_holds(&p, 1, -100) &&
               !sj_penalty_holds(&p, 1, 0.51),
           "psi <= eps' holds, psi > eps' does not");
    tap_ok(!sj_penalty_feasible(&p, c1) && sj_penalty_feasible(&p, (double[]){0.05, 0.4, -1}),
           "feasible only when every constraint holds");

    /* raising: only violated constraints, by the factor, capped */
    int changed = sj_penalty_raise(&p, c1);
    tap_ok(changed == 2 && p.k[0] == 20 && p.k[1] == 10 && p.k[2] == 3,
           "raise at c1: k = {20, 10, 3} (changed %d)", changed);
    tap_close(sj_penalty_composite(&p, 0.5, c1), 1.5 * (20 * 9 + 10 * 16 + 1), 1e-14,
              "Phi_comp after raising = 1.5 * 341");
    p.k_max = 100;
    for (int i = 0; i < 5; i++) sj_penalty_raise(&p, c1);
    tap_ok(p.k[0] == 100 && p.k[1] == 100, "coefficients stop at k_max");
    tap_ok(sj_penalty_raise(&p, c1) == 0, "nothing changes once capped");

    /* Phi0 <= 0 (outside the paper's Phi = 1/L > 0): penalty added, so a
     * violation still costs */
    SjConstraint one = {SJ_CON_LE, 1, 1, NULL};
    sj_penalty_init(&p, 1, &one, NULL, &err);
    double v = 1;
    tap_close(sj_penalty_composite(&p, -3, &v), -2 + 4, 1e-14, "Phi0 = -2: -2 + 4 = 2");
    double ok = -1;
    tap_close(sj_penalty_composite(&p, -3, &ok), -2, 1e-14, "Phi0 = -2 and feasible: -2");

    /* non-finite values rank last */
    double nan1 = NAN;
    tap_ok(isinf(sj_penalty_composite(&p, NAN, &ok)) && isinf(sj_penalty_composite(&p, 0, &nan1)),
           "NaN objective or constraint -> +inf");

    /* bad declarations */
    SjConstraint bad = {SJ_CON_LE, 0, 1, NULL};
    tap_ok(sj_penalty_init(&p, 1, &bad, "opts.constraints", &err) == SJ_EINVAL &&
               strstr(err.msg, "opts.constraints[1].eps") && strstr(err.msg, "got 0"),
           "eps = 0: %s", err.msg);
    bad.eps = 1;
    bad.k0 = -1;
    tap_ok(sj_penalty_init(&p, 1, &bad, "opts.constraints", &err) == SJ_EINVAL &&
               strstr(err.msg, "k0"),
           "k0 < 0: %s", err.msg);
    bad.k0 = 0;
    bad.kind = (SjConKind)7;
    tap_ok(sj_penalty_init(&p, 1, &bad, "opts.constraints", &err) == SJ_EINVAL &&
               strstr(err.msg, "kind"),
           "unknown kind: %s", err.msg);
    tap_ok(sj_penalty_init(&p, SJ_MAX_CONSTRAINTS + 1, con, NULL, &err) == SJ_EINVAL,
           "too many constraints: %s", err.msg);
    return tap_done();
}
