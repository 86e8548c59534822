/* Failures: gnuplot's own errors come back as messages, a killed gnuplot
 * is restarted, a missing one gives the clear install message, a hung one
 * is stopped, temporary files go away, nothing is printed. */
#define _GNU_SOURCE
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>

#include "plot_test.h"

static char dir[512];

static int text_plot(SjPlotter *p, TestTraj *tr, SjErr *e)
{
    SjPlotSpec sp = {.term = SJ_PLOT_TEXT, .width = 60, .height = 20};
    SjPlotResult r;
    return sj_plot(p, &tr->s, 1, &sp, &r, e);
}

static void write_script(const char *path, const char *body)
{
    FILE *f = fopen(path, "w");
    fputs(body, f);
    fclose(f);
    chmod(path, 0755);
}

/* The data folder of a plotter, from the command stream. */
static void data_dir(SjPlotter *p, char *dst, size_t cap)
{
    const char *c = sj_plotter_last_commands(p);
    const char *q = strstr(c, "/d0_0.bin");
    dst[0] = '\0';
    if (!q) return;
    const char *a = q;
    while (a > c && a[-1] != '\'') a--;
    snprintf(dst, cap, "%.*s", (int)(q - a), a);
}

static void test_gnuplot_errors(TestTraj *tr)
{
    SjPlotter *p = sj_plotter_new();
    SjErr e = {0};
    SjPlotResult r;
    int rc = sj_plotter_raw(p, "print 6*7", &r, &e);
    tap_ok(rc == SJ_OK && strcmp(r.output, "42\n") == 0, "raw: output comes back ('%.*s' and a newline)",
           r.output ? (int)strcspn(r.output, "\n") : 6, r.output ? r.output : "(null)");
    long pid = sj_plotter_pid(p);

    rc = sj_plotter_raw(p, "plot foo(x)", &r, &e);
    tap_ok(rc == SJ_EIO && strstr(e.msg, "undefined function: foo"),
           "raw: a bad command returns gnuplot's message: %s", e.msg);
    rc = sj_plotter_raw(p, "set term dumb\nplot sin(x) using nosuchcolumn", &r, &e);
    tap_ok(rc == SJ_EIO && strstr(e.msg, "gnuplot:"), "raw: a bad column: %s", e.msg);
    rc = sj_plotter_raw(p, "print 'still here'", &r, &e);
    tap_ok(rc == SJ_OK && sj_plotter_pid(p) == pid && strstr(r.output, "still here"),
           "gnuplot survives its errors (same process)");
    rc = sj_plotter_raw(p, "set xrange [1:0:2]", &r, &e);
    tap_ok(rc == SJ_EIO && strstr(e.msg, "expecting"), "raw: syntax error: %s", e.msg);
    /* a trailing continuation or an open multiplot do not hang the next call */
    rc = sj_plotter_raw(p, "print 1, \\", &r, &e);
    rc = sj_plotter_raw(p, "set term dumb\nset multiplot layout 2,1\nplot sin(x)", &r, &e);
    rc = text_plot(p, tr, &e);
    tap_ok(rc == SJ_OK, "a plot after raw leftovers (open multiplot) works%s%s", rc ? ": " : "",
           rc ? e.msg : "");

    /* warnings are returned, not printed, and are no error */
    double t[3] = {0, 1, 2}, y[3] = {5, 5, 5};
    SjPlotColumn c[2] = {{"t", t, 0, NULL}, {"V", y, 0, NULL}};
    SjPlotSeries s = {.label = "flat", .n = 3, .ncols = 2, .cols = c};
    const char *tv[] = {"t:V"};
    SjPlotSpec sp = {.term = SJ_PLOT_TEXT, .width = 60, .height = 20, .npanels = 1, .panels = tv};
    rc = sj_plot(p, &s, 1, &sp, &r, &e);
    tap_ok(rc == SJ_OK && r.log && strstr(r.log, "empty y range"),
           "a warning comes back in the log: '%s'", r.log ? r.log : "(null)");
    sj_plotter_free(p);
}

