#define _POSIX_C_SOURCE 200809L
#include "lprogress.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void sjl_progress_start(SjlProgress *p, const char *label, long total, long start, int on)
{
    memset(p, 0, sizeof *p);
    snprintf(p->label, sizeof p->label, "%s", label);
    p->total = total;
    p->start = start;
    p->t0 = p->last = now();
    const char *env = getenv("SKIPJET_PROGRESS");
    p->tty = isatty(2) && !(env && !strcmp(env, "1"));
    p->on = on != 0 && !(env && !strcmp(env, "0"));
    const char *ev = getenv("SKIPJET_PROGRESS_EVERY");
    p->every = ev && atof(ev) > 0 ? atof(ev) : 10;
}

static void fmt_time(char *b, size_t n, double s)
{
    if (!(s >= 0) || s > 1e7) snprintf(b, n, "?");
    else if (s < 60) snprintf(b, n, "%.0f s", s);
    else if (s < 3600) snprintf(b, n, "%d:%02d", (int)s / 60, (int)s % 60);
    else snprintf(b, n, "%d:%02d:%02d", (int)s / 3600, (int)s / 60 % 60, (int)s % 60);
}

static void draw(SjlProgress *p, long done, int final)
{
    double t = now(), el = t - p->t0;
    long mine = done - p->start;
    double rate = el > 0 ? (double)mine / el : 0;
    double left = rate > 0 ? (double)(p->total - done) / rate : -1;
    char eta[32], elapsed[32];
    fmt_time(eta, sizeof eta, left);
    fmt_time(elapsed, sizeof elapsed, el);
    double frac = p->total > 0 ? (double)done / (double)p->total : 1;
    if (p->tty) {
        char bar[31];
        int fill = (int)(frac * 30);
        for (int i = 0; i < 30; i++) bar[i] = i < fill ? '#' : '.';
        bar[30] = 0;
        if (final)
            fprintf(stderr, "\r%s [%s] %3.0f%%  %ld/%ld  %.0f/s  in %s   \n", p->label, bar, 100 * frac, done,
                    p->total, rate, elapsed);
        else
            fprintf(stderr, "\r%s [%s] %3.0f%%  %ld/%ld  %.0f/s  ETA %s   ", p->label, bar, 100 * frac, done,
                    p->total, rate, eta);
    } else {
        fprintf(stderr, "%s: %ld/%ld (%.0f%%), %.0f/s, %s %s\n", p->label, done, p->total, 100 * frac, rate,
                final ? "took" : "ETA", final ? elapsed : eta);
    }
    fflush(stderr);
    p->last = t;
    p->drawn = 1;
}

void sjl_progress_update(SjlProgress *p, long done)
{
    if (!p->on) return;
    double t = now();
    if (t - p->last < (p->tty ? 0.1 : p->every)) return;
    draw(p, done, 0);
}

void sjl_progress_end(SjlProgress *p, long done)
{
    if (p->on) draw(p, done, 1);
}
