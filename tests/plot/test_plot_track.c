/* The ground track's data files: breaks where the longitude jumps (the
 * date line, a pole crossed), the burns' stretches with the row of each
 * switch-off, nothing written when there is no burn. No gnuplot needed. */
#include "plot_internal.h"
#include "plot_test.h"

#define DEG (3.14159265358979323846 / 180)

/* the pairs of a file written by the track writer; returns their number */
static size_t read_pairs(const char *path, double *xy, size_t cap)
{
    FILE *f = fopen(path, "rb");
    if (!f) return 0;
    size_t n = fread(xy, 2 * sizeof *xy, cap, f);
    fclose(f);
    return n;
}

static int is_break(const double *p) { return isnan(p[0]) && isnan(p[1]); }

int main(void)
{
    char dir[] = "/tmp/sj-track-XXXXXX", path[64];
    if (!mkdtemp(dir)) return tap_skip_all("no temporary folder");
    snprintf(path, sizeof path, "%s/t.bin", dir);
    double lon[] = {170 * DEG, 175 * DEG, -178 * DEG, -172 * DEG, -172 * DEG, 8 * DEG, 8 * DEG};
    double lat[] = {10 * DEG, 11 * DEG, 12 * DEG, 13 * DEG, 89 * DEG, 89 * DEG, 85 * DEG};
    double eng[] = {0, 1, 1, 0, 0, 1, 0};
    SjPlotColumn cx = {"lon", lon, 0, NULL}, cy = {"lat", lat, 0, NULL}, ce = {"engine", eng, 0, NULL};
    SjErr err = {0};
    double xy[64];

    long n = plot_write_track(path, &cx, &cy, NULL, 1 / DEG, 1 / DEG, 7, 0, &err);
    size_t np = read_pairs(path, xy, 32);
    tap_ok(n == 7 && np == 9 && is_break(xy + 4) && is_break(xy + 12) && fabs(xy[2] - 175) < 1e-9 &&
               fabs(xy[6] + 178) < 1e-9,
           "the track breaks at the date line and where a pole is crossed (7 rows, %zu pairs)", np);

    n = plot_write_track(path, &cx, &cy, &ce, 1 / DEG, 1 / DEG, 7, 0, &err);
    np = read_pairs(path, xy, 32);
    tap_ok(n == 5 && np == 7 && fabs(xy[1] - 11) < 1e-9 && is_break(xy + 2) && fabs(xy[7] - 13) < 1e-9 &&
               is_break(xy + 8) && fabs(xy[11] - 89) < 1e-9 && fabs(xy[13] - 85) < 1e-9,
           "burns: rows 2-4 (with the switch-off row), a break at the date line and after the burn, "
           "rows 6-7 (%zu pairs)", np);

    double off[7] = {0};
    SjPlotColumn ce0 = {"engine", off, 0, NULL};
    remove(path);
    n = plot_write_track(path, &cx, &cy, &ce0, 1 / DEG, 1 / DEG, 7, 0, &err);
    tap_ok(n == 0 && access(path, F_OK) != 0, "no burn: nothing to draw, no file");

    n = plot_write_point(path, &cx, &cy, 1 / DEG, 1 / DEG, 6, &err);
    np = read_pairs(path, xy, 32);
    tap_ok(n == 1 && np == 1 && fabs(xy[0] - 8) < 1e-9 && fabs(xy[1] - 85) < 1e-9, "the end point");
    remove(path);
    rmdir(dir);
    return tap_done();
}
