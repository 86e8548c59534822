/* The plotter: turns series and a spec into data files plus one gnuplot
 * command batch, runs it, and returns text lines or a finished file. */
#define _GNU_SOURCE
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <pthread.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "gp_proc.h"
#include "plot_buf.h"
#include "sj_plot.h"

#define DEFAULT_FONT "DejaVu Sans"
#define LIVE_POINTS 2000

struct SjPlotter {
    GpProc gp;
    PlotBuf cmds;        /* the last batch */
    char tmpdir[512];    /* private folder for data files, "" until needed */
    pid_t owner;         /* the process that made tmpdir */
    char **lines;        /* text result */
    int nlines;
    char *path;          /* file result */
    char tmp_out[1100];  /* the temporary output file while a file plot runs */
    struct SjPlotter *next; /* registry for the exit cleanup */
};

/* {==== Temporary folders: a registry so that exit removes them ====} */

static pthread_mutex_t reg_lock = PTHREAD_MUTEX_INITIALIZER;
static SjPlotter *reg_head;
static pthread_once_t reg_once = PTHREAD_ONCE_INIT;

static void rm_tmpdir(SjPlotter *p)
{
    if (p->tmp_out[0] && p->owner == getpid()) unlink(p->tmp_out);
    p->tmp_out[0] = '\0';
    if (!p->tmpdir[0] || p->owner != getpid()) return;
    DIR *d = opendir(p->tmpdir);
    if (d) {
        struct dirent *e;
        char path[1024];
        while ((e = readdir(d)) != NULL) {
            if (e->d_name[0] == '.') continue;
            snprintf(path, sizeof path, "%s/%s", p->tmpdir, e->d_name);
            unlink(path);
        }
        closedir(d);
    }
    rmdir(p->tmpdir);
    p->tmpdir[0] = '\0';
}

void sj_plot_cleanup(void)
{
    pthread_mutex_lock(&reg_lock);
    for (SjPlotter *p = reg_head; p; p = p->next) rm_tmpdir(p);
    pthread_mutex_unlock(&reg_lock);
}

static void reg_init(void)
{
    atexit(sj_plot_cleanup);
}

static void reg_add(SjPlotter *p)
{
    pthread_once(&reg_once, reg_init);
    pthread_mutex_lock(&reg_lock);
    p->next = reg_head;
    reg_head = p;
    pthread_mutex_unlock(&reg_lock);
}

static void reg_remove(SjPlotter *p)
{
    pthread_mutex_lock(&reg_lock);
    for (SjPlotter **q = &reg_head; *q; q = &(*q)->next) {
        if (*q == p) {
            *q = p->next;
            break;
        }
    }
    pthread_mutex_unlock(&reg_lock);
}

static int ensure_tmpdir(SjPlotter *p, SjErr *err)
{
    struct stat st;
    if (p->tmpdir[0] && p->owner == getpid() && stat(p->tmpdir, &st) == 0) return SJ_OK;
    const char *base = getenv("TMPDIR");
    if (!base || !*base) base = "/tmp";
    pthread_mutex_lock(&reg_lock);
    snprintf(p->tmpdir, sizeof p->tmpdir, "%s/skipjet-plot-XXXXXX", base);
    char *d = mkdtemp(p->tmpdir);
    if (d) p->owner = getpid();
    else p->tmpdir[0] = '\0';
    pthread_mutex_unlock(&reg_lock);
    if (!d)
        return sj_err(err, SJ_EIO, "plot: cannot create a temporary folder in '%.200s': %s",
                      base, strerror(errno));
    return SJ_OK;
}

/* {==== Plotter lifecycle ====} */

SjPlotter *sj_plotter_new(void)
{
    SjPlotter *p = calloc(1, sizeof *p);
    if (!p) return NULL;
    gp_init(&p->gp);
    /* A dead gnuplot must be an EPIPE, not a SIGPIPE that ends the program;
     * leave a handler the program installed alone. */
    struct sigaction sa;
    if (sigaction(SIGPIPE, NULL, &sa) == 0 && sa.sa_handler == SIG_DFL &&
        !(sa.sa_flags & SA_SIGINFO)) {
        sa.sa_handler = SIG_IGN;
        sigaction(SIGPIPE, &sa, NULL);
    }
    reg_add(p);
    return p;
}

static void free_result(SjPlotter *p)
{
    if (p->lines) {
        for (int i = 0; i < p->nlines; i++) free(p->lines[i]);
        free(p->lines);
    }
    p->lines = NULL;
    p->nlines = 0;
    free(p->path);
    p->path = NULL;
}

void sj_plotter_free(SjPlotter *p)
{
    if (!p) return;
    reg_remove(p);
    gp_free(&p->gp);
    rm_tmpdir(p);
    free_result(p);
    plot_buf_free(&p->cmds);
    free(p);
}

long sj_plotter_pid(const SjPlotter *p)
{
    return p && p->gp.pid > 0 ? (long)p->gp.pid : -1;
}

const char *sj_plotter_last_commands(const SjPlotter *p)
{
    return p && p->cmds.len ? p->cmds.s : "";
}

void sj_plotter_set_timeout(SjPlotter *p, int ms)
{
    if (p) p->gp.timeout_ms = ms > 0 ? ms : 60000;
}

int sj_plotter_check(SjPlotter *p, SjErr *err)
{
    return gp_ensure(&p->gp, err);
}

static const char *window_term(SjPlotter *p)
{
    const char *d = getenv("DISPLAY");
    if (!d || !*d) return NULL;
    if (gp_ensure(&p->gp, NULL) < 0) return NULL;
    static const char *const wins[] = {"qt", "wxt", "x11"};
    for (int i = 0; i < 3; i++)
        if (gp_has_terminal(&p->gp, wins[i])) return wins[i];
    return NULL;
}

int sj_plotter_has_window(SjPlotter *p)
{
    return window_term(p) != NULL;
}

/* Runs a batch, restarting a gnuplot that died since the last call (the
 * death of an idle process is only seen when the batch fails): a plot batch
 * is complete in itself, so it is safe to send again once. */
static int run_batch(SjPlotter *p, int retry, SjErr *err)
{
    int was_running = p->gp.pid > 0;
    int rc = gp_ensure(&p->gp, err);
    if (rc < 0) return rc;
    int died = 0;
    rc = gp_batch(&p->gp, p->cmds.s, p->cmds.len, &died, err);
    if (rc < 0 && died && retry && was_running) {
        rc = gp_ensure(&p->gp, err);
        if (rc < 0) return rc;
        rc = gp_batch(&p->gp, p->cmds.s, p->cmds.len, &died, err);
    }
    return rc;
}

/* {==== Text frames ====} */

/* Length of the escape sequence at s (ESC [ ... final, or ESC x). */
static size_t esc_len(const char *s)
{
    if (s[1] == '[') {
        size_t i = 2;
        while (s[i] && ((unsigned char)s[i] < 0x40 || (unsigned char)s[i] > 0x7e)) i++;
        return s[i] ? i + 1 : i;
    }
    return s[1] ? 2 : 1;
}

/* One text line of exactly w cells: control bytes become spaces, escape
 * sequences are kept only with colour, UTF-8 sequences count one cell. */
