/* Drawing the TUI's panes (see tui_draw.h): header, parameter editor,
 * plot, results, console and status line. Nothing here changes the model. */
#ifndef _XOPEN_SOURCE
#define _XOPEN_SOURCE 700
#endif
#ifndef _XOPEN_SOURCE_EXTENDED
#define _XOPEN_SOURCE_EXTENDED 1
#endif
#include "tui_draw.h"

#include <curses.h>
#include <stdio.h>
#include <string.h>

#include "earth.h"
#include "tui_montecarlo.h"
#include "tui_optim.h"
#include "tui_sixel.h"
#include "tui_term.h"

#define A(pair, plain) ((attr_t)tui_attr(t, pair, plain))

/* draws s (UTF-8) clipped to w columns; a control character shows as '?' */
void tui_put_clip(int y, int x, int w, unsigned long attr, const char *s)
{
    if (w <= 0) return;
    attr_t a = (attr_t)attr;
    attron(a);
    move(y, x);
    int col = 0;
    const unsigned char *p = (const unsigned char *)s;
    while (*p && col < w) {
        int len = *p < 0x80 ? 1 : *p < 0xE0 ? 2 : *p < 0xF0 ? 3 : 4;
        if (*p < 32 || *p == 127) addch('?');
        else addnstr((const char *)p, len);
        p += len;
        col++;
    }
    attroff(a);
}

static void hline_title(int y, int x, int w, const char *title, attr_t a)
{
    move(y, x);
    for (int i = 0; i < w; i++) addch(ACS_HLINE);
    if (title && *title) {
        char buf[300];
        snprintf(buf, sizeof buf, " %.280s ", title);
        tui_put_clip(y, x + 1, w - 2, a, buf);
    }
}

/* the byte where display column `col` of s starts */
static const char *skip_cols(const char *p, int col)
{
    for (int c = 0; c < col && *p; c++) {
        p++;
        while ((*p & 0xC0) == 0x80) p++;
    }
    return p;
}

static void draw_header(Tui *t)
{
    TuiBox b = t->lay.head;
    attr_t a = A(C_HEAD, A_REVERSE);
    attron(a);
    mvhline(b.y, 0, ' ', b.w);
    char buf[1400], run[64] = "";
    if (tui_sim_busy(t->work)) snprintf(run, sizeof run, "running...");
    else if (t->run && t->latency_ms > 0)
        snprintf(run, sizeof run, "run %.0f ms, on screen %.0f ms", t->run->ms, t->latency_ms);
    else if (t->run) snprintf(run, sizeof run, "run %.0f ms", t->run->ms);
    char file[1100];
    snprintf(file, sizeof file, "%s%s", t->file[0] ? t->file : "(preset)", t->file_new ? " (new)" : "");
    snprintf(buf, sizeof buf, " skipjet | %s%s | %s | view %s%s%s | %s", t->name, t->dirty ? " [modified]" : "",
             file, tui_view_names[t->view], t->pin ? " + pinned" : "", t->bars ? " + bars" : "", run);
    mvaddnstr(b.y, 0, buf, b.w);
    const char *r = "? help ";
    if ((int)strlen(buf) + 8 < b.w) mvaddstr(b.y, b.w - (int)strlen(r), r);
    attroff(a);
}

/* {==== the parameter editor ====} */

static void draw_field(Tui *t, const TuiRow *r, int y, int sel)
{
    TuiBox b = t->lay.edit;
    int namew = b.w >= 30 ? 12 : 10, unitw = 4;
    int valw = b.w - 2 - namew - 1 - 1 - unitw;
    attr_t a = sel ? A(C_SEL, A_REVERSE) : 0;
    char val[80], line[256];
    if ((int)strlen(r->value) > valw) snprintf(val, sizeof val, "%.*s~", valw - 1 > 0 ? valw - 1 : 0, r->value);
    else snprintf(val, sizeof val, "%s", r->value);
    int nw = r->top ? namew + 2 : namew;
    snprintf(line, sizeof line, "%s%-*.*s %*s %-*.*s", r->top ? "" : "  ", nw, nw, r->label, valw, val, unitw, unitw,
             r->unit);
    if (sel) attron(a), mvhline(y, b.x, ' ', b.w), attroff(a);
    tui_put_clip(y, b.x, b.w, a | (r->top ? A_BOLD : 0), line);
    if (r->modified) tui_put_clip(y, b.x + (r->top ? b.w - 1 : 0), 1, sel ? a : A(C_MOD, A_BOLD) | A_BOLD, "*");
}