static void test_restart(TestTraj *tr)
{
    SjPlotter *p = sj_plotter_new();
    SjErr e = {0};
    SjPlotResult r;
    int rc = text_plot(p, tr, &e);
    long pid1 = sj_plotter_pid(p);
    tap_ok(rc == SJ_OK && pid1 > 0, "first plot, gnuplot pid %ld", pid1);
    kill((pid_t)pid1, SIGKILL);
    rc = text_plot(p, tr, &e);
    long pid2 = sj_plotter_pid(p);
    tap_ok(rc == SJ_OK && pid2 > 0 && pid2 != pid1,
           "killed between two plots: the second plot works (new pid %ld)%s%s", pid2,
           rc ? ": " : "", rc ? e.msg : "");
    /* killed and already gone (reaped by the plotter on the next call) */
    kill((pid_t)pid2, SIGKILL);
    usleep(100000);
    rc = sj_plotter_raw(p, "print 'raw after kill'", &r, &e);
    tap_ok(rc == SJ_OK && strstr(r.output, "raw after kill") && sj_plotter_pid(p) != pid2,
           "raw commands after a kill run once, on a new gnuplot%s%s", rc ? ": " : "",
           rc ? e.msg : "");
    /* killed with SIGTERM, to a PNG */
    kill((pid_t)sj_plotter_pid(p), SIGTERM);
    char path[1024];
    snprintf(path, sizeof path, "%s/after-kill.png", dir);
    SjPlotSpec sp = {.path = path, .width = 400, .height = 300};
    rc = sj_plot(p, &tr->s, 1, &sp, &r, &e);
    tap_ok(rc == SJ_OK && file_size(path) > 0, "a PNG after SIGTERM works");
    /* gnuplot exits on its own (raw 'exit'): reported, then restarted */
    rc = sj_plotter_raw(p, "exit", &r, &e);
    tap_ok(rc == SJ_EIO && strstr(e.msg, "restarted"), "raw 'exit': %s", e.msg);
    rc = text_plot(p, tr, &e);
    tap_ok(rc == SJ_OK, "and the next plot restarts it");

    /* a hung gnuplot is stopped at the timeout and restarted next time */
    sj_plotter_set_timeout(p, 300);
    rc = sj_plotter_raw(p, "pause 30", &r, &e);
    tap_ok(rc == SJ_EIO && strstr(e.msg, "did not answer"), "hung gnuplot: %s", e.msg);
    sj_plotter_set_timeout(p, 0);
    rc = text_plot(p, tr, &e);
    tap_ok(rc == SJ_OK, "plot after a timeout works");
    sj_plotter_free(p);
}

static void test_missing(TestTraj *tr)
{
    char *old = getenv("SKIPJET_GNUPLOT") ? strdup(getenv("SKIPJET_GNUPLOT")) : NULL;
    SjErr e = {0};
    SjPlotResult r;

    setenv("SKIPJET_GNUPLOT", "/nonexistent/gnuplot", 1);
    SjPlotter *p = sj_plotter_new();
    int rc = text_plot(p, tr, &e);
    tap_ok(rc == SJ_ENOTFOUND && strstr(e.msg, "gnuplot is not installed") &&
               strstr(e.msg, "apt-get install gnuplot-nox"),
           "SKIPJET_GNUPLOT=/nonexistent: %s", e.msg);
    char path[1024];
    snprintf(path, sizeof path, "%s/none.png", dir);
    SjPlotSpec sp = {.path = path};
    SjErr e2 = {0};
    rc = sj_plot(p, &tr->s, 1, &sp, &r, &e2);
    tap_ok(rc == SJ_ENOTFOUND && strcmp(e.msg, e2.msg) == 0 && !file_exists(path),
           "a PNG gives the same message and no file");
    rc = sj_plotter_raw(p, "print 1", &r, &e2);
    tap_ok(rc == SJ_ENOTFOUND && strstr(e2.msg, "apt-get install"), "raw too");
    tap_ok(sj_plotter_check(p, &e2) == SJ_ENOTFOUND, "check says so");
    sj_plotter_free(p);

    /* no gnuplot on PATH */
    unsetenv("SKIPJET_GNUPLOT");
    char *path_env = strdup(getenv("PATH") ? getenv("PATH") : "");
    setenv("PATH", "/nonexistent-bin", 1);
    p = sj_plotter_new();
    rc = text_plot(p, tr, &e);
    tap_ok(rc == SJ_ENOTFOUND && strstr(e.msg, "not installed") && strstr(e.msg, "PATH") &&
               strstr(e.msg, "apt-get install gnuplot-nox"),
           "no gnuplot on PATH: %s", e.msg);
    sj_plotter_free(p);
    setenv("PATH", path_env, 1);
    free(path_env);

    /* a "gnuplot" that dies at once */
    setenv("SKIPJET_GNUPLOT", "/bin/false", 1);
    p = sj_plotter_new();
    rc = text_plot(p, tr, &e);
    tap_ok(rc == SJ_EIO && strstr(e.msg, "exited with status 1"), "gnuplot dies at start: %s",
           e.msg);
    sj_plotter_free(p);

    /* one that says something and dies after reading a little */
    char script[1024];
    snprintf(script, sizeof script, "%s/dying-gnuplot", dir);
    write_script(script, "#!/bin/sh\nread line\necho 'fatal: out of cheese' >&2\nexit 3\n");
    setenv("SKIPJET_GNUPLOT", script, 1);
    p = sj_plotter_new();
    rc = text_plot(p, tr, &e);
    tap_ok(rc == SJ_EIO && strstr(e.msg, "status 3") && strstr(e.msg, "out of cheese"),
           "gnuplot dies with a message: %s", e.msg);
    sj_plotter_free(p);
    unlink(script);

    if (old) setenv("SKIPJET_GNUPLOT", old, 1);
    else unsetenv("SKIPJET_GNUPLOT");
    free(old);
}

