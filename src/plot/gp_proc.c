#define _GNU_SOURCE
#include "gp_proc.h"

#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/random.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "sj_clock.h"
#include "sj_plot.h"

extern char **environ;

/* The marker line that ends a batch: "__SJSYNC_<nonce>__ <seq> <errno>
 * <errmsg>". The nonce is random per process, so no text that gnuplot
 * prints from a title or label can end a batch early. */
static char marker[40];
static pthread_once_t marker_once = PTHREAD_ONCE_INIT;

static void marker_init(void)
{
    unsigned long long r = 0;
    if (getrandom(&r, sizeof r, GRND_NONBLOCK) != (ssize_t)sizeof r) {
        struct timespec ts;
        clock_gettime(CLOCK_REALTIME, &ts);
        r = ((unsigned long long)ts.tv_nsec << 20) ^ (unsigned long long)ts.tv_sec ^
            ((unsigned long long)getpid() << 40) ^ (unsigned long long)(size_t)&r;
    }
    snprintf(marker, sizeof marker, "__SJSYNC_%016llx__", r);
}

void gp_init(GpProc *g)
{
    memset(g, 0, sizeof *g);
    g->pid = -1;
    g->fd_in = g->fd_out = g->fd_err = -1;
    g->timeout_ms = 60000;
}

static void close_fd(int *fd)
{
    if (*fd >= 0) close(*fd);
    *fd = -1;
}

/* Reaps the child, waiting at most wait_ms before killing it. Returns the
 * wait status, or -1 when it was not ours to reap (ECHILD). */
static int reap(GpProc *g, int wait_ms)
{
    int st = 0;
    double end = sj_monotonic_s() + wait_ms / 1e3;
    for (;;) {
        pid_t r = waitpid(g->pid, &st, WNOHANG);
        if (r == g->pid) break;
        if (r < 0 && errno != EINTR) {
            st = -1;
            break;
        }
        if (r == 0 && sj_monotonic_s() >= end) {
            kill(g->pid, SIGKILL);
            while (waitpid(g->pid, &st, 0) < 0 && errno == EINTR) {}
            break;
        }
        struct timespec ts = {0, 1000000};
        nanosleep(&ts, NULL);
    }
    g->pid = -1;
    return st;
}

static void close_all(GpProc *g)
{
    close_fd(&g->fd_in);
    close_fd(&g->fd_out);
    close_fd(&g->fd_err);
}

void gp_stop(GpProc *g)
{
    if (g->pid < 0) {
        close_all(g);
        return;
    }
    close_fd(&g->fd_in); /* gnuplot exits at the end of its input */
    close_fd(&g->fd_out);
    close_fd(&g->fd_err);
    reap(g, 1000);
}

void gp_free(GpProc *g)
{
    gp_stop(g);
    plot_buf_free(&g->out);
    plot_buf_free(&g->err);
    plot_buf_free(&g->log);
}

static const char *exe_name(void)
{
    const char *e = getenv("SKIPJET_GNUPLOT");
    return e && *e ? e : "gnuplot";
}

static int not_found(GpProc *g, SjErr *err)
{
    if (strcmp(g->exe, "gnuplot") == 0)
        return sj_err(err, SJ_ENOTFOUND,
                      "gnuplot is not installed (no 'gnuplot' on PATH) and plots need it; "
                      SJ_PLOT_NO_GNUPLOT_HINT);
    return sj_err(err, SJ_ENOTFOUND,
                  "gnuplot is not installed ('%.200s' from SKIPJET_GNUPLOT not found) and "
                  "plots need it; " SJ_PLOT_NO_GNUPLOT_HINT, g->exe);
}

/* The last non-empty line of the stderr text, for "gnuplot died" messages. */
static void last_err_line(const GpProc *g, char *dst, size_t cap)
{
    dst[0] = '\0';
    if (!g->err.len) return;
    const char *s = g->err.s;
    size_t end = g->err.len;
    while (end > 0 && (s[end - 1] == '\n' || s[end - 1] == ' ' || s[end - 1] == '\r')) end--;
    size_t beg = end;
    while (beg > 0 && s[beg - 1] != '\n') beg--;
    while (beg < end && s[beg] == ' ') beg++;
    size_t n = end - beg < cap - 1 ? end - beg : cap - 1;
    memcpy(dst, s + beg, n);
    dst[n] = '\0';
}

/* "gnuplot was killed by signal 9", naming the executable when it is not
 * the plain "gnuplot" (SKIPJET_GNUPLOT). */