static char *fit_line(const char *s, size_t n, int w, int color)
{
    PlotBuf b = {0};
    plot_buf_reset(&b);
    int cells = 0, had_esc = 0;
    size_t i = 0;
    while (i < n && cells < w) {
        unsigned char c = (unsigned char)s[i];
        if (c == 0x1b) {
            size_t k = esc_len(s + i);
            if (i + k > n) k = n - i;
            if (color && k > 2 && s[i + 1] == '[' && s[i + k - 1] == 'm') {
                plot_buf_add(&b, s + i, k);
                had_esc = 1;
            }
            i += k;
        } else if (c < 0x20 || c == 0x7f) {
            if (c != '\f' && c != '\r') {
                plot_buf_add(&b, " ", 1);
                cells++;
            }
            i++;
        } else if (c >= 0x80) {
            size_t k = 1;
            while (i + k < n && ((unsigned char)s[i + k] & 0xc0) == 0x80) k++;
            plot_buf_add(&b, s + i, k);
            cells++;
            i += k;
        } else {
            plot_buf_add(&b, s + i, 1);
            cells++;
            i++;
        }
    }
    /* Keep trailing colour resets so the line ends in the default colour. */
    while (color && i < n && s[i] == 0x1b) {
        size_t k = esc_len(s + i);
        if (i + k > n) k = n - i;
        if (k > 2 && s[i + 1] == '[' && s[i + k - 1] == 'm') plot_buf_add(&b, s + i, k);
        i += k;
    }
    for (; cells < w; cells++) plot_buf_add(&b, " ", 1);
    if (had_esc) plot_buf_add(&b, "\033[0m", 4);
    if (b.oom) {
        plot_buf_free(&b);
        return NULL;
    }
    return b.s;
}

/* Cuts the last page (gnuplot's dumb terminal starts each with a form feed)
 * out of stdout into exactly h lines of w cells. */
static int take_text(SjPlotter *p, int w, int h, int color, SjErr *err)
{
    const char *s = p->gp.out.len ? p->gp.out.s : "";
    const char *ff = strrchr(s, '\f');
    if (ff) s = ff + 1;
    p->lines = calloc((size_t)h + 1, sizeof *p->lines);
    if (!p->lines) return sj_err(err, SJ_ENOMEM, "plot: out of memory");
    p->nlines = h;
    for (int i = 0; i < h; i++) {
        size_t n = strcspn(s, "\n");
        p->lines[i] = fit_line(s, n, w, color);
        if (!p->lines[i]) return sj_err(err, SJ_ENOMEM, "plot: out of memory");
        s += n;
        if (*s == '\n') s++;
    }
    return SJ_OK;
}

/* {==== Building a plot ====} */

typedef struct Axis {
    char name[64];
    double scale;
    const char *label; /* NULL: from the column table */
} Axis;

typedef struct Panel {
    Axis x, y;
} Panel;

static const SjPlotColumn *find_col(const SjPlotSeries *s, const char *name)
{
    for (int i = 0; i < s->ncols; i++)
        if (s->cols[i].name && strcmp(s->cols[i].name, name) == 0) return &s->cols[i];
    return NULL;
}

static void trim_copy(char *dst, size_t cap, const char *s, size_t n)
{
    while (n && (*s == ' ' || *s == '\t')) {
        s++;
        n--;
    }
    while (n && (s[n - 1] == ' ' || s[n - 1] == '\t')) n--;
    if (n >= cap) n = cap - 1;
    memcpy(dst, s, n);
    dst[n] = '\0';
}

static void list_columns(const SjPlotSeries *s, int ns, char *dst, size_t cap)
{
    dst[0] = '\0';
    size_t len = 0;
    for (int i = 0; i < ns && i < 1; i++)
        for (int c = 0; c < s[i].ncols && len + 2 < cap; c++)
            len += (size_t)snprintf(dst + len, cap - len, "%s%s", c ? ", " : "",
                                    s[i].cols[c].name ? s[i].cols[c].name : "?");
}

static int parse_axis(Axis *a, const char *name, const SjPlotSeries *s, int ns, int ascii)
{
    snprintf(a->name, sizeof a->name, "%s", name);
    const char *lu, *la;
    if (!sj_plot_column_info(name, &a->scale, &lu, &la)) lu = la = a->name;
    /* an unknown column is labelled by its name: the axis's own copy, since
     * `name` may be a caller's temporary */
    a->label = ascii ? la : lu;
    int found = 0;
    for (int i = 0; i < ns; i++) {
        const SjPlotColumn *c = find_col(&s[i], name);
        if (!c) continue;
        if (!found) {
            if (c->scale != 0) a->scale = c->scale;
            if (c->label) a->label = c->label;
        }
        found = 1;
    }
    return found;
}

static int parse_panels(const SjPlotSpec *sp, const SjPlotSeries *s, int ns, int ascii,
                        Panel *pan, int *npan, SjErr *err)
{
    static const char *const def[] = {"L:H"};
    const char *const *names = sp->npanels > 0 ? sp->panels : def;
    int n = sp->npanels > 0 ? sp->npanels : 1;
    if (n > 16) return sj_err(err, SJ_EINVAL, "plot.panels: at most 16 panels (got %d)", n);
    for (int i = 0; i < n; i++) {
        const char *name = names[i] ? names[i] : "";
        const char *colon = strchr(name, ':');
        if (!colon || strchr(colon + 1, ':'))
            return sj_err(err, SJ_EINVAL,
                          "plot.panels[%d]: must be \"x:y\", two column names (got '%.60s')",
                          i + 1, name);
        char xn[64], yn[64];
        trim_copy(xn, sizeof xn, name, (size_t)(colon - name));
        trim_copy(yn, sizeof yn, colon + 1, strlen(colon + 1));
        if (!xn[0] || !yn[0])
            return sj_err(err, SJ_EINVAL,
                          "plot.panels[%d]: must be \"x:y\", two column names (got '%.60s')",
                          i + 1, name);
        char known[160];
        int okx = parse_axis(&pan[i].x, xn, s, ns, ascii);
        int oky = parse_axis(&pan[i].y, yn, s, ns, ascii);
        if (!okx || !oky) {
            list_columns(s, ns, known, sizeof known);
            return sj_err(err, SJ_EINVAL,
                          "plot.panels[%d]: no series has a column '%.40s' (columns: %s)", i + 1,
                          okx ? yn : xn, known);
        }
    }
    *npan = n;
    return SJ_OK;
}

/* Series colours (Okabe-Ito, readable for colour-blind readers). */
static const char *const palette[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                      "#E69F00", "#56B4E9", "#000000", "#F0E442"};
#define ENGINE_COLOR "#E69F00"
#define REF_COLOR "#555555"

static int write_doubles(const char *path, const double *v, size_t n, SjErr *err)
{
    FILE *f = fopen(path, "wb");
    if (!f) return sj_err(err, SJ_EIO, "plot: cannot write '%.200s': %s", path, strerror(errno));
    size_t w = n ? fwrite(v, sizeof *v, n, f) : 0;
    int bad = w != n || ferror(f);
    if (fclose(f) != 0) bad = 1;
    if (bad) return sj_err(err, SJ_EIO, "plot: cannot write '%.200s': %s", path, strerror(errno));
    return SJ_OK;
}

/* Writes the (x, y) pairs of one series on one panel in display units,
 * decimated to max_points when max_points > 0. Returns the number of pairs
 * written, or a negative code. */
