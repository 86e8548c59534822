/* A flight cancelled (the TUI cancels the run in progress at every edit,
 * then makes that run's rows): the rows made later stop where the
 * flight's count of row instants does, inside the buffer reserved for
 * them. Many rounds of flights with many rows (output.dt 1 ms), flown
 * again and again until another thread cancels one, at a different
 * moment each round. */
#define _POSIX_C_SOURCE 200809L
#include <pthread.h>
#include <stdatomic.h>
#include <time.h>

#include "flight.h"
#include "tap.h"

typedef struct {
    atomic_int cancel;
    atomic_int started;
    int rc, rows_rc;
    size_t n, cap;
    SjTrajectory tr;
} Round;

static void *flier(void *arg)
{
    Round *r = arg;
    SjScenario sc;
    sj_scenario_default(&sc);
    sc.output.dt = 0.001;
    sc.output.max_rows = 200000;
    sc.stop.t_max = 120;
    atomic_store(&r->started, 1);
    for (long i = 0; i < 100000000L; i++) { /* until the cancel */
        r->rc = sj_simulate(&sc, &r->cancel, &r->tr, NULL);
        if (r->rc != SJ_OK) break;
    }
    SjErr e = {0};
    r->rows_rc = sj_traj_rows(&r->tr, &e);
    r->n = r->tr.n;
    r->cap = r->tr.cap;
    return NULL;
}

int main(void)
{
    int rounds = 40, interrupted = 0, inside = 1, made = 1;
    for (int k = 0; k < rounds; k++) {
        static Round r;
        SjTrajectory keep = r.tr;
        r = (Round){.tr = keep};
        pthread_t th;
        if (pthread_create(&th, NULL, flier, &r) != 0) {
            tap_ok(0, "pthread_create");
            return tap_done();
        }
        while (!atomic_load(&r.started)) {
            struct timespec ts = {0, 100000};
            nanosleep(&ts, NULL);
        }
        struct timespec ts = {0, 1000000L + 731000L * k}; /* 1 ms to 30 ms into the flights */
        nanosleep(&ts, NULL);
        r.cancel = 1;
        pthread_join(th, NULL);
        interrupted += r.rc == SJ_EINTR;
        made = made && r.rows_rc == SJ_OK;
        inside = inside && r.n <= r.cap;
        if (k == rounds - 1) sj_traj_free(&r.tr);
    }
    tap_ok(interrupted == rounds, "every round's flight is interrupted (%d of %d)", interrupted, rounds);
    tap_ok(made, "the rows of every interrupted flight are made");
    tap_ok(inside, "no interrupted flight makes more rows than were reserved for it");
    return tap_done();
}
