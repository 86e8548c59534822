/* Pure functions of the plot module: quoting of user text and decimation
 * of live data. No gnuplot needed. */
#include "plot_test.h"

static void test_quote(void)
{
    char buf[256];
    size_t n = sj_plot_quote(buf, sizeof buf, "abc");
    tap_ok(n == 5 && strcmp(buf, "'abc'") == 0, "plain text is single-quoted: %s", buf);

    sj_plot_quote(buf, sizeof buf, "x'; system(\"touch /tmp/pwned\"); '");
    tap_ok(strcmp(buf, "('x'.\"'\".'; system(\"touch /tmp/pwned\"); '.\"'\")") == 0,
           "a ' splits the string into a concatenation: %s", buf);

    sj_plot_quote(buf, sizeof buf, "a\nb\rc\td\x1b[31m\x7f");
    tap_ok(strcmp(buf, "'a b c d [31m '") == 0, "control bytes become spaces: %s", buf);

    sj_plot_quote(buf, sizeof buf, "x`touch p`y \\ @M $v");
    tap_ok(strcmp(buf, "'x`touch p`y \\ @M $v'") == 0,
           "backquote, backslash, @ and $ stay literal (inert in single quotes)");

    sj_plot_quote(buf, sizeof buf, "θ = 10°");
    tap_ok(strcmp(buf, "'θ = 10°'") == 0, "UTF-8 passes through");

    sj_plot_quote(buf, sizeof buf, "");
    tap_ok(strcmp(buf, "''") == 0, "empty string");
    sj_plot_quote(buf, sizeof buf, NULL);
    tap_ok(strcmp(buf, "''") == 0, "NULL is the empty string");

    /* snprintf-like truncation: the return is the full length */
    char small[6];
    n = sj_plot_quote(small, sizeof small, "abcdefgh");
    tap_ok(n == 10 && strlen(small) == 5, "truncates like snprintf (need %zu, got '%s')", n,
           small);
    tap_ok(sj_plot_quote(NULL, 0, "it's") == 14, "NULL destination measures");

    /* Property: the quoted text is one inert gnuplot string: a single-quoted
     * token without inner ', or ( tokens joined by . ) where each token is a
     * non-empty single-quoted run without ' or the lone "'"; no byte < 32. */
    const char *nasty[] = {"'", "''", "'''", "a'b'c", "\n'\n", "end\\", "\\'", "'\\", "it''s"};
    int ok = 1;
    for (size_t i = 0; i < sizeof nasty / sizeof nasty[0]; i++) {
        n = sj_plot_quote(buf, sizeof buf, nasty[i]);
        for (size_t j = 0; j < n; j++)
            if ((unsigned char)buf[j] < 0x20) ok = 0;
        if (n < 2) ok = 0;
        else if (buf[0] == '\'') {
            if (buf[n - 1] != '\'' || memchr(buf + 1, '\'', n - 2)) ok = 0;
        } else if (buf[0] == '(' && buf[n - 1] == ')') {
            size_t j = 1;
            for (int tok = 0; j < n - 1; tok++) {
                if (tok && buf[j++] != '.') ok = 0;
                if (!strncmp(buf + j, "\"'\"", 3)) {
                    j += 3;
                } else if (buf[j] == '\'') {
                    const char *end = memchr(buf + j + 1, '\'', n - 1 - (j + 1));
                    if (!end || end == buf + j + 1) {
                        ok = 0;
                        break;
                    }
                    j = (size_t)(end - buf) + 1;
                } else {
                    ok = 0;
                    break;
                }
            }
        } else {
            ok = 0;
        }
        if (!ok) {
            tap_diag("bad quoting of [%s]: %s", nasty[i], buf);
            break;
        }
    }
    tap_ok(ok, "adversarial strings stay one closed, inert string expression");
}