static void test_tmpfiles(TestTraj *tr)
{
    SjPlotter *p = sj_plotter_new();
    SjErr e = {0};
    int rc = text_plot(p, tr, &e);
    char dd[1024];
    data_dir(p, dd, sizeof dd);
    tap_ok(rc == SJ_OK && dd[0] && !file_exists(dd),
           "the data files are gone once gnuplot has read them");
    setenv("SKIPJET_PLOT_KEEP", "1", 1);
    rc = text_plot(p, tr, &e);
    data_dir(p, dd, sizeof dd);
    tap_ok(rc == SJ_OK && dd[0] && dir_count(dd) > 0, "SKIPJET_PLOT_KEEP=1 keeps them");
    sj_plotter_free(p);
    tap_ok(dd[0] && !file_exists(dd), "sj_plotter_free removes the folder");

    /* at exit, without free */
    int fds[2];
    if (pipe(fds) != 0) return;
    pid_t pid = fork();
    if (pid == 0) {
        close(fds[0]);
        SjPlotter *q = sj_plotter_new();
        SjErr e2 = {0};
        if (text_plot(q, tr, &e2) == SJ_OK) {
            char d2[1024];
            data_dir(q, d2, sizeof d2);
            if (!file_exists(d2) || write(fds[1], d2, strlen(d2)) < 0) _exit(2);
        }
        exit(0); /* runs the atexit cleanup */
    }
    close(fds[1]);
    char d2[1024] = "";
    ssize_t n = read(fds[0], d2, sizeof d2 - 1);
    close(fds[0]);
    int st = 0;
    waitpid(pid, &st, 0);
    if (n > 0) d2[n] = '\0';
    tap_ok(n > 0 && WIFEXITED(st) && WEXITSTATUS(st) == 0 && !file_exists(d2),
           "exit removes the folder of a plotter never freed");
    unsetenv("SKIPJET_PLOT_KEEP");
}

/* The plotter leaves SIGPIPE's action alone (a program that relies on dying
 * of it at a closed pipe still does), and survives a dead gnuplot all the
 * same: the write into its pipe is an EPIPE, not the signal. */
static void test_sigpipe(TestTraj *tr)
{
    struct sigaction sa;
    sigaction(SIGPIPE, NULL, &sa);
    int was_default = sa.sa_handler == SIG_DFL;
    SjPlotter *p = sj_plotter_new();
    SjErr e = {0};
    int rc = text_plot(p, tr, &e);
    sigaction(SIGPIPE, NULL, &sa);
    tap_ok(was_default && rc == SJ_OK && sa.sa_handler == SIG_DFL,
           "SIGPIPE keeps its default action after a plot");
    /* a gnuplot that is gone before the write: the plot fails or restarts,
     * and this process is still here to say so */
    for (int i = 0; i < 5; i++) {
        kill((pid_t)sj_plotter_pid(p), SIGKILL);
        rc = text_plot(p, tr, &e);
    }
    sigaction(SIGPIPE, NULL, &sa);
    tap_ok(sa.sa_handler == SIG_DFL, "writes to a killed gnuplot raise no SIGPIPE (last: %s)",
           rc ? e.msg : "ok");
    sigset_t pend;
    sigpending(&pend);
    tap_ok(!sigismember(&pend, SIGPIPE), "and leave none pending");
    /* the SIGTERM/SIGHUP cleanup handler exists only while temporary
     * files do: after a text plot they are gone, and so is the handler */
    struct sigaction st, sh;
    sigaction(SIGTERM, NULL, &st);
    sigaction(SIGHUP, NULL, &sh);
    tap_ok(st.sa_handler == SIG_DFL && sh.sa_handler == SIG_DFL,
           "SIGTERM and SIGHUP have their default action between plots");
    sj_plotter_free(p);
}

static void test_silent(TestTraj *tr)
{
    /* gnuplot's stderr and our own go nowhere near the terminal */
    char path[1024];
    snprintf(path, sizeof path, "%s/stderr.txt", dir);
    fflush(stderr);
    int saved = dup(2);
    int fd = open(path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 2);
    close(fd);
    SjPlotter *p = sj_plotter_new();
    SjErr e = {0};
    SjPlotResult r;
    sj_plotter_raw(p, "plot foo(x)\nprint nosuchvar\nset term dumb\nplot [1:1] x", &r, &e);
    text_plot(p, tr, &e);
    sj_plotter_free(p);
    fflush(stderr);
    dup2(saved, 2);
    close(saved);
    tap_ok(file_size(path) == 0, "nothing reaches stderr (%ld bytes)", file_size(path));
    unlink(path);
}

int main(void)
{
    /* a run under nohup inherits SIGHUP ignored, which the helper rightly
     * leaves alone: start from the default actions this test is about */
    signal(SIGHUP, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    test_outdir(dir, sizeof dir, "errors");
    TestTraj tr;
    test_traj_make(&tr, 2001, 0, "skip");
    test_missing(&tr); /* needs no gnuplot */
    if (!have_gnuplot()) {
        tap_skip("the tests that drive gnuplot", "no gnuplot");
    } else {
        test_sigpipe(&tr); /* first: before any plotter has run */
        test_gnuplot_errors(&tr);
        test_restart(&tr);
        test_tmpfiles(&tr);
        test_silent(&tr);
    }
    test_traj_free(&tr);
    rm_rf_flat(dir);
    return tap_done();
}