static void draw_burn(Tui *t, const TuiRow *r, int y, int sel)
{
    TuiBox b = t->lay.edit;
    attr_t a = sel ? A(C_SEL, A_REVERSE) : 0;
    int cw = (b.w - 10) / 2;
    if (cw > 9) cw = 9;
    char on[32], off[32], line[16];
    snprintf(on, sizeof on, "%*s", cw, r->on);
    snprintf(off, sizeof off, "%*s", cw, r->off);
    snprintf(line, sizeof line, "  %3d", r->burn);
    tui_put_clip(y, b.x, b.w, sel ? A_BOLD : 0, line);
    int x = b.x + 6;
    tui_put_clip(y, x, cw, sel && t->col == 0 ? a : 0, on);
    tui_put_clip(y, x + cw, 3, 0, " - ");
    tui_put_clip(y, x + cw + 3, cw, sel && t->col == 1 ? a : 0, off);
    tui_put_clip(y, x + 2 * cw + 3, b.w - (x + 2 * cw + 3 - b.x), 0, " s");
    if (r->modified) tui_put_clip(y, b.x, 1, A(C_MOD, A_BOLD) | A_BOLD, "*");
}

static void draw_editor(Tui *t)
{
    TuiBox b = t->lay.edit;
    if (b.w <= 0) return;
    if (t->sel < t->top) t->top = t->sel;
    if (t->sel >= t->top + b.h) t->top = t->sel - b.h + 1;
    if (t->top < 0) t->top = 0;
    for (int i = 0; i < b.h; i++) {
        int ri = t->top + i, y = b.y + i;
        mvhline(y, b.x, ' ', b.w);
        if (ri >= t->nrows) continue;
        const TuiRow *r = &t->rows[ri];
        int sel = ri == t->sel && t->mode != MODE_CONSOLE;
        char line[64];
        switch (r->kind) {
        case ROW_GROUP:
            tui_put_clip(y, b.x, b.w, sel ? A(C_SEL, A_REVERSE) : A(C_GROUP, A_BOLD) | A_BOLD, r->label);
            break;
        case ROW_FIELD: draw_field(t, r, y, sel); break;
        case ROW_BURN: draw_burn(t, r, y, sel); break;
        case ROW_ADD:
            snprintf(line, sizeof line, "    %s", r->label);
            tui_put_clip(y, b.x, b.w, sel ? A(C_SEL, A_REVERSE) : A(C_DIM, A_DIM), line);
            break;
        }
    }
    for (int i = 0; i < b.h; i++) mvaddch(b.y + i, b.x + b.w, ACS_VLINE);
}

/* {==== plot and results ====} */

/* a message over several lines, broken at spaces */
static void draw_wrapped(int y, int x, int w, int ymax, attr_t a, const char *m)
{
    for (; *m && y < ymax && w > 0; y++) {
        int len = (int)strlen(m);
        if (len > w) {
            len = w;
            while (len > 0 && m[len] != ' ') len--;
            if (len == 0) len = w;
        }
        char line[512];
        snprintf(line, sizeof line, "%.*s", len < 511 ? len : 511, m);
        tui_put_clip(y, x, w, a, line);
        m += len;
        while (*m == ' ') m++;
    }
}

/* why the plot pane shows no plot, and the one key that would show it */
static const char *plot_note(Tui *t, const TuiBox *b)
{
    int zoomed = tui_zoomed_plot_rows(t);
    if (t->view == TUI_VIEW_FIG8 && b->h < 21)
        return zoomed >= 21 && !t->zoom ? "Fig. 8 needs 21 rows: z zooms the plot" : "Fig. 8 needs 21 rows: v shows another view";
    if (b->h < 8) {
        if (t->mode == MODE_CONSOLE || t->con.open) return "plot hidden: Esc closes the console";
        return zoomed >= 8 ? "plot hidden: z shows it" : "plot hidden: too few rows";
    }
    if (!t->plot) return t->run ? "plotting..." : "simulating...";
    return NULL;
}

