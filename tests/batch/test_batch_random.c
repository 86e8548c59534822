/* The counter-based generator against Random123's known-answer vectors,
 * the distributions' inverse CDFs against tabulated quantiles, and the
 * designs' defining properties (Latin strata, Sobol' nets, bijections). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "crng.h"
#include "design.h"
#include "dist.h"
#include "tap.h"

static void test_philox_kat(void)
{
    /* Random123 kat_vectors: philox4x32 10 */
    static const struct { uint32_t ctr[4], key[2], out[4]; } kat[] = {
        {{0, 0, 0, 0}, {0, 0}, {0x6627e8d5, 0xe169c58d, 0xbc57ac4c, 0x9b00dbd8}},
        {{0xffffffff, 0xffffffff, 0xffffffff, 0xffffffff}, {0xffffffff, 0xffffffff},
         {0x408f276d, 0x41c83b0e, 0xa20bc7c6, 0x6d5451fd}},
        {{0x243f6a88, 0x85a308d3, 0x13198a2e, 0x03707344}, {0xa4093822, 0x299f31d0},
         {0xd16cfe09, 0x94fdcceb, 0x5001e420, 0x24126ea1}},
    };
    for (size_t k = 0; k < sizeof kat / sizeof kat[0]; k++) {
        uint32_t out[4];
        sj_philox4x32(kat[k].ctr, kat[k].key, out);
        tap_ok(!memcmp(out, kat[k].out, sizeof out), "philox4x32-10 known answer %zu: %08x %08x %08x %08x", k,
               out[0], out[1], out[2], out[3]);
    }
}

static void test_uniform_stream(void)
{
    /* mean and variance of 10^5 uniforms from one stream, against 1/2 and
     * 1/12 within 5 standard errors; neighbouring indices uncorrelated */
    const int n = 100000;
    double s = 0, s2 = 0, c = 0, prev = 0, lo = 1, hi = 0;
    for (int i = 0; i < n; i++) {
        double u = sj_crng_uniform(42, (uint64_t)i, 3, 0);
        s += u, s2 += u * u;
        if (i) c += (u - 0.5) * (prev - 0.5);
        prev = u;
        lo = fmin(lo, u), hi = fmax(hi, u);
    }
    double mean = s / n, var = s2 / n - mean * mean;
    tap_ok(fabs(mean - 0.5) < 5 * sqrt(1.0 / 12 / n), "uniform mean %.5f", mean);
    tap_ok(fabs(var - 1.0 / 12) < 5 * sqrt(1.0 / 180 / n), "uniform variance %.5f (1/12 = %.5f)", var, 1.0 / 12);
    tap_ok(fabs(c / n / (1.0 / 12)) < 5 / sqrt((double)n), "lag-1 correlation %.2g", c / n * 12);
    tap_ok(lo > 0 && hi < 1, "uniforms in the open interval (%.3g, 1 - %.3g)", lo, 1 - hi);
    tap_ok(sj_crng_bits(1, 7, 0, 0) != sj_crng_bits(2, 7, 0, 0) && sj_crng_bits(1, 7, 0, 0) != sj_crng_bits(1, 7, 1, 0) &&
               sj_crng_bits(1, 7, 0, 0) != sj_crng_bits(1, 7, 0, 1) && sj_crng_bits(1, 7, 0, 0) == sj_crng_bits(1, 7, 0, 0),
           "seed, dim and k select different streams; a draw is a pure function");
}