static void describe_death(const GpProc *g, int st, char *dst, size_t cap)
{
    char who[300] = "";
    if (strcmp(g->exe, "gnuplot") != 0) snprintf(who, sizeof who, " (%.200s)", g->exe);
    if (st != -1 && WIFSIGNALED(st))
        snprintf(dst, cap, "%s was killed by signal %d", who, WTERMSIG(st));
    else if (st != -1 && WIFEXITED(st))
        snprintf(dst, cap, "%s exited with status %d", who, WEXITSTATUS(st));
    else snprintf(dst, cap, "%s ended", who);
}

static int spawn(GpProc *g, SjErr *err)
{
    int pin[2] = {-1, -1}, pout[2] = {-1, -1}, perr[2] = {-1, -1};
    snprintf(g->exe, sizeof g->exe, "%s", exe_name());
    if (pipe2(pin, O_CLOEXEC) < 0 || pipe2(pout, O_CLOEXEC) < 0 || pipe2(perr, O_CLOEXEC) < 0) {
        int e = errno;
        for (int i = 0; i < 2; i++) {
            close_fd(&pin[i]);
            close_fd(&pout[i]);
            close_fd(&perr[i]);
        }
        return sj_err(err, SJ_EIO, "cannot start gnuplot: pipe: %s", strerror(e));
    }
    posix_spawn_file_actions_t fa;
    posix_spawnattr_t at;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, pin[0], 0);
    posix_spawn_file_actions_adddup2(&fa, pout[1], 1);
    posix_spawn_file_actions_adddup2(&fa, perr[1], 2);
    posix_spawnattr_init(&at);
    /* Default signal actions (an ignored SIGPIPE would be inherited), no
     * blocked signals, and its own process group so that Ctrl-C in the
     * terminal does not reach it. */
    sigset_t def, none;
    sigemptyset(&def);
    sigaddset(&def, SIGPIPE);
    sigaddset(&def, SIGINT);
    sigaddset(&def, SIGQUIT);
    sigaddset(&def, SIGTERM);
    sigaddset(&def, SIGCHLD);
    sigemptyset(&none);
    posix_spawnattr_setsigdefault(&at, &def);
    posix_spawnattr_setsigmask(&at, &none);
    posix_spawnattr_setpgroup(&at, 0);
    posix_spawnattr_setflags(&at, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK |
                                      POSIX_SPAWN_SETPGROUP);
    char *argv[] = {g->exe, (char *)"-d", NULL};
    pid_t pid;
    int rc = posix_spawnp(&pid, g->exe, &fa, &at, argv, environ);
    posix_spawn_file_actions_destroy(&fa);
    posix_spawnattr_destroy(&at);
    close_fd(&pin[0]);
    close_fd(&pout[1]);
    close_fd(&perr[1]);
    if (rc != 0) {
        close_fd(&pin[1]);
        close_fd(&pout[0]);
        close_fd(&perr[0]);
        if (rc == ENOENT || rc == ENOTDIR) return not_found(g, err);
        return sj_err(err, SJ_EIO, "cannot start gnuplot ('%.200s'): %s", g->exe, strerror(rc));
    }
    g->pid = pid;
    g->fd_in = pin[1];
    g->fd_out = pout[0];
    g->fd_err = perr[0];
    fcntl(g->fd_in, F_SETFL, fcntl(g->fd_in, F_GETFL) | O_NONBLOCK);
    fcntl(g->fd_out, F_SETFL, fcntl(g->fd_out, F_GETFL) | O_NONBLOCK);
    fcntl(g->fd_err, F_SETFL, fcntl(g->fd_err, F_GETFL) | O_NONBLOCK);
    return SJ_OK;
}

int gp_ensure(GpProc *g, SjErr *err)
{
    if (g->pid > 0) {
        int st;
        pid_t r = waitpid(g->pid, &st, WNOHANG);
        if (r == 0) return SJ_OK; /* still running */
        /* Exited, or reaped by someone else (ECHILD): start a new one. */
        g->pid = -1;
        close_all(g);
    }
    int rc = spawn(g, err);
    if (rc < 0) return rc;
    /* `set print '-'` makes print go to stdout, where the markers are read;
     * GPVAL_TERMINALS tells which window terminals exist. */
    static const char init[] = "set print '-'\nprint 'terminals: ', GPVAL_TERMINALS\n";
    int died = 0;
    SjErr e2 = {0};
    rc = gp_batch(g, init, sizeof init - 1, &died, &e2);
    if (rc < 0) {
        if (died && strstr(e2.msg, "status 127")) return not_found(g, err);
        return sj_err(err, rc, "%s", e2.msg);
    }
    const char *t = strstr(g->out.s ? g->out.s : "", "terminals: ");
    g->terminals[0] = '\0';
    if (t) {
        t += strlen("terminals: ");
        size_t n = strcspn(t, "\n");
        if (n >= sizeof g->terminals - 2) n = sizeof g->terminals - 3;
        g->terminals[0] = ' ';
        memcpy(g->terminals + 1, t, n);
        g->terminals[n + 1] = ' ';
        g->terminals[n + 2] = '\0';
    }
    return SJ_OK;
}