static long write_xy(const char *path, const SjPlotColumn *cx, const SjPlotColumn *cy,
                     double sx, double sy, size_t n, long max_points, SjErr *err)
{
    size_t keep = n;
    size_t *idx = NULL;
    if (max_points > 0 && n > (size_t)max_points) {
        idx = malloc((size_t)max_points * sizeof *idx);
        if (!idx) return sj_err(err, SJ_ENOMEM, "plot: out of memory");
        keep = sj_plot_decimate(cx->v, cy->v, n, (size_t)max_points, idx);
    }
    double *buf = malloc((keep ? keep : 1) * 2 * sizeof *buf);
    if (!buf) {
        free(idx);
        return sj_err(err, SJ_ENOMEM, "plot: out of memory");
    }
    for (size_t i = 0; i < keep; i++) {
        size_t r = idx ? idx[i] : i;
        buf[2 * i] = cx->v[r] * sx;
        buf[2 * i + 1] = cy->v[r] * sy;
    }
    int rc = write_doubles(path, buf, keep * 2, err);
    free(buf);
    free(idx);
    return rc < 0 ? rc : (long)keep;
}

/* Writes the engine-on intervals of a series as a step curve between lo and hi
 * over x (which must not decrease); returns the number of intervals (0: no
 * file), or a negative code. */
static long write_engine(const char *path, const SjPlotColumn *cx, const SjPlotColumn *ce,
                         double sx, size_t n, double lo, double hi, SjErr *err)
{
    if (n < 2) return 0;
    double prev = -INFINITY;
    size_t on = 0;
    for (size_t i = 0; i < n; i++) {
        double x = cx->v[i];
        if (isnan(x)) continue;
        if (x < prev) return 0; /* x goes back: no intervals on this panel */
        prev = x;
        if (ce->v[i] != 0 && !isnan(ce->v[i])) on++;
    }
    if (!on) return 0;
    PlotBuf b = {0};
    long nint = 0;
    double x0 = cx->v[0] * sx, xl = cx->v[n - 1] * sx;
    double pt[2];
#define PT(X, Y) (pt[0] = (X), pt[1] = (Y), plot_buf_add(&b, (const char *)pt, sizeof pt))
    PT(x0, lo);
    size_t i = 0;
    while (i < n) {
        if (!(ce->v[i] != 0 && !isnan(ce->v[i]))) {
            i++;
            continue;
        }
        size_t a = i;
        while (i < n && ce->v[i] != 0 && !isnan(ce->v[i])) i++;
        double xa = cx->v[a] * sx;
        double xb = cx->v[i < n ? i : n - 1] * sx;
        if (a > 0) xa = cx->v[a - 1] * sx; /* it switched on after the row before */
        PT(xa, lo);
        PT(xa, hi);
        PT(xb, hi);
        PT(xb, lo);
        nint++;
    }
    PT(xl, lo);
#undef PT
    if (b.oom) {
        plot_buf_free(&b);
        return sj_err(err, SJ_ENOMEM, "plot: out of memory");
    }
    FILE *f = fopen(path, "wb");
    int bad = !f;
    if (f) {
        if (fwrite(b.s, 1, b.len, f) != b.len) bad = 1;
        if (fclose(f) != 0) bad = 1;
    }
    plot_buf_free(&b);
    if (bad) return sj_err(err, SJ_EIO, "plot: cannot write '%.200s': %s", path, strerror(errno));
    return nint;
}

typedef struct Target {
    SjPlotTerm term;
    const char *win;    /* window terminal name */
    int w, h;           /* pixels or characters */
    double fs;          /* font size, points */
    const char *font;
    char tmp[1100];     /* temporary file name for file terminals */
} Target;

static SjPlotTerm term_from_ext(const char *path)
{
    const char *dot = strrchr(path, '.');
    const char *slash = strrchr(path, '/');
    if (!dot || (slash && dot < slash)) return SJ_PLOT_AUTO;
    if (strcasecmp(dot, ".png") == 0) return SJ_PLOT_PNG;
    if (strcasecmp(dot, ".svg") == 0) return SJ_PLOT_SVG;
    if (strcasecmp(dot, ".pdf") == 0) return SJ_PLOT_PDF;
    return SJ_PLOT_AUTO;
}

static int is_file_term(SjPlotTerm t)
{
    return t == SJ_PLOT_PNG || t == SJ_PLOT_SVG || t == SJ_PLOT_PDF;
}

static int choose_target(SjPlotter *p, const SjPlotSpec *sp, Target *tg, SjErr *err)
{
    memset(tg, 0, sizeof *tg);
    tg->term = sp->term;
    if (tg->term == SJ_PLOT_AUTO && sp->path) {
        tg->term = term_from_ext(sp->path);
        if (tg->term == SJ_PLOT_AUTO)
            return sj_err(err, SJ_EINVAL,
                          "plot.path: cannot tell the format of '%.120s' from its extension "
                          "(use .png, .svg or .pdf, or choose the terminal)", sp->path);
    }
    if (is_file_term(tg->term) && (!sp->path || !*sp->path))
        return sj_err(err, SJ_EINVAL, "plot.path: a file name is needed for %s output",
                      tg->term == SJ_PLOT_PNG ? "PNG" : tg->term == SJ_PLOT_SVG ? "SVG" : "PDF");
    if (tg->term < SJ_PLOT_AUTO || tg->term > SJ_PLOT_WINDOW)
        return sj_err(err, SJ_EINVAL, "plot.term: unknown terminal %d", (int)tg->term);
    if (tg->term == SJ_PLOT_AUTO || tg->term == SJ_PLOT_WINDOW) {
        tg->win = window_term(p);
        tg->term = tg->win ? SJ_PLOT_WINDOW : SJ_PLOT_TEXT;
    }
    if (tg->term == SJ_PLOT_TEXT) {
        tg->w = sp->width > 0 ? sp->width : 80;
        tg->h = sp->height > 0 ? sp->height : 24;
        if (tg->w < 10 || tg->w > 4000)
            return sj_err(err, SJ_EINVAL, "plot.text.w: must be 10 to 4000 characters (got %d)",
                          tg->w);
        if (tg->h < 4 || tg->h > 2000)
            return sj_err(err, SJ_EINVAL, "plot.text.h: must be 4 to 2000 lines (got %d)", tg->h);
    } else {
        int dw = tg->term == SJ_PLOT_WINDOW ? 960 : 1200;
        int dh = tg->term == SJ_PLOT_WINDOW ? 640 : 800;
        tg->w = sp->width > 0 ? sp->width : dw;
        tg->h = sp->height > 0 ? sp->height : dh;
        if (tg->w < 50 || tg->w > 20000 || tg->h < 50 || tg->h > 20000)
            return sj_err(err, SJ_EINVAL,
                          "plot.size: width and height must be 50 to 20000 pixels (got %d x %d)",
                          tg->w, tg->h);
        /* 14 pt at 1200 x 800, growing with the square root of the area. */
        tg->fs = sp->font_size > 0 ? sp->font_size
                                   : 14.0 * sqrt((double)tg->w * tg->h / (1200.0 * 800.0));
        if (sp->font_size <= 0 && tg->fs < 8) tg->fs = 8;
        tg->font = sp->font && *sp->font ? sp->font : DEFAULT_FONT;
    }
    if (sp->width < 0 || sp->height < 0)
        return sj_err(err, SJ_EINVAL, "plot.size: must be positive (got %d x %d)", sp->width,
                      sp->height);
    return SJ_OK;
}

