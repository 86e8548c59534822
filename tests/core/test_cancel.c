/* The cancel flag set by another thread (the TUI's Esc, a SIGINT handler)
 * while sj_simulate runs: the run stops with SJ_EINTR and an interrupted
 * trajectory. Run under ThreadSanitizer (build-tsan), this is also the
 * check that the flag is shared without a data race. */
#define _POSIX_C_SOURCE 200809L
#include <pthread.h>
#include <stdatomic.h>
#include <time.h>

#include "flight.h"
#include "tap.h"

typedef struct {
    atomic_int cancel;
    atomic_int started;
    long runs;     /* flights finished before the flag was seen */
    int last_rc;   /* rc of the flight that saw it */
    int end_reason;
    SjTrajectory tr;
} Shared;

/* flies the default scenario (Fig. 7) again and again until one is
 * interrupted; the cap keeps a broken flag from hanging the test */
static void *flier(void *arg)
{
    Shared *s = arg;
    SjScenario sc;
    sj_scenario_default(&sc);
    atomic_store(&s->started, 1);
    for (s->runs = 0; s->runs < 1000000; s->runs++) {
        s->last_rc = sj_simulate(&sc, &s->cancel, &s->tr, NULL);
        if (s->last_rc != SJ_OK) break;
    }
    s->end_reason = s->tr.sum.end_reason;
    return NULL;
}

int main(void)
{
    static Shared s;
    pthread_t th;
    if (pthread_create(&th, NULL, flier, &s) != 0) {
        tap_ok(0, "pthread_create");
        return tap_done();
    }
    while (!atomic_load(&s.started)) {
        struct timespec ts = {0, 1000000};
        nanosleep(&ts, NULL);
    }
    struct timespec ts = {0, 20000000}; /* let a few flights run */
    nanosleep(&ts, NULL);
    s.cancel = 1;
    pthread_join(th, NULL);
    tap_ok(s.last_rc == SJ_EINTR, "a flag set by another thread stops the running flight with SJ_EINTR "
           "(rc %d after %ld whole flights)", s.last_rc, s.runs);
    tap_ok(s.end_reason == SJ_END_INTERRUPTED, "its trajectory ends 'interrupted' (%s)",
           sj_end_names[s.end_reason]);
    sj_traj_free(&s.tr);
    return tap_done();
}