int gp_has_terminal(const GpProc *g, const char *name)
{
    char pat[64];
    snprintf(pat, sizeof pat, " %s ", name);
    return strstr(g->terminals, pat) != NULL;
}

/* Finds the marker of this batch in the stdout text; returns its offset or
 * -1. It need not start a line: the dumb terminal's colour modes end a page
 * with an escape sequence and no newline. It must be complete (a newline
 * after it). */
static long find_marker(const PlotBuf *b, const char *mark, size_t from)
{
    if (!b->len) return -1;
    const char *p = strstr(b->s + from, mark);
    if (p && strchr(p + strlen(mark), '\n')) return (long)(p - b->s);
    return -1;
}

/* Builds the cleaned log (stderr without blank lines and leading spaces)
 * and picks the first error message with the command it came from. */
static void scan_stderr(GpProc *g, char *first, size_t cap, int *nerr)
{
    plot_buf_reset(&g->log);
    first[0] = '\0';
    *nerr = 0;
    const char *s = g->err.len ? g->err.s : "";
    const char *cmd = NULL;
    size_t cmdlen = 0;
    while (*s) {
        size_t n = strcspn(s, "\n");
        const char *e = s + n;
        const char *b = s;
        while (b < e && (*b == ' ' || *b == '\t' || *b == '\r')) b++;
        const char *t = e;
        while (t > b && (t[-1] == ' ' || t[-1] == '\r')) t--;
        int caret = 1; /* the line under an echoed command: spaces and ^ */
        for (const char *c = b; c < t; c++)
            if (*c != '^') caret = 0;
        if (t > b && !caret) {
            if (strncmp(b, "gnuplot> ", 9) == 0) {
                cmd = b + 9;
                cmdlen = (size_t)(t - cmd);
            } else {
                const char *m = b;
                if (strncmp(m, "line ", 5) == 0) {
                    const char *c = strchr(m, ':');
                    if (c && c < t) {
                        m = c + 1;
                        while (m < t && *m == ' ') m++;
                    }
                }
                int warn = strncasecmp(m, "warning", 7) == 0 ||
                           strncmp(m, "Press return", 12) == 0;
                if (!warn && (b != m || strncmp(b, "system error", 12) == 0)) {
                    if (*nerr == 0) {
                        if (cmd)
                            snprintf(first, cap, "%.*s (in: %.*s)", (int)(t - m), m,
                                     (int)(cmdlen > 80 ? 80 : cmdlen), cmd);
                        else snprintf(first, cap, "%.*s", (int)(t - m), m);
                    } else if (*nerr == 1 && strncmp(b, "system error", 12) == 0) {
                        size_t l = strlen(first);
                        snprintf(first + l, cap - l, ": %.*s", (int)(t - m), m);
                        (*nerr)--;
                    }
                    (*nerr)++;
                    cmd = NULL;
                }
                if (g->log.len) plot_buf_puts(&g->log, "\n");
                plot_buf_add(&g->log, b, (size_t)(t - b));
            }
        }
        s = *e ? e + 1 : e;
    }
}

/* write() that raises no SIGPIPE at a dead gnuplot: the signal is blocked
 * in this thread for the call, and one the write raised is taken back
 * before it is unblocked. The process's action for SIGPIPE is never
 * touched, so a program that dies of it at a closed stdout still does. */
static ssize_t write_nosigpipe(int fd, const void *buf, size_t n)
{
    sigset_t pipe_set, old, pending;
    sigemptyset(&pipe_set);
    sigaddset(&pipe_set, SIGPIPE);
    sigpending(&pending);
    int was_pending = sigismember(&pending, SIGPIPE);
    pthread_sigmask(SIG_BLOCK, &pipe_set, &old);
    ssize_t w = write(fd, buf, n);
    int e = errno;
    if (w < 0 && e == EPIPE && !was_pending) {
        struct timespec zero = {0, 0};
        while (sigtimedwait(&pipe_set, NULL, &zero) < 0 && errno == EINTR) {}
    }
    pthread_sigmask(SIG_SETMASK, &old, NULL);
    errno = e;
    return w;
}