/* Creates the temporary output file next to the target, so that the final
 * rename stays on one file system; fails cleanly when the folder is missing
 * or read-only. */
static int make_tmp_output(const char *path, Target *tg, SjErr *err)
{
    const char *slash = strrchr(path, '/');
    const char *base = slash ? slash + 1 : path;
    if (!*base) return sj_err(err, SJ_EINVAL, "plot.path: '%.200s' is not a file name", path);
    int dirlen = slash ? (int)(slash - path) + 1 : 0;
    static unsigned counter; /* shared by the plotters of all threads */
    for (int attempt = 0; attempt < 100; attempt++) {
        unsigned r = (unsigned)getpid() * 2654435761u ^ (unsigned)time(NULL) ^
                     (__atomic_add_fetch(&counter, 1, __ATOMIC_RELAXED) * 40503u);
        snprintf(tg->tmp, sizeof tg->tmp, "%.*s.%.180s.sjtmp%06x", dirlen, path, base,
                 r & 0xffffff);
        int fd = open(tg->tmp, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0) {
            close(fd);
            return SJ_OK;
        }
        if (errno != EEXIST) {
            int e = errno;
            tg->tmp[0] = '\0';
            return sj_err(err, SJ_EIO, "plot: cannot write '%.200s': %s", path, strerror(e));
        }
    }
    tg->tmp[0] = '\0';
    return sj_err(err, SJ_EIO, "plot: cannot create a temporary file next to '%.200s'", path);
}

static void emit_term(PlotBuf *b, const Target *tg, const SjPlotSpec *sp)
{
    switch (tg->term) {
    case SJ_PLOT_TEXT: {
        static const char *const modes[] = {"mono", "ansi", "ansi256", "ansirgb"};
        int c = sp->color >= SJ_PLOT_MONO && sp->color <= SJ_PLOT_ANSIRGB ? (int)sp->color : 0;
        plot_buf_printf(b, "set term dumb size %d,%d %s feed noenhanced\nset output\n", tg->w,
                        tg->h, modes[c]);
        break;
    }
    case SJ_PLOT_PNG:
        plot_buf_printf(b, "set term pngcairo size %d,%d noenhanced color linewidth 1 font ",
                        tg->w, tg->h);
        break;
    case SJ_PLOT_SVG:
        plot_buf_printf(b, "set term svg size %d,%d noenhanced linewidth 1 background "
                           "rgb 'white' font ", tg->w, tg->h);
        break;
    case SJ_PLOT_PDF:
        /* 150 px per inch; font and lines scaled so the page looks like the
         * PNG of the same size (pdfcairo's own defaults halve both). */
        plot_buf_printf(b, "set term pdfcairo size %.3fin,%.3fin noenhanced color fontscale 1 "
                           "linewidth %.3f font ", tg->w / 150.0, tg->h / 150.0, 72.0 / 150.0 * 2);
        break;
    case SJ_PLOT_WINDOW:
        if (strcmp(tg->win, "x11") == 0)
            plot_buf_printf(b, "set term x11 0 noraise persist noenhanced size %d,%d", tg->w, tg->h);
        else
            plot_buf_printf(b, "set term %s 0 noraise persist noenhanced size %d,%d font ",
                            tg->win, tg->w, tg->h);
        break;
    default: break;
    }
    if (is_file_term(tg->term) || (tg->term == SJ_PLOT_WINDOW && strcmp(tg->win, "x11") != 0)) {
        char f[200];
        double fs = tg->term == SJ_PLOT_PDF ? tg->fs * 72.0 / 150.0 : tg->fs;
        snprintf(f, sizeof f, "%s,%.1f", tg->font, fs);
        plot_buf_quote(b, f);
    }
    if (tg->term != SJ_PLOT_TEXT) plot_buf_puts(b, "\n");
    if (is_file_term(tg->term)) {
        plot_buf_puts(b, "set output ");
        plot_buf_quote(b, tg->tmp);
        plot_buf_puts(b, "\n");
    }
}

/* Per-series line style. */
static void emit_style(PlotBuf *b, SjPlotStyle st, int i, int text)
{
    const char *col = palette[i % (int)(sizeof palette / sizeof palette[0])];
    const char *with = st == SJ_PLOT_POINTS ? "points" : st == SJ_PLOT_LINESPOINTS ? "linespoints"
                                                                                  : "lines";
    plot_buf_printf(b, " with %s lc rgb '%s'", with, col);
    if (!text) plot_buf_printf(b, " lw %s", st == SJ_PLOT_POINTS ? "1" : "2");
    if (st != SJ_PLOT_LINES) plot_buf_printf(b, " pt %d ps %s", 7 + 2 * (i % 3), text ? "1" : "1.5");
}

typedef struct Build {
    SjPlotter *p;
    const SjPlotSeries *s;
    int ns;
    const SjPlotSpec *sp;
    const Target *tg;
    Panel pan[16];
    int npan;
    long max_points;
    SjPlotStyle style;
    int key_top;        /* graphic multi-panel: legend in the top margin */
    double pw, ph;      /* plot area of one panel, in character cells */
    double key_y;       /* its centre, screen coordinates */
} Build;

static int label_of(const SjPlotSeries *s) { return s->label && s->label[0]; }

#define BAR_H 0.035 /* engine bars of several series, fraction of the panel */

static void add_clause(PlotBuf *cl, int *nclause)
{
    plot_buf_puts(cl, (*nclause)++ ? ", \\\n  " : "plot ");
}

/* The data range of panel k in display units, over every series and the
 * horizontal/vertical reference lines; NaN when there is no data. */
static void data_range(const Build *B, int k, double *xlo, double *xhi, double *ylo, double *yhi)
{
    const Panel *pa = &B->pan[k];
    *xlo = *ylo = INFINITY;
    *xhi = *yhi = -INFINITY;
    for (int i = 0; i < B->ns; i++) {
        const SjPlotSeries *s = &B->s[i];
        const SjPlotColumn *cx = find_col(s, pa->x.name), *cy = find_col(s, pa->y.name);
        if (!cx || !cy || !cx->v || !cy->v) continue;
        double sx = cx->scale ? cx->scale : pa->x.scale, sy = cy->scale ? cy->scale : pa->y.scale;
        for (size_t r = 0; r < s->n; r++) {
            double x = cx->v[r] * sx, y = cy->v[r] * sy;
            if (!isfinite(x) || !isfinite(y)) continue;
            if (x < *xlo) *xlo = x;
            if (x > *xhi) *xhi = x;
            if (y < *ylo) *ylo = y;
            if (y > *yhi) *yhi = y;
        }
    }
    for (int r = 0; r < B->sp->nrefs; r++) {
        const SjPlotRef *rf = &B->sp->refs[r];
        if (!rf->column || !isfinite(rf->value)) continue;
        if (strcmp(rf->column, pa->y.name) == 0) {
            double y = rf->value * pa->y.scale;
            if (y < *ylo) *ylo = y;
            if (y > *yhi) *yhi = y;
        }
    }
    if (!(*xlo <= *xhi)) *xlo = *xhi = NAN;
    if (!(*ylo <= *yhi)) *ylo = *yhi = NAN;
}

