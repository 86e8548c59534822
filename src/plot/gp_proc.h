/* One gnuplot child process behind three pipes; internal to src/plot.
 * gp_batch sends a batch of commands followed by a sync marker that carries
 * GPVAL_ERRNO and GPVAL_ERRMSG, and reads stdout and stderr (with poll, so a
 * chatty gnuplot never blocks) until the marker comes back, the process
 * dies or the timeout passes. */
#ifndef SJ_GP_PROC_H
#define SJ_GP_PROC_H

#include <sys/types.h>

#include "plot_buf.h"
#include "sj_error.h"

typedef struct GpProc {
    pid_t pid;          /* -1 when not running */
    int fd_in, fd_out, fd_err; /* parent ends, -1 when closed */
    unsigned long seq;  /* number of the last marker sent */
    int timeout_ms;
    PlotBuf out;        /* stdout of the last batch, marker line removed */
    PlotBuf err;        /* stderr of the last batch */
    PlotBuf log;        /* cleaned stderr: one warning a line */
    char terminals[1024]; /* GPVAL_TERMINALS, space-separated */
    char exe[512];      /* what was (or will be) spawned */
} GpProc;

void gp_init(GpProc *g);
/* Ends the process (closes its stdin, waits briefly, then kills) and frees. */
void gp_free(GpProc *g);
void gp_stop(GpProc *g);

/* Starts gnuplot if it is not running (reaping a dead one first). */
int gp_ensure(GpProc *g, SjErr *err);

/* Runs cmds (len bytes; need not end in a newline) and waits for the
 * marker. SJ_OK, or SJ_EIO with gnuplot's first error message (the process
 * keeps running), or SJ_EIO when it died or timed out (the process is gone
 * and gp_ensure restarts it). `died` (may be NULL) is set to 1 when the
 * failure was a dead process. */
int gp_batch(GpProc *g, const char *cmds, size_t len, int *died, SjErr *err);

/* 1 if `name` is one of gnuplot's terminals (after a successful start). */
int gp_has_terminal(const GpProc *g, const char *name);

#endif