/* One batch in flight: the input with its marker, and how far it got. */
typedef struct Pump {
    PlotBuf in;
    char mark[64];   /* "__SJSYNC_<nonce>__ <seq> " */
    size_t sent;     /* bytes of `in` written */
    size_t scanned;  /* stdout bytes searched for the marker */
    long marker;     /* its offset in stdout, -1 until it came */
    int dead, timed_out;
} Pump;

/* The batch's input: the commands, a blank line that ends a trailing
 * continuation (a line ending in '\'), and the marker (`set print '-'`
 * undoes a `set print` of raw commands). */
static int pump_init(GpProc *g, Pump *pu, const char *cmds, size_t len, SjErr *err)
{
    memset(pu, 0, sizeof *pu);
    pu->marker = -1;
    pthread_once(&marker_once, marker_init);
    g->seq++;
    snprintf(pu->mark, sizeof pu->mark, "%s %lu ", marker, g->seq);
    plot_buf_add(&pu->in, cmds, len);
    plot_buf_printf(&pu->in,
                    "\n\nset print '-'; print sprintf('%s %lu %%d %%s', GPVAL_ERRNO, "
                    "GPVAL_ERRMSG); reset errors\n",
                    marker, g->seq);
    if (pu->in.oom) {
        plot_buf_free(&pu->in);
        return sj_err(err, SJ_ENOMEM, "plot: out of memory");
    }
    return SJ_OK;
}

static void pump_write(GpProc *g, Pump *pu)
{
    ssize_t w = write_nosigpipe(g->fd_in, pu->in.s + pu->sent, pu->in.len - pu->sent);
    if (w > 0) pu->sent += (size_t)w;
    else if (w < 0 && errno != EAGAIN && errno != EINTR)
        close_fd(&g->fd_in); /* EPIPE: it died; read what is left */
}

static void pump_read_err(GpProc *g)
{
    char buf[4096];
    ssize_t k = read(g->fd_err, buf, sizeof buf);
    if (k > 0) plot_buf_add(&g->err, buf, (size_t)k);
    else if (k == 0 || (errno != EAGAIN && errno != EINTR)) close_fd(&g->fd_err);
}

static void pump_read_out(GpProc *g, Pump *pu)
{
    char buf[16384];
    ssize_t k = read(g->fd_out, buf, sizeof buf);
    if (k > 0) {
        plot_buf_add(&g->out, buf, (size_t)k);
        pu->marker = find_marker(&g->out, pu->mark, pu->scanned);
        /* next time, search only the new bytes (and a marker's length
         * before them) */
        if (pu->marker < 0) {
            const char *m = strstr(g->out.s + pu->scanned, pu->mark);
            if (m) pu->scanned = (size_t)(m - g->out.s);
            else if (g->out.len > strlen(pu->mark)) pu->scanned = g->out.len - strlen(pu->mark);
        }
    } else if (k == 0 || (errno != EAGAIN && errno != EINTR)) {
        close_fd(&g->fd_out);
        pu->dead = 1;
    }
}

/* "gnuplot was killed by signal 9: <its last words>; it is restarted..." */
static int death_error(GpProc *g, int st, SjErr *err)
{
    char last[160], why[400];
    describe_death(g, st, why, sizeof why);
    last_err_line(g, last, sizeof last);
    return sj_err(err, SJ_EIO, "gnuplot%s%s%s; it is restarted on the next plot", why,
                  last[0] ? ": " : "", last);
}

/* Writes and reads until the marker comes back, the process dies or the
 * deadline passes. SJ_OK when the loop ended (see pu->marker), or the
 * error of a child that died without closing its pipes. */