/* A 1-2-5 step giving about `count` intervals over `range`; 0 when there
 * is no range (gnuplot then chooses). */
static double tic_step(double range, double count)
{
    if (!(range > 0) || !isfinite(range)) return 0;
    if (count < 2) count = 2;
    double raw = range / count;
    double mag = pow(10, floor(log10(raw)));
    double f = raw / mag;
    double step = f <= 1.4 ? 1 : f <= 3 ? 2 : f <= 7 ? 5 : 10;
    return step * mag;
}

/* The widest y tic label of panel k in characters, as "%g" prints the
 * multiples of the tic step that emit_panel will choose. */
static int ytic_chars(const Build *B, int k)
{
    double xlo, xhi, ylo, yhi;
    data_range(B, k, &xlo, &xhi, &ylo, &yhi);
    if (isnan(ylo)) return 3;
    double range = yhi - ylo;
    if (!(range > 0)) range = fabs(yhi) > 0 ? fabs(yhi) * 0.02 : 1; /* gnuplot widens it */
    double step = tic_step(range * 1.2, B->ph / 3.0);
    if (!(step > 0)) return 3;
    double lo = floor(ylo / step) * step, hi = ceil((yhi + 0.2 * range) / step) * step;
    int w = 1;
    char buf[64];
    for (int i = 0; i < 200 && lo + i * step <= hi + 0.5 * step; i++) {
        double v = lo + i * step;
        if (fabs(v) < 1e-9 * step) v = 0;
        int n = snprintf(buf, sizeof buf, "%g", v);
        if (n > w) w = n;
    }
    return w;
}

/* Emits one panel: data files, axes, reference lines, the plot command.
 * full_key: the legend lists the series and the engine shading (first
 * panel); otherwise only this panel's reference lines. */
static int emit_panel(Build *B, int k, int full_key, int show_xlabel, SjErr *err)
{
    PlotBuf *b = &B->p->cmds;
    const Panel *pa = &B->pan[k];
    int text = B->tg->term == SJ_PLOT_TEXT;
    int want_key = !B->sp->no_key;
    char path[1100];

    plot_buf_puts(b, "unset arrow\nunset label\nunset object\nset xlabel ");
    plot_buf_quote(b, show_xlabel ? pa->x.label : "");
    plot_buf_puts(b, " noenhanced\n");
    if (text) {
        /* dumb cannot rotate text: the y label goes inside the top left
         * corner, in the head room kept free below. */
        plot_buf_puts(b, "unset ylabel\nset label 1 ");
        plot_buf_quote(b, pa->y.label);
        plot_buf_puts(b, " at graph 0, graph 1 left offset 1, -1 front noenhanced\n");
    } else {
        plot_buf_puts(b, "set ylabel ");
        plot_buf_quote(b, pa->y.label);
        plot_buf_puts(b, " noenhanced\n");
    }
    plot_buf_puts(b, show_xlabel ? "set format x '% h'\n" : "set format x ''\n");

    PlotBuf cl = {0};   /* the plot clauses */
    PlotBuf ekey = {0}; /* the engine's legend entry, after the series */
    int nclause = 0, any_data = 0, nkey = 0;
    double bottom_room = 0;
    /* Engine shading first, so that the curves are drawn over it. One
     * series: translucent bands over the whole height, as in the paper's
     * Fig. 8 (in text, an X band along the bottom). Several: a bar per
     * series along the bottom, in the series' colour. */
    if (!B->sp->no_engine) {
        int nengine = 0, bars = !text && B->ns > 1;
        for (int i = 0; i < B->ns; i++) {
            const SjPlotSeries *s = &B->s[i];
            const SjPlotColumn *cx = find_col(s, pa->x.name), *ce = find_col(s, "engine");
            if (!cx || !ce || !cx->v || !ce->v || !find_col(s, pa->y.name) || !s->n) continue;
            if (text && nengine > 0) break; /* one band in the text terminal */
            double lo = bars ? nengine * BAR_H * 1.25 : 0;
            double hi = bars ? lo + BAR_H : text ? 0.06 : 1.0;
            snprintf(path, sizeof path, "%s/e%d_%d.bin", B->p->tmpdir, i, k);
            long ni = write_engine(path, cx, ce, pa->x.scale, s->n, lo, hi, err);
            if (ni < 0) {
                plot_buf_free(&cl);
                plot_buf_free(&ekey);
                return (int)ni;
            }
            if (ni == 0) continue;
            const char *col = B->ns == 1 ? ENGINE_COLOR
                                         : palette[i % (int)(sizeof palette / sizeof palette[0])];
            add_clause(&cl, &nclause);
            plot_buf_quote(&cl, path);
            plot_buf_printf(&cl, " binary format='%%2double' using 1:2 axes x1y2 with "
                                 "filledcurves y2=%g fs %s noborder lc rgb '%s'",
                            lo, text ? "solid 1" : bars ? "solid 0.85" : "transparent solid 0.22",
                            col);
            plot_buf_puts(&cl, " notitle");
            nengine++;
        }
        if (nengine) plot_buf_puts(b, "set y2range [0:1]\nunset y2tics\n");
        if (bars && nengine) bottom_room = nengine * BAR_H * 1.25 + 0.01;
        /* The legend entry comes after the series' (keyentry), while the
         * shading itself is drawn first. */
        if (nengine && full_key && want_key) {
            if (bars)
                plot_buf_printf(&ekey, ", \\\n  keyentry with filledcurves fs solid 0.85 "
                                       "noborder lc rgb '#808080' title 'engine on (bars)'");
            else if (text) /* dumb draws no sample for a fill: name the mark */
                plot_buf_printf(&ekey, ", \\\n  keyentry with points pt 0 lc rgb '%s' "
                                       "title 'engine on: X'", ENGINE_COLOR);
            else
                plot_buf_printf(&ekey, ", \\\n  keyentry with filledcurves fs transparent "
                                       "solid 0.22 noborder lc rgb '%s' title 'engine on'",
                                B->ns == 1 ? ENGINE_COLOR : palette[0]);
            nkey++;
        }
    }
    for (int i = 0; i < B->ns; i++) {
        const SjPlotSeries *s = &B->s[i];
        const SjPlotColumn *cx = find_col(s, pa->x.name), *cy = find_col(s, pa->y.name);
        if (!cx || !cy || !s->n) continue;
        if (!cx->v || !cy->v) {
            plot_buf_free(&cl);
            plot_buf_free(&ekey);
            return sj_err(err, SJ_EINVAL, "plot: column '%s' of series %d has no data",
                          cx->v ? cy->name : cx->name, i + 1);
        }
        snprintf(path, sizeof path, "%s/d%d_%d.bin", B->p->tmpdir, i, k);
        long nw = write_xy(path, cx, cy, cx->scale ? cx->scale : pa->x.scale,
                           cy->scale ? cy->scale : pa->y.scale, s->n, B->max_points, err);
        if (nw < 0) {
            plot_buf_free(&cl);
            plot_buf_free(&ekey);
            return (int)nw;
        }
        any_data = 1;
        add_clause(&cl, &nclause);
        plot_buf_quote(&cl, path);
        plot_buf_puts(&cl, " binary format='%2double' using 1:2");
        emit_style(&cl, B->style, i, text);
        if (full_key && want_key && label_of(s)) {
            plot_buf_puts(&cl, " title ");
            plot_buf_quote(&cl, s->label);
            plot_buf_puts(&cl, " noenhanced");
            nkey++;
        } else {
            plot_buf_puts(&cl, " notitle");
        }
    }
    if (ekey.len && nclause) plot_buf_add(&cl, ekey.s, ekey.len);
    plot_buf_free(&ekey);
    /* Reference lines: horizontal ones as constant functions (autoscale
     * keeps them in view), vertical ones as arrows with a legend entry. */
    int nref_key = 0;
    for (int r = 0; r < B->sp->nrefs; r++) {
        const SjPlotRef *rf = &B->sp->refs[r];
        if (!rf->column || !isfinite(rf->value)) continue;
        int hor = strcmp(rf->column, pa->y.name) == 0;
        int ver = strcmp(rf->column, pa->x.name) == 0;
        if (!hor && !ver) continue;
        add_clause(&cl, &nclause);
        if (hor) {
            plot_buf_num(&cl, rf->value * pa->y.scale);
        } else {
            plot_buf_puts(b, "set arrow from first ");
            plot_buf_num(b, rf->value * pa->x.scale);
            plot_buf_puts(b, ", graph 0 to first ");
            plot_buf_num(b, rf->value * pa->x.scale);
            plot_buf_printf(b, ", graph 1 nohead dt 2 lw 1.5 lc rgb '%s' front\n", REF_COLOR);
            plot_buf_puts(&cl, "NaN");
        }
        plot_buf_printf(&cl, " with lines dt 2 lw %s lc rgb '%s'", text ? "1" : "1.5", REF_COLOR);
        if (want_key && rf->label && rf->label[0]) {
            plot_buf_puts(&cl, " title ");
            plot_buf_quote(&cl, rf->label);
            plot_buf_puts(&cl, " noenhanced");
            nref_key++;
        } else {
            plot_buf_puts(&cl, " notitle");
        }
    }
    if (!any_data) {
        plot_buf_free(&cl);
        plot_buf_puts(b, "unset key\nset label 'no data' at graph 0.5, graph 0.5 center\n"
                         "plot [0:1] [0:1] NaN notitle\n");
        return SJ_OK;
    }
    nkey += nref_key;
    /* Where the legend goes: text, inside top right on one line; several
     * graphic panels, the first panel's legend in the top margin (the
     * others list their reference lines inside); one panel, inside top
     * right, with head room above the data so it covers no curve. */
    int top = B->key_top && full_key;
    if (nkey == 0) {
        plot_buf_puts(b, "unset key\n");
    } else if (text) {
        plot_buf_puts(b, "set key inside top right horizontal noenhanced\n");
    } else if (top) {
        plot_buf_printf(b, "set key at screen 0.5, screen %.4f center center horizontal "
                           "maxrows 2 samplen 2.5 width 2 noenhanced\n", B->key_y);
    } else {
        plot_buf_puts(b, "set key inside top right opaque box lc rgb '#bbbbbb' samplen 2.5 "
                         "spacing 1.1 noenhanced\n");
    }
    double head = text ? 0.15 : nkey && !top ? 0.06 + 0.06 * nkey : 0.0;
    /* Tables: the end points are markers, keep them off the axes. */
    double side = B->style != SJ_PLOT_LINES && !text ? 0.03 : 0.0;
    plot_buf_printf(b, "set offsets graph %.2f, graph %.2f, graph %.3f, graph %.3f\n", side, side,
                    head, bottom_room);
    /* Tic steps for the size of the panel: gnuplot picks them from the
     * range alone, which crowds small panels with labels. */
    double xlo, xhi, ylo, yhi;
    data_range(B, k, &xlo, &xhi, &ylo, &yhi);
    double ystep = tic_step((yhi - ylo) * (1 + head + bottom_room), B->ph / 3.0);
    double xstep = tic_step((xhi - xlo) * (1 + 2 * side), B->pw / (text ? 9.0 : 12.0));
    /* A value that is zero but for rounding (H = -5e-8 m at impact) would
     * make gnuplot extend the axis by a whole tic: start the axis at 0. */
    int ysnap = ylo < 0 && -ylo < 1e-6 * (yhi - ylo);
    plot_buf_puts(b, ysnap ? "set yrange [0:*]\n" : "set yrange [*:*]\n");
    if (ystep > 0) plot_buf_printf(b, "set ytics %.10g\n", ystep);
    else plot_buf_puts(b, "set ytics autofreq\n");
    if (xstep > 0) plot_buf_printf(b, "set xtics %.10g\n", xstep);
    else plot_buf_puts(b, "set xtics autofreq\n");
    if (cl.oom) {
        plot_buf_free(&cl);
        return sj_err(err, SJ_ENOMEM, "plot: out of memory");
    }
    plot_buf_add(b, cl.s, cl.len);
    plot_buf_puts(b, "\n");
    plot_buf_free(&cl);
    return SJ_OK;
}