static void test_normal(void)
{
    /* tabulated standard normal quantiles */
    static const double p[] = {0.5, 0.975, 0.95, 0.99, 0.999, 1e-10, 0.8413447460685429};
    static const double z[] = {0, 1.959963984540054, 1.6448536269514722, 2.3263478740408408, 3.090232306167813,
                               -6.361340902404056, 1.0};
    for (size_t k = 0; k < sizeof p / sizeof p[0]; k++) {
        double got = sj_norm_ppf(p[k]);
        tap_ok(fabs(got - z[k]) <= 1e-13 * fmax(1, fabs(z[k])), "ppf(%g) = %.16g (want %.16g)", p[k], got, z[k]);
    }
    double worst = 0;
    for (double x = -8; x <= 3; x += 0.01) worst = fmax(worst, fabs(sj_norm_ppf(sj_norm_cdf(x)) - x) / fmax(1, fabs(x)));
    tap_ok(worst < 1e-12, "ppf(cdf(x)) = x over [-8, 3] (worst %.2g)", worst);
    tap_ok(isinf(sj_norm_ppf(0)) && sj_norm_ppf(0) < 0 && isinf(sj_norm_ppf(1)) && isnan(sj_norm_ppf(-1)),
           "ppf(0) = -inf, ppf(1) = +inf, ppf(-1) = NaN");
}

static void test_dists(void)
{
    SjErr e = {0};
    SjDist bad_sd = {SJ_DIST_NORMAL, -1, 0, 0, 0};
    tap_ok(sj_dist_check(&bad_sd, "vehicle.K", &e) == SJ_EINVAL && strstr(e.msg, "vehicle.K") && strstr(e.msg, "-1"),
           "sd < 0 refused: %s", e.msg);
    SjDist bad_lo = {SJ_DIST_UNIFORM, 0, 0.32, 0.28, 0};
    tap_ok(sj_dist_check(&bad_lo, "vehicle.cx", &e) == SJ_EINVAL && strstr(e.msg, "0.32") && strstr(e.msg, "lo"),
           "lo > hi refused: %s", e.msg);
    SjDist rel = {SJ_DIST_UNIFORM, 0, -0.05, 0.05, 1};
    tap_ok(fabs(sj_dist_value(&rel, 600, 0.5) - 600) < 1e-12 && fabs(sj_dist_value(&rel, 600, 1) - 630) < 1e-9,
           "relative uniform +-5 %% about 600: centre 600, top 630");
    SjDist nrm = {SJ_DIST_NORMAL, 0.1, 0, 0, 0};
    tap_ok(fabs(sj_dist_value(&nrm, 3.5, 0.975) - (3.5 + 0.1959963984540054)) < 1e-12, "normal quantile about the nominal");
    SjDist tn = {SJ_DIST_TRUNCNORMAL, 1, -1, 2, 0};
    /* truncated standard normal on [-1, 2]: its CDF at the value is u */
    double worst = 0, lo = 1e9, hi = -1e9;
    double pa = sj_norm_cdf(-1), pb = sj_norm_cdf(2);
    for (double u = 0.001; u < 1; u += 0.001) {
        double v = sj_dist_value(&tn, 0, u);
        worst = fmax(worst, fabs((sj_norm_cdf(v) - pa) / (pb - pa) - u));
        lo = fmin(lo, v), hi = fmax(hi, v);
    }
    tap_ok(worst < 1e-12 && lo >= -1 && hi <= 2, "truncated normal: CDF(value) = u (worst %.2g), values in [%.3f, %.3f]",
           worst, lo, hi);
    SjDist tn_far = {SJ_DIST_TRUNCNORMAL, 1, 9, 10, 0};
    double v = sj_dist_value(&tn_far, 0, 0.5);
    tap_ok(v > 9 && v < 9.2, "truncated normal far in the upper tail stays accurate (median %.4f)", v);
}

static void test_permutation(void)
{
    int ok = 1;
    for (uint64_t n = 1; n < 300 && ok; n += 7) {
        char *seen = calloc(n, 1);
        for (uint64_t i = 0; i < n; i++) {
            uint64_t k = sj_permute(i, n, 99 + n);
            if (k >= n || seen[k]) ok = 0;
            else seen[k] = 1;
        }
        free(seen);
    }
    tap_ok(ok, "sj_permute is a bijection of [0, n) for n = 1 .. 294");
    int moved = 0;
    for (uint64_t i = 0; i < 1000; i++) moved += sj_permute(i, 1000, 5) != i;
    tap_ok(moved > 900, "a keyed permutation moves most indices (%d of 1000)", moved);
}