/* a braille plot: each cell in the colour of what it shows */
static void draw_cells(Tui *t, const TuiPlotOut *o, const TuiBox *b)
{
    for (int i = 0; i < o->nlines && i < b->h; i++) {
        move(b->y + i, b->x);
        for (int k = 0; k < o->ncols && k < b->w; k++) {
            const SjPlotCell *c = &o->cells[(size_t)i * (size_t)o->ncols + (size_t)k];
            wchar_t wc[2] = {(wchar_t)(c->ch ? c->ch : ' '), 0};
            attr_t a = c->color < C_NCELL ? A(C_CELL0 + c->color, 0) : 0;
            if (c->color >= SJ_PLOT_CELL_SERIES && !t->term.color) a = A_BOLD;
            if (a) attron(a);
            addnwstr(wc, 1);
            if (a) attroff(a);
        }
    }
}

static void draw_plot(Tui *t)
{
    TuiBox b = t->lay.plot;
    if (tui_optim_front_draw(t, b)) return;
    for (int i = 0; i < b.h; i++) mvhline(b.y + i, b.x, ' ', b.w);
    const TuiPlotOut *o = t->plot;
    const char *note = plot_note(t, &b);
    if (note) {
        int len = (int)strlen(note), x = len + 2 < b.w ? (b.w - len) / 2 : 1;
        tui_put_clip(b.y + b.h / 2, b.x + x, b.w - x, A(C_DIM, A_DIM), note);
        return;
    }
    if (o->rc < 0) {
        draw_wrapped(b.y + 1, b.x + 1, b.w - 2, b.y + b.h, A(C_ERR, A_BOLD), o->msg);
        return;
    }
    if (o->sixel) return; /* written over the blank pane after the refresh */
    if (o->cells) {
        draw_cells(t, o, &b);
        return;
    }
    /* the current curve bright, a pinned one dim */
    int cur = o->nseries == 2 ? '#' : '*', pin = o->nseries == 2 ? '*' : 0;
    for (int i = 0; i < o->nlines && i < b.h; i++) {
        const char *s = o->lines[i];
        move(b.y + i, b.x);
        for (int k = 0; s[k] && k < b.w; k++) {
            char c = s[k];
            attr_t a = c == cur ? A(C_CURVE1, A_BOLD) : c == pin ? A(C_CURVE2, 0) : 0;
            if (a) attron(a);
            addch((chtype)(unsigned char)c);
            if (a) attroff(a);
        }
    }
}

typedef struct {
    char label[16], value[64];
} ResItem;

/* the results of run r; with a pinned run, the range and Q against it */
static int result_items(const Tui *t, const TuiRun *r, ResItem *it)
{
    const SjSummary *s = &r->tr.sum;
    const TuiRun *p = t->pin && t->pin != r && t->pin->rc >= 0 ? t->pin : NULL;
    int n = 0;
#define ITEM(lbl, ...) (snprintf(it[n].label, 16, "%s", lbl), snprintf(it[n].value, 64, __VA_ARGS__), n++)
    ITEM("range", "%.1f km", s->range / 1e3);
    ITEM("parts", "%.0f + %.0f km", s->range_basic / 1e3, s->range_descent / 1e3);
    ITEM("time", "%.1f s", s->duration);
    ITEM("burns", "%d, %.0f s on", s->burns, s->burn_time);
    ITEM("fuel", "%.1f kg used", s->fuel_used);
    ITEM("mean V", "%.1f m/s", s->mean_speed);
    ITEM("Q", "%.3e J/m^2", s->Q);
    ITEM("q max", "%.0f Pa", s->q_max); /* SI, as report.summary and the CSV headers */
    ITEM("H", "%.1f / %.1f km", s->H_min / 1e3, s->H_max / 1e3);
    ITEM("theta", "%+.1f/%+.1f deg", s->theta_min / SJ_DEG, s->theta_max / SJ_DEG);
    ITEM("V max", "%.0f m/s", s->V_max);
    if (r->sc.mode == SJ_MODE_CRUISE) ITEM("thrott.", "%.2f max", s->tau_max);
    if (p) ITEM("Δrange", "%+.1f km vs pin", (s->range - p->tr.sum.range) / 1e3);
    if (p && p->tr.sum.Q > 0) ITEM("ΔQ", "%+.1f %% vs pin", 100 * (s->Q / p->tr.sum.Q - 1));
    ITEM("end", "%s", s->end_reason < SJ_NENDS ? sj_end_names[s->end_reason] : "?");
#undef ITEM
    return n;
}

