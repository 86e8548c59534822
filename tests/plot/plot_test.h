/* Helpers shared by the plot tests: synthetic skip-like trajectories and
 * gnuplot detection (a test that needs gnuplot and finds none skips). */
#ifndef SJ_PLOT_TEST_H
#define SJ_PLOT_TEST_H

#define _GNU_SOURCE
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "sj_plot.h"
#include "tap.h"

/* A skip-like flight: H oscillates between 20 and 40 km while L runs
 * 0..6000 km over 4200 s, engine on for 85 s near each perigee. */
enum { TC_T, TC_L, TC_H, TC_V, TC_THETA, TC_M, TC_Q, TC_ENGINE, TC_N };
typedef struct TestTraj {
    size_t n;
    double *c[TC_N];
    SjPlotColumn cols[TC_N];
    SjPlotSeries s;
} TestTraj;

static inline void test_traj_make(TestTraj *tr, size_t n, double phase, const char *label)
{
    static const char *const names[TC_N] = {"t", "L", "H", "V", "theta", "m", "Q", "engine"};
    tr->n = n;
    for (int k = 0; k < TC_N; k++) {
        tr->c[k] = calloc(n, sizeof(double));
        tr->cols[k] = (SjPlotColumn){names[k], tr->c[k], 0, NULL};
    }
    const double T = 4200, period = 280, pi = 3.14159265358979323846;
    double Q = 0;
    for (size_t i = 0; i < n; i++) {
        double t = T * (double)i / (double)(n - 1);
        double ph = 2 * pi * t / period + phase;
        double H = 30000 - 10000 * cos(ph) * (1 - 0.3 * t / T);
        double V = 1000 + 150 * sin(ph) - 0.05 * t;
        double dh = 10000 * sin(ph) * 2 * pi / period;
        tr->c[TC_T][i] = t;
        tr->c[TC_L][i] = 6.0e6 * t / T;
        tr->c[TC_H][i] = H;
        tr->c[TC_V][i] = V;
        tr->c[TC_THETA][i] = atan2(dh, V);
        tr->c[TC_M][i] = 600 - 360 * t / T;
        Q += 0.5 * 0.05 * V * V * V * (T / (double)n);
        tr->c[TC_Q][i] = Q;
        double cyc = fmod(ph + pi / 6, 2 * pi);
        tr->c[TC_ENGINE][i] = (cyc < 85.0 / period * 2 * pi && t < 3600) ? 1 : 0;
    }
    tr->s = (SjPlotSeries){.label = label, .n = n, .ncols = TC_N, .cols = tr->cols};
}

static inline void test_traj_free(TestTraj *tr)
{
    for (int k = 0; k < TC_N; k++) free(tr->c[k]);
}

/* 1 if a gnuplot can be started (with the environment as it is). */
static inline int have_gnuplot(void)
{
    SjPlotter *p = sj_plotter_new();
    SjErr e = {0};
    int ok = p && sj_plotter_check(p, &e) == SJ_OK;
    sj_plotter_free(p);
    return ok;
}

static inline int file_exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

static inline long file_size(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 ? (long)st.st_size : -1;
}

/* Reads the first n bytes of a file; returns how many were read. */
static inline size_t file_head(const char *path, unsigned char *buf, size_t n)
{
    FILE *f = fopen(path, "rb");
    if (!f) return 0;
    size_t k = fread(buf, 1, n, f);
    fclose(f);
    return k;
}

/* A fresh empty folder for a test's output files. */
static inline void test_outdir(char *dst, size_t cap, const char *name)
{
    const char *base = getenv("TMPDIR");
    snprintf(dst, cap, "%s/skipjet-test-%s-%ld", base && *base ? base : "/tmp", name,
             (long)getpid());
    mkdir(dst, 0777);
}

/* Counts the entries of a folder (without . and ..). */
#include <dirent.h>
static inline int dir_count(const char *path)
{
    DIR *d = opendir(path);
    if (!d) return -1;
    int n = 0;
    struct dirent *e;
    while ((e = readdir(d)) != NULL)
        if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..")) n++;
    closedir(d);
    return n;
}

static inline void rm_rf_flat(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d) return;
    struct dirent *e;
    char p[1024];
    while ((e = readdir(d)) != NULL) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..")) continue;
        snprintf(p, sizeof p, "%s/%s", dir, e->d_name);
        unlink(p);
    }
    closedir(d);
    rmdir(dir);
}

#endif