static void test_lhs(void)
{
    const uint64_t n = 500;
    int ok = 1;
    for (uint32_t dim = 0; dim < 4; dim++) {
        char seen[500] = {0};
        for (uint64_t i = 0; i < n; i++) {
            double u = sj_design_u(SJ_DESIGN_LHS, 7, n, i, dim);
            int s = (int)floor(u * (double)n);
            if (u <= 0 || u >= 1 || seen[s]) ok = 0;
            else seen[s] = 1;
        }
    }
    tap_ok(ok, "Latin hypercube: one sample in each of the n strata of every dimension");
    tap_ok(sj_design_u(SJ_DESIGN_LHS, 7, n, 3, 0) != sj_design_u(SJ_DESIGN_LHS, 7, n, 3, 1),
           "dimensions are permuted independently");
}

static void test_sobol(void)
{
    /* dimension 1 is van der Corput in Gray-code order; dimension 2 the
     * classic sequence 1/2, 3/4, 1/4, 3/8, ... (Bratley & Fox) */
    static const double d0[] = {0, 0.5, 0.75, 0.25, 0.375, 0.875, 0.625, 0.125};
    static const double d1[] = {0, 0.5, 0.25, 0.75, 0.375, 0.875, 0.125, 0.625};
    int ok = 1;
    for (int i = 0; i < 8; i++)
        ok &= sj_sobol_bits((uint64_t)i, 0) * 0x1.0p-32 == d0[i] && sj_sobol_bits((uint64_t)i, 1) * 0x1.0p-32 == d1[i];
    tap_ok(ok, "first Sobol' points of dimensions 1 and 2");
    /* (0, m, 1)-nets: the first 2^m points of every dimension, one per interval of 2^-m */
    ok = 1;
    for (uint32_t dim = 0; dim < SJ_SOBOL_MAX_DIM; dim++) {
        char seen[1024] = {0};
        for (uint64_t i = 0; i < 1024; i++) {
            double u = sj_design_u(SJ_DESIGN_SOBOL, 3, 1024, i, dim);
            int s = (int)floor(u * 1024);
            if (seen[s]) ok = 0;
            seen[s] = 1;
        }
    }
    tap_ok(ok, "shifted Sobol': first 1024 points stratified in all %d dimensions", SJ_SOBOL_MAX_DIM);
    /* two-dimensional projection of dims 2 and 3: the first 2^8 points put
     * one in each of the 16 x 16 squares (property of the Joe-Kuo numbers
     * for t = 0 in these two dimensions) */
    char sq[256] = {0};
    ok = 1;
    for (uint64_t i = 0; i < 256; i++) {
        int a = (int)(sj_sobol_bits(i, 0) >> 28), b = (int)(sj_sobol_bits(i, 1) >> 28);
        if (sq[a * 16 + b]++) ok = 0;
    }
    tap_ok(ok, "dimensions 1 and 2 form a (0, 8, 2)-net in base 2");
    /* integration error: the mean of a smooth function converges faster than Monte Carlo */
    double s = 0;
    for (uint64_t i = 0; i < 4096; i++) {
        double u = sj_design_u(SJ_DESIGN_SOBOL, 11, 4096, i, 0), v = sj_design_u(SJ_DESIGN_SOBOL, 11, 4096, i, 5);
        s += u * v;
    }
    tap_ok(fabs(s / 4096 - 0.25) < 1e-4, "Sobol' integral of u v over 4096 points: %.7f (0.25; Monte Carlo sd 0.003)", s / 4096);
}

int main(void)
{
    test_philox_kat();
    test_uniform_stream();
    test_normal();
    test_dists();
    test_permutation();
    test_lhs();
    test_sobol();
    return tap_done();
}