static void test_decimate(void)
{
    /* 40000 rows of a skip-like altitude: 15 oscillations over t */
    size_t n = 40000;
    double *t = malloc(n * sizeof *t), *H = malloc(n * sizeof *H);
    size_t *idx = malloc(2000 * sizeof *idx);
    const double pi = 3.14159265358979323846;
    for (size_t i = 0; i < n; i++) {
        t[i] = 4200.0 * (double)i / (double)(n - 1);
        /* apogees and perigees differ from skip to skip */
        H[i] = 30000 - 10000 * cos(2 * pi * t[i] / 280) * (1 - 0.3 * t[i] / 4200) +
               50 * sin(0.37 * t[i]);
    }
    size_t k = sj_plot_decimate(t, H, n, 2000, idx);
    tap_ok(k <= 2000 && k >= 1000, "40000 rows decimate to at most 2000 (got %zu)", k);
    int asc = 1;
    for (size_t i = 1; i < k; i++)
        if (idx[i] <= idx[i - 1]) asc = 0;
    tap_ok(asc && idx[0] == 0 && idx[k - 1] == n - 1,
           "indices ascend and keep the first and last rows");

    /* every apogee and perigee (extreme of each half period) survives */
    int lost = 0, checked = 0;
    for (int per = 0; per < 30; per++) {
        double a = per * 140.0 - 70.0, b = a + 140.0; /* centred on a turning point */
        double vmax = -1e30, vmin = 1e30, kmax = -1e30, kmin = 1e30;
        for (size_t i = 0; i < n; i++)
            if (t[i] >= a && t[i] < b) {
                if (H[i] > vmax) vmax = H[i];
                if (H[i] < vmin) vmin = H[i];
            }
        for (size_t j = 0; j < k; j++) {
            size_t i = idx[j];
            if (t[i] >= a && t[i] < b) {
                if (H[i] > kmax) kmax = H[i];
                if (H[i] < kmin) kmin = H[i];
            }
        }
        /* one of the two is the turning point of this half period */
        int is_top = per % 2 == 1;
        double want = is_top ? vmax : vmin, got = is_top ? kmax : kmin;
        checked++;
        if (want != got) lost++;
    }
    tap_ok(lost == 0, "all %d apogees and perigees survive exactly (%d lost)", checked, lost);

    /* the global extremes survive */
    double gmax = -1e30, gmin = 1e30, dmax = -1e30, dmin = 1e30;
    for (size_t i = 0; i < n; i++) {
        if (H[i] > gmax) gmax = H[i];
        if (H[i] < gmin) gmin = H[i];
    }
    for (size_t j = 0; j < k; j++) {
        if (H[idx[j]] > dmax) dmax = H[idx[j]];
        if (H[idx[j]] < dmin) dmin = H[idx[j]];
    }
    tap_ok(gmax == dmax && gmin == dmin, "global maximum and minimum survive");

    /* a single-row spike (a glitch) is not cut off */
    H[12345] = 99999;
    k = sj_plot_decimate(t, H, n, 2000, idx);
    int spike = 0;
    for (size_t j = 0; j < k; j++)
        if (idx[j] == 12345) spike = 1;
    tap_ok(spike, "a one-row spike survives");

    /* non-monotonic x (V:H) and x extremes */
    for (size_t i = 0; i < n; i++) t[i] = sin(0.01 * (double)i) * (1 + 1e-5 * (double)i);
    k = sj_plot_decimate(t, H, n, 2000, idx);
    double xmax = -1e30, kxmax = -1e30;
    for (size_t i = 0; i < n; i++)
        if (t[i] > xmax) xmax = t[i];
    for (size_t j = 0; j < k; j++)
        if (t[idx[j]] > kxmax) kxmax = t[idx[j]];
    tap_ok(k <= 2000 && xmax == kxmax, "oscillating x: at most 2000 (%zu), x maximum kept", k);

    /* NaN gaps survive */
    for (size_t i = 20000; i < 20100; i++) H[i] = NAN;
    k = sj_plot_decimate(t, H, n, 2000, idx);
    int gap = 0;
    for (size_t j = 0; j < k; j++)
        if (isnan(H[idx[j]])) gap = 1;
    tap_ok(k <= 2000 && gap, "a NaN gap keeps a NaN row");

    /* small inputs are kept whole, tiny budgets respected */
    k = sj_plot_decimate(t, H, 100, 2000, idx);
    tap_ok(k == 100 && idx[99] == 99, "n <= max keeps every row");
    k = sj_plot_decimate(t, H, n, 5, idx);
    tap_ok(k == 5 && idx[0] == 0 && idx[4] == n - 1, "max 5 gives 5 evenly spaced rows");
    /* the worst excess over every budget from 8 to 63 */
    long worst = -1000000;
    size_t worst_m = 0;
    for (size_t m = 8; m < 64; m++) {
        k = sj_plot_decimate(t, H, n, m, idx);
        long excess = (long)k - (long)m;
        if (excess > worst) worst = excess, worst_m = m;
    }
    tap_ok(worst <= 0, "every budget from 8 to 63 is respected (worst: %ld rows over, at %zu)",
           worst, worst_m);
    free(t);
    free(H);
    free(idx);
}

static void test_columns(void)
{
    double sc;
    const char *lu = "", *la = "";
    int known = sj_plot_column_info("H", &sc, &lu, &la);
    tap_ok(known == 1 && sc == 1e-3 && strstr(lu, "[km]"), "H is shown in km (%s)", lu);
    known = sj_plot_column_info("theta", &sc, &lu, &la);
    tap_ok(known == 1 && fabs(sc - 57.29577951308232) < 1e-12 && strstr(la, "[deg]"),
           "theta is shown in degrees (%s)", la);
    tap_ok(sj_plot_column_info("V", &sc, &lu, &la) == 1 && sc == 1 && strstr(lu, "[m/s]"),
           "V in m/s");
    tap_ok(sj_plot_column_info("L", &sc, NULL, NULL) == 1 && sc == 1e-3, "L in km");
    int ascii = 1;
    const char *names[] = {"t", "L", "H", "V", "theta", "m", "M", "q", "rho", "P", "X", "Y",
                           "G", "heat_rate", "Q", "engine", "range"};
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++) {
        sj_plot_column_info(names[i], NULL, NULL, &la);
        for (const char *c = la; *c; c++)
            if ((unsigned char)*c >= 0x80) ascii = 0;
    }
    tap_ok(ascii, "text-terminal labels are ASCII");
    tap_ok(sj_plot_column_info("foo", &sc, &lu, &la) == 0 && sc == 1 && strcmp(lu, "foo") == 0,
           "unknown names: scale 1, the name as label");
}

int main(void)
{
    test_quote();
    test_decimate();
    test_columns();
    return tap_done();
}