static int pump_run(GpProc *g, Pump *pu, int *died, SjErr *err)
{
    double deadline = sj_monotonic_s() + g->timeout_ms / 1e3;
    while (pu->marker < 0 && !pu->dead) {
        struct pollfd pf[3];
        int n = 0, iin = -1, iout = -1, ierr = -1;
        if (pu->sent < pu->in.len && g->fd_in >= 0) pf[iin = n++] = (struct pollfd){g->fd_in, POLLOUT, 0};
        if (g->fd_out >= 0) pf[iout = n++] = (struct pollfd){g->fd_out, POLLIN, 0};
        if (g->fd_err >= 0) pf[ierr = n++] = (struct pollfd){g->fd_err, POLLIN, 0};
        long left = (long)(1e3 * (deadline - sj_monotonic_s()));
        if (left <= 0) {
            pu->timed_out = 1;
            break;
        }
        int r = poll(pf, (nfds_t)n, (int)(left > 1000 ? 1000 : left));
        if (r < 0) {
            if (errno == EINTR) continue;
            pu->dead = 1;
            break;
        }
        if (r == 0) {
            /* A quiet child may have died without closing its pipes (a
             * helper such as gnuplot_qt holds them): check now and then. */
            int st;
            if (waitpid(g->pid, &st, WNOHANG) == g->pid) {
                g->pid = -1;
                close_all(g);
                if (died) *died = 1;
                return death_error(g, st, err);
            }
            continue;
        }
        if (iin >= 0 && (pf[iin].revents & (POLLOUT | POLLERR | POLLHUP))) pump_write(g, pu);
        if (ierr >= 0 && (pf[ierr].revents & (POLLIN | POLLHUP | POLLERR))) pump_read_err(g);
        if (iout >= 0 && (pf[iout].revents & (POLLIN | POLLHUP | POLLERR))) pump_read_out(g, pu);
    }
    return SJ_OK;
}

/* Dead or hung: collect the rest of stderr, then end it. */
static int batch_failed(GpProc *g, int timed_out, int *died, SjErr *err)
{
    if (timed_out) kill(g->pid, SIGKILL);
    if (g->fd_err >= 0) {
        char buf[4096];
        ssize_t k;
        struct pollfd pf = {g->fd_err, POLLIN, 0};
        while (poll(&pf, 1, 100) > 0 && (k = read(g->fd_err, buf, sizeof buf)) > 0)
            plot_buf_add(&g->err, buf, (size_t)k);
    }
    close_all(g);
    int st = reap(g, 1000);
    if (died) *died = 1;
    int nerr;
    char first[SJ_ERRMSG_MAX];
    scan_stderr(g, first, sizeof first, &nerr);
    if (timed_out)
        return sj_err(err, SJ_EIO,
                      "gnuplot did not answer within %d ms and was stopped; "
                      "it is restarted on the next plot", g->timeout_ms);
    return death_error(g, st, err);
}

/* The marker came: its GPVAL_ERRNO and GPVAL_ERRMSG, and the first error
 * message on stderr (more precise, with the command it came from). */
static int batch_done(GpProc *g, const Pump *pu, SjErr *err)
{
    /* stderr written before the marker is already in the pipe. */
    if (g->fd_err >= 0) {
        char buf[4096];
        ssize_t k;
        while ((k = read(g->fd_err, buf, sizeof buf)) > 0) plot_buf_add(&g->err, buf, (size_t)k);
    }
    char msg[SJ_ERRMSG_MAX] = "";
    const char *p = g->out.s + pu->marker + strlen(pu->mark);
    int gerr = atoi(p);
    p = strchr(p, ' ');
    if (p) {
        p++;
        size_t n = strcspn(p, "\n");
        snprintf(msg, sizeof msg, "%.*s", (int)n, p);
    }
    g->out.len = (size_t)pu->marker; /* drop the marker line (and anything after) */
    g->out.s[g->out.len] = '\0';

    char first[SJ_ERRMSG_MAX];
    int nerr;
    scan_stderr(g, first, sizeof first, &nerr);
    if (gerr != 0) {
        if (first[0]) return sj_err(err, SJ_EIO, "gnuplot: %s", first);
        return sj_err(err, SJ_EIO, "gnuplot: %s", msg[0] ? msg : "error");
    }
    return SJ_OK;
}

int gp_batch(GpProc *g, const char *cmds, size_t len, int *died, SjErr *err)
{
    if (died) *died = 0;
    plot_buf_reset(&g->out);
    plot_buf_reset(&g->err);
    plot_buf_reset(&g->log);
    if (g->pid < 0) return sj_err(err, SJ_EIO, "gnuplot is not running");
    Pump pu;
    int rc = pump_init(g, &pu, cmds, len, err);
    if (rc < 0) return rc;
    rc = pump_run(g, &pu, died, err);
    plot_buf_free(&pu.in);
    if (rc < 0) return rc;
    if (g->out.oom || g->err.oom) {
        gp_stop(g);
        return sj_err(err, SJ_ENOMEM, "plot: out of memory reading gnuplot's output");
    }
    if (pu.marker < 0) return batch_failed(g, pu.timed_out, died, err);
    return batch_done(g, &pu, err);
}