/* how a flight that did not reach the ground after its boost ended */
static void end_warning(const TuiRun *r, char *w, size_t n)
{
    const SjSummary *s = &r->tr.sum;
    const SjScenario *sc = &r->sc;
    if (s->end_segment == SJ_SEG_BOOST && s->end_reason == SJ_END_GROUND)
        snprintf(w, n, "! impact during the boost at t = %.1f s: no range", s->t_end);
    else if (s->end_segment == SJ_SEG_BOOST)
        snprintf(w, n, "! the flight ended during the boost (%s) at t = %.1f s", sj_end_names[s->end_reason], s->t_end);
    else if (s->end_reason == SJ_END_T_MAX)
        snprintf(w, n, "! stopped at stop.t_max = %.0f s, %.1f km up", sc->stop.t_max, s->H_end / 1e3);
    else if (s->end_reason == SJ_END_V_MIN)
        snprintf(w, n, "! stopped: V below stop.V_min = %.0f m/s at t = %.0f s", sc->stop.V_min, s->t_end);
    else if (s->end_reason == SJ_END_THETA_MAX)
        snprintf(w, n, "! stopped: |theta| above stop.theta_max = %.0f deg at t = %.0f s", sc->stop.theta_max / SJ_DEG,
                 s->t_end);
    else if (s->end_reason == SJ_END_MAX_STEPS)
        snprintf(w, n, "! stopped: integrator.max_steps = %ld used up at t = %.0f s", sc->integrator.max_steps,
                 s->t_end);
    else snprintf(w, n, "! the flight ended (%s) at t = %.0f s", sj_end_names[s->end_reason], s->t_end);
}

int tui_result_warnings(const TuiRun *r, char (*w)[TUI_WARN_W], int max)
{
    const SjSummary *s = &r->tr.sum;
    int n = 0;
    if (r->rc < 0 && n < max) snprintf(w[n++], TUI_WARN_W, "! run failed: %s", r->err);
    if (r->rc >= 0 && (s->end_segment == SJ_SEG_BOOST || s->end_reason != SJ_END_GROUND) && n < max)
        end_warning(r, w[n++], TUI_WARN_W);
    if (r->rc >= 0 && s->envelope_exits > 0 && n < max)
        snprintf(w[n++], TUI_WARN_W, "! off the Isp table %dx, %.0f s: M %.1f-%.1f, H %.0f-%.0f km",
                 s->envelope_exits, s->envelope_time, s->envelope_M_min, s->envelope_M_max,
                 s->envelope_H_min / 1e3, s->envelope_H_max / 1e3);
    if (r->rc >= 0 && s->tau_max > 1 && n < max)
        snprintf(w[n++], TUI_WARN_W, "! thrust short: throttle %.2f needed, %.0f s", s->tau_max,
                 s->thrust_short_time);
    return n;
}