static int build(Build *B, SjErr *err)
{
    PlotBuf *b = &B->p->cmds;
    const Target *tg = B->tg;
    const SjPlotSpec *sp = B->sp;
    int text = tg->term == SJ_PLOT_TEXT;

    /* Leave whatever state a failed or raw batch left: a half-done
     * multiplot, an open output file, odd settings. */
    plot_buf_puts(b, "unset multiplot\nset output\nreset\nset encoding utf8\n");
    emit_term(b, tg, sp);
    plot_buf_puts(b, "set autoscale xfix\nset key noautotitle\n");
    if (text) {
        plot_buf_puts(b, "set tics nomirror\n");
    } else {
        plot_buf_puts(b, "set tics out nomirror\nset border 3 lw 1.2\n"
                         "set grid lc rgb '#e0e0e0' lw 1 dt 1\n");
    }

    int n = B->npan;
    int cols = sp->layout_cols > 0 ? sp->layout_cols : n <= 3 ? 1 : 2;
    if (cols > n) cols = n;
    int rows = (n + cols - 1) / cols;
    /* One column of panels over the same x: share the x axis (labels only
     * under the last panel), as in the paper's Fig. 8. */
    int shared = cols == 1 && n > 1;
    for (int k = 1; k < n && shared; k++)
        if (strcmp(B->pan[k].x.name, B->pan[0].x.name) != 0) shared = 0;
    int has_title = sp->title && sp->title[0];
    char title_font[32] = "";
    if (!text) snprintf(title_font, sizeof title_font, ",%.1f", tg->fs * 1.2);

    if (n == 1) {
        if (has_title) {
            plot_buf_puts(b, "set title ");
            plot_buf_quote(b, sp->title);
            if (!text) {
                plot_buf_puts(b, " font ");
                plot_buf_quote(b, title_font);
            }
            plot_buf_puts(b, " noenhanced\n");
        }
        if (!text) plot_buf_puts(b, "set rmargin 4\n"); /* room for the last x tic label */
        /* the plot area in character cells, roughly */
        if (text) {
            B->pw = tg->w - 14;
            B->ph = tg->h - 4 - (has_title ? 1 : 0);
        } else {
            B->pw = tg->w / (0.62 * tg->fs) - 16;
            B->ph = tg->h / (1.55 * tg->fs) - 4.5 - (has_title ? 1.5 : 0);
        }
        return emit_panel(B, 0, 1, 1, err);
    }

    /* Fixed page margins so that the panels' axes line up: in character
     * cells for text, estimated from the font size otherwise. */
    double chx, chy; /* one character, as a fraction of the page */
    if (text) {
        chx = 1.0 / tg->w;
        chy = 1.0 / tg->h;
    } else {
        chx = 0.62 * tg->fs / tg->w;
        chy = 1.55 * tg->fs / tg->h;
    }
    /* Will the first panel have legend entries? Then they go on one line
     * in the top margin, under the title. */
    int entries = 0, engine = 0;
    for (int i = 0; i < B->ns; i++) {
        if (label_of(&B->s[i])) entries++;
        if (!sp->no_engine && find_col(&B->s[i], "engine")) engine = 1;
    }
    entries += engine;
    for (int r = 0; r < sp->nrefs; r++)
        if (sp->refs[r].column && sp->refs[r].label && sp->refs[r].label[0] &&
            (strcmp(sp->refs[r].column, B->pan[0].x.name) == 0 ||
             strcmp(sp->refs[r].column, B->pan[0].y.name) == 0))
            entries++;
    if (sp->no_key) entries = 0;
    /* gnuplot packs a horizontal legend into as many columns as fit; keep
     * room for two rows when there are more than two entries. */
    int key_rows = entries == 0 ? 0 : entries <= 2 ? 1 : 2;
    double rm = 1.0 - (text ? 3 : 4) * chx;
    double bm = (text ? 3 : 3.6) * chy;
    double tm = 1.0 - (has_title ? (text ? 2 : 2.4) : (text ? 1 : 0.8)) * chy;
    if (!text && key_rows) {
        B->key_top = 1;
        B->key_y = tm - 0.6 * chy * key_rows;
        tm -= (0.5 + 1.1 * key_rows) * chy;
    }
    double vs = shared ? (text ? 1.4 : 1.5) * chy : (text ? 2 : 3.8) * chy;
    B->ph = ((tm - bm) - (rows - 1) * vs) / rows / chy;
    /* The left margin holds the widest tic labels and the y label; gnuplot
     * places the label from its own (generous) estimate of their width, so
     * too small a margin pushes the label off the page. */
    int tw = 3;
    for (int k = 0; k < n; k++) {
        int w = ytic_chars(B, k);
        if (w > tw) tw = w;
    }
    double lm = text ? (tw + 3 > 10 ? tw + 3 : 10) * chx : (tw * 1.4 + 8.5) * chx;
    double hs = text ? (tw + 5 > 12 ? tw + 5 : 12) * chx : (tw * 1.4 + 11) * chx;
    B->pw = ((rm - lm) - (cols - 1) * hs) / cols / chx;
    plot_buf_printf(b, "set multiplot layout %d,%d rowsfirst margins %.4f,%.4f,%.4f,%.4f "
                       "spacing %.4f,%.4f",
                    rows, cols, lm, rm, bm, tm, hs, vs);
    if (has_title) {
        plot_buf_puts(b, " title ");
        plot_buf_quote(b, sp->title);
        if (!text) {
            plot_buf_puts(b, " font ");
            plot_buf_quote(b, title_font);
        }
        plot_buf_puts(b, " noenhanced");
    }
    plot_buf_puts(b, "\n");
    for (int k = 0; k < n; k++) {
        int last_row = k / cols == rows - 1 || k + cols >= n;
        int rc = emit_panel(B, k, k == 0, !shared || last_row, err);
        if (rc < 0) return rc;
    }
    plot_buf_puts(b, "unset multiplot\n");
    return SJ_OK;
}

