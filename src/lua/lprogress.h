/* Progress of long work on stderr: a bar with the rate and the time left,
 * redrawn at most ten times a second, when stderr is a terminal; a plain
 * line every SKIPJET_PROGRESS_EVERY seconds (default 10) when it is not
 * (logs). SKIPJET_PROGRESS=0 silences it, =1 forces the plain lines. */
#ifndef SJ_LPROGRESS_H
#define SJ_LPROGRESS_H

typedef struct SjlProgress {
    char label[32];
    long total, start; /* start: done before this run (resumed) */
    double t0, last;
    double every;
    int tty, on, drawn;
} SjlProgress;

/* on: 0 off, 1 on, -1 automatic (on for a terminal or a log alike). */
void sjl_progress_start(SjlProgress *p, const char *label, long total, long start, int on);
void sjl_progress_update(SjlProgress *p, long done);
/* The final line (always printed when on). */
void sjl_progress_end(SjlProgress *p, long done);

#endif