static void draw_results(Tui *t)
{
    TuiBox b = t->lay.res;
    if (b.h <= 0) return;
    for (int i = 0; i < b.h; i++) mvhline(b.y + i, b.x, ' ', b.w);
    hline_title(b.y, b.x, b.w, tui_sim_busy(t->work) ? "results (running...)" : "results", A_BOLD);
    const TuiRun *r = t->run;
    if (!r) {
        tui_put_clip(b.y + 1, b.x + 1, b.w - 1, A(C_DIM, A_DIM), "simulating...");
        return;
    }
    ResItem it[16];
    int n = result_items(t, r, it);
    char warn[TUI_WARN_MAX][TUI_WARN_W];
    int ncols = b.w / 24 < 1 ? 1 : b.w / 24;
    if (ncols > 3) ncols = 3;
    int cw = b.w / ncols, rows = b.h - 1;
    int nwarn = tui_result_warnings(r, warn, TUI_WARN_MAX);
    /* the warnings take the rows the items leave, at least one */
    int item_rows = (n + ncols - 1) / ncols;
    int warn_rows = nwarn < rows - item_rows ? nwarn : rows - item_rows;
    if (warn_rows < 1 && nwarn > 0 && rows > 1) warn_rows = 1;
    for (int i = 0; i < n && i / ncols < rows - warn_rows; i++) {
        int y = b.y + 1 + i / ncols, x = b.x + (i % ncols) * cw;
        char lb[16];
        snprintf(lb, sizeof lb, "%-7.7s", it[i].label);
        tui_put_clip(y, x + 1, 7, A(C_DIM, A_BOLD), lb);
        attr_t va = i == 0 ? A_BOLD : 0;
        if (!strcmp(it[i].label, "end") && r->tr.sum.end_reason != SJ_END_GROUND) va = A(C_WARN, A_BOLD) | A_BOLD;
        tui_put_clip(y, x + 8, cw - 8, va, it[i].value);
    }
    for (int i = 0; i < warn_rows; i++)
        tui_put_clip(b.y + b.h - warn_rows + i, b.x + 1, b.w - 1, A(C_WARN, A_BOLD) | A_BOLD, warn[i]);
}

/* {==== console and status line ====} */

static int wrapped_rows(const char *s, int w)
{
    int c = tui_line_cols(s, strlen(s));
    return c <= w ? 1 : (c + w - 1) / w;
}

/* the output, newest at the bottom, wrapped lines in pieces; scrolled
 * back at most until the oldest line kept is at the top */
static void draw_console_output(Tui *t, TuiBox b)
{
    TuiConsole *c = &t->con;
    int rows = 0, room = b.h - 2;
    for (int i = 0; i < c->n && c->scroll > 0; i++)
        rows += wrapped_rows(c->line[(c->first + i) % TUI_CON_KEEP].text, b.w);
    if (c->scroll > rows - room) c->scroll = rows - room > 0 ? rows - room : 0;
    int y = b.y + b.h - 2, skip = c->scroll;
    for (int i = c->n - 1; i >= 0 && y > b.y; i--) {
        const TuiConLine *l = &c->line[(c->first + i) % TUI_CON_KEEP];
        int nr = wrapped_rows(l->text, b.w);
        attr_t a = l->kind == CL_ERR ? A(C_ERR, 0) : l->kind == CL_IN ? A(C_IN, A_BOLD)
                 : l->kind == CL_INFO ? A(C_DIM, A_DIM) : 0;
        for (int k = nr - 1; k >= 0 && y > b.y; k--) {
            if (skip > 0) {
                skip--;
                continue;
            }
            tui_put_clip(y--, 0, b.w, a, skip_cols(l->text, k * b.w));
        }
    }
}

/* a line being typed after a label, scrolled to keep the cursor in view */
static void draw_input(int y, int x, int w, const TuiLine *l)
{
    int ccol = tui_line_cols(l->buf, l->cur);
    int start = ccol >= w ? ccol - w + 1 : 0;
    tui_put_clip(y, x, w, 0, skip_cols(l->buf, start));
    move(y, x + ccol - start);
}

static void draw_console(Tui *t)
{
    TuiBox b = t->lay.con;
    if (b.h <= 0) return;
    for (int i = 0; i < b.h; i++) mvhline(b.y + i, 0, ' ', b.w);
    int focus = t->mode == MODE_CONSOLE;
    char title[160];
    if (t->con.scroll > 0) snprintf(title, sizeof title, "Lua console  [scrolled back %d lines: PgDn]", t->con.scroll);
    else snprintf(title, sizeof title, "%s", focus ? "Lua console  Enter runs, Tab editor, Esc closes, F2 bigger, Ctrl-C stops"
                                                   : "Lua console  (: or Tab)");
    hline_title(b.y, 0, b.w, title, focus ? A(C_IN, A_BOLD) | A_BOLD : A_BOLD);
    draw_console_output(t, b);
    int iy = b.y + b.h - 1;
    if (focus) {
        int pw = t->con.more ? 3 : 2;
        tui_put_clip(iy, 0, pw, A(C_IN, A_BOLD) | A_BOLD, t->con.more ? ">> " : "> ");
        draw_input(iy, pw, b.w - pw - 1, &t->con.input);
    } else {
        tui_put_clip(iy, 0, b.w, A(C_DIM, A_DIM), "> (press : or Tab to type Lua; `scenario` and `traj` are set)");
    }
}