static int draw(SjPlotter *p, const SjPlotSeries *s, int ns, const SjPlotSpec *spec,
                SjPlotStyle def_style, SjPlotResult *res, SjErr *err)
{
    SjPlotSpec zero = {0};
    const SjPlotSpec *sp = spec ? spec : &zero;
    if (res) memset(res, 0, sizeof *res);
    free_result(p);
    plot_buf_reset(&p->cmds);
    if (ns < 0 || (ns > 0 && !s)) return sj_err(err, SJ_EINVAL, "plot: bad series list");
    if (ns > 64) return sj_err(err, SJ_EINVAL, "plot: at most 64 series (got %d)", ns);
    for (int i = 0; i < ns; i++)
        if (s[i].ncols < 0 || (s[i].ncols > 0 && !s[i].cols))
            return sj_err(err, SJ_EINVAL, "plot: series %d has a bad column list", i + 1);
    if (sp->nrefs < 0 || (sp->nrefs > 0 && !sp->refs))
        return sj_err(err, SJ_EINVAL, "plot.refs: bad reference-line list");

    /* gnuplot first: without it, every plot fails with the same message. */
    int rc = gp_ensure(&p->gp, err);
    if (rc < 0) return rc;

    Target tg;
    rc = choose_target(p, sp, &tg, err);
    if (rc < 0) return rc;
    Build B = {.p = p, .s = s, .ns = ns, .sp = sp, .tg = &tg};
    rc = parse_panels(sp, s, ns, tg.term == SJ_PLOT_TEXT, B.pan, &B.npan, err);
    if (rc < 0) return rc;
    B.style = sp->style != SJ_PLOT_STYLE_AUTO ? sp->style : def_style;
    B.max_points = sp->max_points > 0 ? sp->max_points
                   : sp->max_points < 0 || is_file_term(tg.term) ? 0
                                                                 : LIVE_POINTS;
    rc = ensure_tmpdir(p, err);
    if (rc < 0) return rc;
    if (is_file_term(tg.term)) {
        rc = make_tmp_output(sp->path, &tg, err);
        if (rc < 0) return rc;
        snprintf(p->tmp_out, sizeof p->tmp_out, "%s", tg.tmp);
    }
    rc = build(&B, err);
    if (rc == SJ_OK && is_file_term(tg.term)) plot_buf_puts(&p->cmds, "set output\n");
    if (rc == SJ_OK && p->cmds.oom) rc = sj_err(err, SJ_ENOMEM, "plot: out of memory");
    if (rc == SJ_OK) rc = run_batch(p, 1, err);
    if (rc == SJ_OK && tg.term == SJ_PLOT_TEXT)
        rc = take_text(p, tg.w, tg.h, sp->color != SJ_PLOT_MONO, err);
    if (is_file_term(tg.term)) {
        struct stat st;
        if (rc == SJ_OK && (stat(tg.tmp, &st) != 0 || st.st_size == 0))
            rc = sj_err(err, SJ_EIO, "plot: gnuplot wrote nothing to '%.200s'", sp->path);
        if (rc == SJ_OK && rename(tg.tmp, sp->path) != 0)
            rc = sj_err(err, SJ_EIO, "plot: cannot write '%.200s': %s", sp->path,
                        strerror(errno));
        if (rc < 0) unlink(tg.tmp);
        else p->path = strdup(sp->path);
        p->tmp_out[0] = '\0';
    }
    /* gnuplot has read the data once it answered, so the files go now
     * (nothing is left behind if the program is killed later), except for
     * a window, which reads them again when the user zooms.
     * SKIPJET_PLOT_KEEP=1 keeps them, to rerun sj_plotter_last_commands. */
    if (tg.term != SJ_PLOT_WINDOW && !getenv("SKIPJET_PLOT_KEEP")) {
        pthread_mutex_lock(&reg_lock);
        rm_tmpdir(p);
        pthread_mutex_unlock(&reg_lock);
    }
    if (rc < 0) {
        free_result(p);
        return rc;
    }
    if (res) {
        res->term = tg.term;
        res->nlines = p->nlines;
        res->lines = (const char *const *)p->lines;
        res->path = p->path;
        res->output = "";
        res->log = p->gp.log.len ? p->gp.log.s : "";
    }
    return SJ_OK;
}