static const char *hints(Tui *t)
{
    switch (t->mode) {
    case MODE_CONSOLE: return "Enter run  Up/Down history  Tab editor  Esc close  F2 bigger  Ctrl-C stops";
    case MODE_HELP: return "j/k scroll  Esc close";
    default:
        if (tui_optim_has_front(t->opt))
            return tui_optim_state(t->opt) == OPT_RUNNING
                       ? "optimising...  Esc stop (keeps the front)  < > along the front  f front/trajectory"
                       : "front:  < > move  Enter pick  a accept  d discard  f front/trajectory";
        if (tui_optim_state(t->opt) == OPT_RUNNING) return "optimising...  Esc stop (keeps the best)";
        if (tui_optim_state(t->opt) == OPT_DONE) return "optimiser done:  a accept into the editor  d discard";
        if (tui_mc_state(t->mc) == MC_RUNNING) return "Monte Carlo running...  Esc stop (keeps the samples)";
        if (t->sel < t->nrows && (t->rows[t->sel].kind == ROW_BURN || t->rows[t->sel].kind == ROW_ADD))
            return "Enter edit  +/- 1 s  h/l on/off  a add  d delete  u undo  v view  ? help  q quit";
        return "Enter edit  +/- nudge  u undo  v view  p pin  o optimise  : Lua  ? help  q quit";
    }
}

static void draw_status(Tui *t)
{
    TuiBox b = t->lay.status;
    mvhline(b.y, 0, ' ', b.w);
    if (t->mode == MODE_PROMPT) {
        int lw = tui_line_cols(t->prompt_label, strlen(t->prompt_label));
        tui_put_clip(b.y, 0, b.w, A(C_IN, A_BOLD) | A_BOLD, t->prompt_label);
        draw_input(b.y, lw, b.w - lw - 1, &t->pline);
        return;
    }
    char opt[256];
    if (tui_optim_status(t->opt, opt, sizeof opt) && !t->msg[0])
        tui_put_clip(b.y, 0, b.w, A(C_OK, A_BOLD) | A_BOLD, opt);
    else if (t->msg[0]) tui_put_clip(b.y, 0, b.w, t->msg_err ? A(C_ERR, A_BOLD) | A_BOLD : A(C_OK, 0), t->msg);
    else {
        /* the hints, and the last optimisation's method after them when there is room */
        char line[512];
        int n = snprintf(line, sizeof line, "%s", hints(t));
        if (t->mode == MODE_NORMAL && tui_optim_last(t->opt, opt, sizeof opt))
            snprintf(line + n, sizeof line - (size_t)n, "  |  %s", opt);
        tui_put_clip(b.y, 0, b.w, A(C_DIM, A_DIM), line);
    }
}

/* curses' refresh, with the plot's sixel image over it */
static void frame_refresh(Tui *t)
{
    tui_sixel_before_refresh(t);
    refresh();
    tui_sixel_after_refresh(t);
}

void tui_draw(Tui *t)
{
    tui_layout(t);
    if (t->mode == MODE_HELP && !t->lay.small) {
        curs_set(0);
        tui_draw_help(t);
        frame_refresh(t);
        return;
    }
    erase();
    if (t->lay.small) {
        curs_set(0);
        mvaddnstr(LINES / 2, 0, "terminal too small for skipjet (needs 50x14)", COLS);
        frame_refresh(t);
        return;
    }
    draw_header(t);
    if (!t->zoom) {
        draw_editor(t);
        if (!tui_mc_draw(t, t->lay.res)) draw_results(t);
    }
    draw_plot(t);
    if (t->lay.con.h) draw_console(t);
    int cy = 0, cx = 0;
    if (t->mode == MODE_CONSOLE) getyx(stdscr, cy, cx);
    draw_status(t);
    if (t->mode == MODE_CONSOLE) move(cy, cx);
    curs_set(t->mode == MODE_CONSOLE || t->mode == MODE_PROMPT ? 1 : 0);
    frame_refresh(t);
}