int sj_plot(SjPlotter *p, const SjPlotSeries *series, int nseries, const SjPlotSpec *spec,
            SjPlotResult *res, SjErr *err)
{
    if (!p) return sj_err(err, SJ_EINVAL, "plot: no plotter");
    return draw(p, series, nseries, spec, SJ_PLOT_LINES, res, err);
}

/* {==== Tables ====} */

int sj_plot_table(SjPlotter *p, const SjPlotTable *t, const SjPlotSpec *spec,
                  SjPlotResult *res, SjErr *err)
{
    if (!p) return sj_err(err, SJ_EINVAL, "plot: no plotter");
    if (!t || t->ncols < 1 || !t->cols) return sj_err(err, SJ_EINVAL, "plot: empty table");
    const SjPlotColumn *g = NULL;
    if (t->group) {
        for (int c = 0; c < t->ncols; c++)
            if (t->cols[c].name && strcmp(t->cols[c].name, t->group) == 0) g = &t->cols[c];
        if (!g)
            return sj_err(err, SJ_EINVAL, "plot.group: the table has no column '%.60s'",
                          t->group);
    }
    size_t n = t->n;
    /* Group ids: the index of the first row with the same key. */
    size_t *first = malloc((n ? n : 1) * sizeof *first);
    size_t *rows = malloc((n ? n : 1) * sizeof *rows);
    if (!first || !rows) {
        free(first);
        free(rows);
        return sj_err(err, SJ_ENOMEM, "plot: out of memory");
    }
    size_t ngroups = 0;
    size_t *heads = malloc((n ? n : 1) * sizeof *heads);
    for (size_t i = 0; heads && i < n; i++) {
        size_t f = i;
        for (size_t j = 0; j < ngroups; j++) {
            size_t h = heads[j];
            int same = g ? (g->v[h] == g->v[i] || (isnan(g->v[h]) && isnan(g->v[i])))
                     : t->group_labels
                         ? strcmp(t->group_labels[h] ? t->group_labels[h] : "",
                                  t->group_labels[i] ? t->group_labels[i] : "") == 0
                         : 1;
            if (same) {
                f = h;
                break;
            }
        }
        if (f == i) heads[ngroups++] = i;
        first[i] = f;
    }
    if (n == 0) ngroups = 1;
    if (ngroups > 64) {
        free(first);
        free(rows);
        free(heads);
        return sj_err(err, SJ_EINVAL, "plot.group: at most 64 groups (got %zu)", ngroups);
    }
    int nc = t->ncols;
    SjPlotSeries *ser = calloc(ngroups, sizeof *ser);
    SjPlotColumn *cols = calloc(ngroups * (size_t)nc, sizeof *cols);
    double *vals = malloc((n ? n : 1) * (size_t)nc * sizeof *vals);
    char(*labels)[96] = calloc(ngroups, sizeof *labels);
    int rc = SJ_OK;
    if (!heads || !ser || !cols || !vals || !labels) {
        rc = sj_err(err, SJ_ENOMEM, "plot: out of memory");
        goto out;
    }
    /* Copy each group's rows, in order, into its own columns. */
    size_t off = 0;
    for (size_t gi = 0; gi < ngroups; gi++) {
        size_t h = n ? heads[gi] : 0, cnt = 0;
        for (size_t i = 0; i < n; i++)
            if (first[i] == h) rows[cnt++] = i;
        for (int c = 0; c < nc; c++) {
            SjPlotColumn *col = &cols[gi * (size_t)nc + (size_t)c];
            *col = t->cols[c];
            double *v = vals + off;
            for (size_t r = 0; r < cnt; r++) v[r] = t->cols[c].v ? t->cols[c].v[rows[r]] : NAN;
            col->v = v;
            off += cnt;
        }
        if (g) {
            double sc = g->scale;
            if (sc == 0) sj_plot_column_info(g->name, &sc, NULL, NULL);
            snprintf(labels[gi], sizeof labels[gi], "%s = %g", g->name, n ? g->v[h] * sc : 0);
        } else if (t->group_labels) {
            snprintf(labels[gi], sizeof labels[gi], "%s",
                     n && t->group_labels[h] ? t->group_labels[h] : "");
        } else {
            snprintf(labels[gi], sizeof labels[gi], "%s", t->label ? t->label : "");
        }
        ser[gi] = (SjPlotSeries){labels[gi], cnt, nc, &cols[gi * (size_t)nc]};
    }
    {
        SjPlotSpec sp = spec ? *spec : (SjPlotSpec){0};
        char defpanel[140];
        const char *dp[1] = {defpanel};
        if (sp.npanels <= 0) {
            /* The first two columns other than the group column. */
            const char *xy[2] = {NULL, NULL};
            int k = 0;
            for (int c = 0; c < nc && k < 2; c++)
                if (&t->cols[c] != g) xy[k++] = t->cols[c].name;
            if (k < 2) {
                rc = sj_err(err, SJ_EINVAL, "plot: a table needs two columns to plot");
                goto out;
            }
            snprintf(defpanel, sizeof defpanel, "%.60s:%.60s", xy[0], xy[1]);
            sp.npanels = 1;
            sp.panels = dp;
        }
        sp.no_engine = 1;
        rc = draw(p, ser, (int)ngroups, &sp, SJ_PLOT_LINESPOINTS, res, err);
    }
out:
    free(first);
    free(rows);
    free(heads);
    free(ser);
    free(cols);
    free(vals);
    free(labels);
    return rc;
}

/* {==== Raw commands ====} */

int sj_plotter_raw(SjPlotter *p, const char *cmds, SjPlotResult *res, SjErr *err)
{
    if (res) memset(res, 0, sizeof *res);
    if (!p) return sj_err(err, SJ_EINVAL, "plot: no plotter");
    free_result(p);
    plot_buf_reset(&p->cmds);
    plot_buf_puts(&p->cmds, cmds ? cmds : "");
    if (p->cmds.oom) return sj_err(err, SJ_ENOMEM, "plot: out of memory");
    /* Raw commands may have side effects, so they are never sent twice: an
     * empty batch first finds out whether an idle gnuplot died meanwhile. */
    int rc = gp_ensure(&p->gp, err);
    if (rc < 0) return rc;
    int died = 0;
    if (gp_batch(&p->gp, "", 0, &died, NULL) < 0 && died) {
        rc = gp_ensure(&p->gp, err);
        if (rc < 0) return rc;
    }
    rc = gp_batch(&p->gp, p->cmds.s, p->cmds.len, &died, err);
    if (res) {
        res->term = SJ_PLOT_AUTO;
        res->output = p->gp.out.len ? p->gp.out.s : "";
        res->log = p->gp.log.len ? p->gp.log.s : "";
    }
    return rc;
}
