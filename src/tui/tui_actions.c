/* The TUI's actions and the key dispatch (see tui_actions.h). */
#ifndef _XOPEN_SOURCE
#define _XOPEN_SOURCE 700
#endif
#ifndef _XOPEN_SOURCE_EXTENDED
#define _XOPEN_SOURCE_EXTENDED 1
#endif
#ifndef _GNU_SOURCE
#define _GNU_SOURCE /* strcasestr */
#endif
#include "tui_actions.h"

#include <curses.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tui_console.h"
#include "tui_draw.h"
#include "tui_model.h"
#include "tui_montecarlo.h"
#include "tui_optim.h"
#include "tui_prompt.h"

/* What a handler asks to be redone after it. */
typedef enum {
    REDO_NONE = 0,
    REDO_PLOT = 1,  /* a new text plot (view, size or overlay changed) */
    REDO_CLEAR = 2, /* repaint the whole terminal */
} TuiRedo;

typedef TuiRedo (*TuiHandler)(Tui *t, TuiAction a);

static const TuiRow *sel_row(const Tui *t) { return t->sel < t->nrows ? &t->rows[t->sel] : NULL; }

static int on_schedule(const Tui *t)
{
    const TuiRow *r = sel_row(t);
    return r && (r->kind == ROW_BURN || r->kind == ROW_ADD);
}

/* {==== moving ====} */

static void move_sel(Tui *t, int d)
{
    if (!t->nrows) return;
    int s = t->sel + d;
    t->sel = s < 0 ? 0 : s >= t->nrows ? t->nrows - 1 : s;
}

static TuiRedo act_move(Tui *t, TuiAction a)
{
    int half = t->lay.edit.h / 2 > 1 ? t->lay.edit.h / 2 : 1;
    switch (a) {
    case ACT_DOWN: move_sel(t, 1); break;
    case ACT_UP: move_sel(t, -1); break;
    case ACT_PGDN: move_sel(t, half); break;
    case ACT_PGUP: move_sel(t, -half); break;
    case ACT_TOP: t->sel = 0; break;
    case ACT_BOTTOM: t->sel = t->nrows - 1; break;
    default: break;
    }
    return REDO_NONE;
}

static TuiRedo act_group(Tui *t, TuiAction a)
{
    int d = a == ACT_GROUP_NEXT ? 1 : -1;
    for (int i = t->sel + d; i >= 0 && i < t->nrows; i += d)
        if (t->rows[i].kind == ROW_GROUP || t->rows[i].top) {
            t->sel = i;
            break;
        }
    return REDO_NONE;
}

static TuiRedo act_column(Tui *t, TuiAction a)
{
    t->col = a == ACT_COL_RIGHT;
    return REDO_NONE;
}

/* {==== editing ====} */

static void say_row(Tui *t, const char *suffix)
{
    const TuiRow *n = sel_row(t);
    if (!n) return;
    if (n->kind == ROW_BURN) tui_msg(t, 0, "schedule[%d] = %s - %s s", n->burn, n->on, n->off);
    else tui_msg(t, 0, "%s = %s%s%s%s%s", n->path, n->value, suffix, t->op_note[0] ? " (" : "", t->op_note,
                 t->op_note[0] ? ")" : "");
}

static TuiRedo act_edit(Tui *t, TuiAction a)
{
    (void)a;
    const TuiRow *rp = sel_row(t);
    if (!rp) return REDO_NONE;
    TuiRow r = *rp;
    char text[TUI_LINE_MAX], label[160];
    if (r.kind == ROW_ADD) {
        TuiOp op = {OP_BURN_ADD, "schedule", NULL, r.burn, 0, 0};
        if (tui_model_op(t, &op) == 0) tui_msg(t, 0, "burn added");
    } else if (r.kind == ROW_BURN) {
        tui_model_edit_text(t, &r, t->col, text, sizeof text);
        snprintf(label, sizeof label, "schedule[%d] %s (s) = ", r.burn, t->col ? "off" : "on");
        tui_prompt(t, PR_EDIT, label, text);
    } else if (r.kind == ROW_FIELD && (!strcmp(r.type, "enum") || !strcmp(r.type, "boolean"))) {
        TuiOp op = {OP_CYCLE, r.path, NULL, 0, 0, 1};
        if (tui_model_op(t, &op) == 0) say_row(t, "");
    } else if (r.kind == ROW_FIELD && (!strcmp(r.type, "isp_table") || !strcmp(r.type, "aero_table"))) {
        /* a table: a CSV file's name, from the current directory (or the console's scenario:with{...}) */
        snprintf(label, sizeof label, "%s = file ", r.path);
        tui_prompt(t, PR_EDIT, label, "");
    } else if (r.kind == ROW_FIELD) {
        tui_model_edit_text(t, &r, 0, text, sizeof text);
        snprintf(label, sizeof label, "%s%s%s%s = ", r.path, r.unit[0] ? " [" : "", r.unit, r.unit[0] ? "]" : "");
        tui_prompt(t, PR_EDIT, label, text);
    }
    return REDO_NONE;
}

static TuiRedo act_nudge(Tui *t, TuiAction a)
{
    const TuiRow *r = sel_row(t);
    if (!r || (r->kind != ROW_FIELD && r->kind != ROW_BURN)) return REDO_NONE;
    if (!strcmp(r->type, "string") || !strcmp(r->type, "isp_table") || !strcmp(r->type, "aero_table")) {
        tui_msg(t, 1, "%s: Enter edits this field", r->path);
        return REDO_NONE;
    }
    TuiOp op = {OP_NUDGE, r->path, NULL, r->burn, t->col, a == ACT_INC ? 1 : -1};
    if (tui_model_op(t, &op) == 0) say_row(t, "");
    return REDO_NONE;
}

static TuiRedo act_undo(Tui *t, TuiAction a)
{
    if (a == ACT_REDO) tui_model_redo(t);
    else tui_model_undo(t);
    return REDO_NONE;
}

/* {==== search ====} */

static int row_matches(const TuiRow *r, const char *q)
{
    return (r->path[0] && strcasestr(r->path, q)) || (r->label[0] && strcasestr(r->label, q));
}

void tui_search(Tui *t, int dir)
{
    if (!t->search[0]) {
        tui_msg(t, 0, "no search yet (/ searches the fields)");
        return;
    }
    for (int k = 1; k <= t->nrows; k++) {
        int i = ((t->sel + dir * k) % t->nrows + t->nrows) % t->nrows;
        if (row_matches(&t->rows[i], t->search)) {
            if ((dir > 0 && i <= t->sel) || (dir < 0 && i >= t->sel)) tui_msg(t, 0, "search wrapped: /%s", t->search);
            else tui_msg(t, 0, "/%s", t->search);
            t->sel = i;
            return;
        }
    }
    tui_msg(t, 1, "no field matches \"%s\"", t->search);
}

static TuiRedo act_search(Tui *t, TuiAction a)
{
    if (a == ACT_SEARCH) tui_prompt(t, PR_SEARCH, "/", "");
    else tui_search(t, a == ACT_SEARCH_NEXT ? 1 : -1);
    return REDO_NONE;
}

static TuiRedo act_default(Tui *t, TuiAction a)
{
    (void)a;
    const TuiRow *r = sel_row(t);
    if (!r || r->kind != ROW_FIELD) return REDO_NONE;
    TuiOp op = {OP_DEFAULT, r->path, NULL, 0, 0, 0};
    if (tui_model_op(t, &op) == 0) say_row(t, " (default)");
    return REDO_NONE;
}

static TuiRedo act_burn(Tui *t, TuiAction a)
{
    const TuiRow *r = sel_row(t);
    if (!r) return REDO_NONE;
    int b = r->burn;
    if (a == ACT_BURN_ADD) {
        TuiOp op = {OP_BURN_ADD, "schedule", NULL, b, 0, 0};
        if (tui_model_op(t, &op) == 0) move_sel(t, 1), tui_msg(t, 0, "burn added");
    } else if (r->kind == ROW_BURN && (a == ACT_BURN_EARLIER || a == ACT_BURN_LATER)) {
        TuiOp op = {OP_BURN_SHIFT, "schedule", NULL, b, 0, a == ACT_BURN_LATER ? 1 : -1};
        if (tui_model_op(t, &op) == 0) say_row(t, "");
    } else if (r->kind == ROW_BURN) {
        TuiOp op = {OP_BURN_DEL, "schedule", NULL, b, 0, 0};
        if (tui_model_op(t, &op) == 0) tui_msg(t, 0, "burn %d deleted", b);
    }
    return REDO_NONE;
}

/* {==== the plot ====} */

static TuiRedo act_view(Tui *t, TuiAction a)
{
    t->view = (t->view + (a == ACT_VIEW_NEXT ? 1 : TUI_NVIEWS - 1)) % TUI_NVIEWS;
    tui_plot_out_free(t->plot);
    t->plot = NULL;
    tui_msg(t, 0, "view %s", tui_view_names[t->view]);
    return REDO_PLOT;
}

static TuiRedo act_pin(Tui *t, TuiAction a)
{
    (void)a;
    if (t->pin) {
        tui_run_unref(t->pin);
        t->pin = NULL;
        tui_model_pin(t);
        tui_msg(t, 0, "unpinned");
    } else if (t->run) {
        t->pin = tui_run_ref(t->run);
        tui_model_pin(t);
        tui_msg(t, 0, "pinned: the next runs are drawn against this one (p unpins)");
    }
    return REDO_PLOT;
}

static TuiRedo toggle_window(Tui *t)
{
    const char *d = getenv("DISPLAY");
    if (t->window) {
        t->window = 0;
        tui_msg(t, 0, "the gnuplot window no longer follows the edits (it stays open)");
        return REDO_NONE;
    }
    if (!d || !*d) {
        tui_msg(t, 1, "window: no display ($DISPLAY is not set)");
        return REDO_NONE;
    }
    t->window = 1;
    tui_msg(t, 0, "opening a gnuplot window ...");
    return REDO_PLOT;
}

static TuiRedo act_toggle(Tui *t, TuiAction a)
{
    if (a == ACT_BARS) {
        t->bars = !t->bars;
    } else if (a == ACT_WINDOW) {
        return toggle_window(t);
    } else if (a == ACT_BRAILLE) {
        t->braille = !t->braille;
        if (t->braille && !sj_plot_braille_ok() && !t->term.sixel) {
            t->braille = 0;
            tui_msg(t, 1, "braille plots need a UTF-8 locale and no NO_COLOR");
        } else {
            tui_msg(t, 0, !t->braille ? "plot in gnuplot's text" : t->term.sixel ? "plot as a sixel image" : "plot in braille dots");
        }
    } else {
        t->zoom = !t->zoom;
    }
    return REDO_PLOT;
}

/* {==== the optimiser ====} */

static TuiRedo act_optimize(Tui *t, TuiAction a)
{
    (void)a;
    char buf[600];
    TuiOptState os = tui_optim_state(t->opt);
    if (os == OPT_RUNNING) {
        tui_msg(t, 0, "the optimiser is running (Esc stops it)");
    } else if (os == OPT_DONE) {
        tui_msg(t, 0, "accept (a) or discard (d) the last optimiser result first");
    } else if (!tui_model_can_optimize(t)) {
        tui_msg(t, 1, "optimiser not available (this build has no sj.optimize)");
    } else {
        tui_optim_default_opts(t, buf, sizeof buf);
        tui_prompt(t, PR_OPTIM, "optimise (Enter starts): ", buf);
    }
    return REDO_NONE;
}


/* Enter picks a point while the front is in the pane, else edits */
static TuiRedo act_front(Tui *t, TuiAction a)
{
    if (a == ACT_FRONT_PICK && !tui_optim_front_shown(t->opt)) return act_edit(t, ACT_EDIT);
    tui_optim_front_key(t, a);
    return REDO_PLOT;
}

static TuiRedo act_opt_result(Tui *t, TuiAction a)
{
    if (a == ACT_OPT_STOP) tui_optim_stop(t->opt);
    else if (a == ACT_OPT_ACCEPT) tui_optim_accept(t);
    else tui_optim_discard(t);
    return REDO_NONE;
}

/* {==== the Monte Carlo ====} */

static TuiRedo act_montecarlo(Tui *t, TuiAction a)
{
    (void)a;
    tui_mc_prompt(t);
    return REDO_NONE;
}

static TuiRedo act_mc(Tui *t, TuiAction a)
{
    if (a == ACT_MC_STOP) tui_mc_stop(t->mc);
    else tui_mc_close(t);
    return REDO_NONE;
}

/* {==== files, modes, screen ====} */

/* the scenario's name as a file name: letters, digits, '.', '_' and '-'
 * (others become '_'), no leading dot, "scenario" when empty */
static void file_stem(const char *name, char *buf, size_t n)
{
    size_t k = 0;
    for (const char *p = name; *p && k + 1 < n; p++) {
        char c = *p;
        int ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-'
              || (c == '.' && k > 0);
        buf[k++] = ok ? c : '_';
    }
    buf[k] = 0;
    if (!k) snprintf(buf, n, "scenario");
}

static TuiRedo act_file(Tui *t, TuiAction a)
{
    char buf[1200], stem[64];
    file_stem(t->name, stem, sizeof stem);
    switch (a) {
    case ACT_OPEN:
        if (t->dirty) tui_prompt(t, PR_OPEN_CONFIRM, "Unsaved changes. Open another file anyway? (y/n) ", "");
        else tui_prompt(t, PR_OPEN, "open scenario: ", t->file[0] ? t->file : "./");
        break;
    case ACT_SAVE:
        if (t->file[0]) snprintf(buf, sizeof buf, "%s", t->file);
        else snprintf(buf, sizeof buf, "./%s.lua", stem);
        tui_prompt(t, PR_SAVE, "save scenario as: ", buf);
        break;
    case ACT_PNG:
        snprintf(buf, sizeof buf, "./%s-%s.png", stem, tui_view_files[t->view]);
        tui_prompt(t, PR_PNG, "export plot (png, svg, pdf): ", buf);
        break;
    default:
        snprintf(buf, sizeof buf, "./%s.csv", stem);
        tui_prompt(t, PR_CSV, "export trajectory to CSV: ", buf);
        break;
    }
    return REDO_NONE;
}

/* q asks when anything would be lost: unsaved changes, an optimisation
 * running, an optimum not accepted (vim's :q on a modified buffer) */
static TuiRedo act_quit(Tui *t, TuiAction a)
{
    (void)a;
    TuiOptState os = tui_optim_state(t->opt);
    if (!t->dirty && os == OPT_IDLE) {
        t->quit = 1;
        return REDO_NONE;
    }
    char what[160] = "", buf[240];
    if (t->dirty) snprintf(what, sizeof what, "Unsaved changes to %.60s", t->name);
    const char *opt = os == OPT_RUNNING ? "an optimisation running" : os == OPT_DONE ? "an optimum not accepted" : "";
    if (*opt) snprintf(what + strlen(what), sizeof what - strlen(what), "%s%s", t->dirty ? ", " : "", opt);
    if (!t->dirty) what[0] = (char)(what[0] - 'a' + 'A');
    snprintf(buf, sizeof buf, "%s. %s? (y/n) ", what, os == OPT_IDLE ? "Quit without saving" : "Quit anyway");
    tui_prompt(t, PR_QUIT_CONFIRM, buf, "");
    return REDO_NONE;
}

static TuiRedo act_help(Tui *t, TuiAction a)
{
    int page = LINES - 3;
    switch (a) {
    case ACT_HELP: t->mode = MODE_HELP, t->help_top = 0, t->help_log = 0; break;
    case ACT_MESSAGES: t->mode = MODE_HELP, t->help_top = INT_MAX / 2, t->help_log = 1; break;
    case ACT_HELP_DOWN: t->help_top++; break;
    case ACT_HELP_UP: t->help_top--; break;
    case ACT_HELP_PGDN: t->help_top += page; break;
    case ACT_HELP_PGUP: t->help_top -= page; break;
    default: t->mode = MODE_NORMAL; break;
    }
    return REDO_NONE;
}

static TuiRedo act_redraw(Tui *t, TuiAction a)
{
    (void)t, (void)a;
    return REDO_CLEAR | REDO_PLOT;
}

static TuiRedo close_console(Tui *t)
{
    t->mode = MODE_NORMAL;
    t->con.open = t->con.big = 0;
    return REDO_PLOT;
}

static TuiRedo act_esc(Tui *t, TuiAction a)
{
    (void)a;
    t->msg[0] = 0;
    if (t->zoom) {
        t->zoom = 0;
        return REDO_PLOT;
    }
    return t->con.open ? close_console(t) : REDO_NONE;
}

/* {==== the console and typed lines ====} */

static TuiRedo act_console(Tui *t, TuiAction a)
{
    switch (a) {
    case ACT_CONSOLE:
        t->mode = MODE_CONSOLE;
        t->con.open = 1;
        t->zoom = 0;
        return REDO_PLOT;
    case ACT_CON_LEAVE: t->mode = MODE_NORMAL; return REDO_NONE;
    case ACT_CON_GROW: t->con.big = !t->con.big; return REDO_PLOT;
    default: {
        int page = t->lay.con.h - 3 > 1 ? t->lay.con.h - 3 : 1;
        t->con.scroll += a == ACT_CON_SCROLL_UP ? page : -page;
        if (t->con.scroll < 0) t->con.scroll = 0;
        return REDO_NONE;
    }
    }
}

static TuiLine *typed_line(Tui *t) { return t->mode == MODE_PROMPT ? &t->pline : &t->con.input; }

static TuiRedo act_line_edit(Tui *t, TuiAction a)
{
    tui_line_edit(typed_line(t), a);
    return REDO_NONE;
}

static TuiRedo act_line_complete(Tui *t, TuiAction a)
{
    (void)a;
    if (t->mode == MODE_PROMPT) tui_prompt_complete(t);
    return REDO_NONE;
}

static TuiRedo act_line_history(Tui *t, TuiAction a)
{
    if (t->mode == MODE_CONSOLE) tui_history_move(&t->con.hist, &t->con.input, a == ACT_LE_PREV ? -1 : 1);
    return REDO_NONE;
}

static TuiRedo act_line_accept(Tui *t, TuiAction a)
{
    (void)a;
    if (t->mode == MODE_CONSOLE) {
        tui_console_submit(t);
    } else {
        char text[TUI_LINE_MAX];
        snprintf(text, sizeof text, "%s", t->pline.buf);
        tui_prompt_answer(t, 1, text);
    }
    return REDO_NONE;
}

static TuiRedo act_line_cancel(Tui *t, TuiAction a)
{
    (void)a;
    if (t->mode == MODE_CONSOLE && tui_console_drop_chunk(t)) return REDO_NONE;
    if (t->mode == MODE_CONSOLE) return close_console(t);
    tui_prompt_cancel(t);
    return REDO_NONE;
}

/* {==== dispatch ====} */

static const TuiHandler handlers[ACT_COUNT] = {
    [ACT_DOWN] = act_move, [ACT_UP] = act_move, [ACT_PGDN] = act_move, [ACT_PGUP] = act_move,
    [ACT_TOP] = act_move, [ACT_BOTTOM] = act_move,
    [ACT_GROUP_NEXT] = act_group, [ACT_GROUP_PREV] = act_group,
    [ACT_EDIT] = act_edit, [ACT_INC] = act_nudge, [ACT_DEC] = act_nudge,
    [ACT_UNDO] = act_undo, [ACT_REDO] = act_undo, [ACT_DEFAULT] = act_default,
    [ACT_SEARCH] = act_search, [ACT_SEARCH_NEXT] = act_search, [ACT_SEARCH_PREV] = act_search,
    [ACT_MESSAGES] = act_help, [ACT_BURN_EARLIER] = act_burn, [ACT_BURN_LATER] = act_burn,
    [ACT_COL_LEFT] = act_column, [ACT_COL_RIGHT] = act_column,
    [ACT_BURN_ADD] = act_burn, [ACT_BURN_DEL] = act_burn,
    [ACT_VIEW_NEXT] = act_view, [ACT_VIEW_PREV] = act_view, [ACT_PIN] = act_pin,
    [ACT_BARS] = act_toggle, [ACT_BRAILLE] = act_toggle, [ACT_WINDOW] = act_toggle, [ACT_ZOOM] = act_toggle,
    [ACT_OPTIMIZE] = act_optimize, [ACT_MONTECARLO] = act_montecarlo, [ACT_CONSOLE] = act_console,
    [ACT_OPEN] = act_file, [ACT_SAVE] = act_file, [ACT_PNG] = act_file, [ACT_CSV] = act_file,
    [ACT_HELP] = act_help, [ACT_QUIT] = act_quit, [ACT_REDRAW] = act_redraw, [ACT_ESC] = act_esc,
    [ACT_CON_LEAVE] = act_console, [ACT_CON_GROW] = act_console,
    [ACT_CON_SCROLL_UP] = act_console, [ACT_CON_SCROLL_DOWN] = act_console,
    [ACT_LE_LEFT] = act_line_edit, [ACT_LE_RIGHT] = act_line_edit, [ACT_LE_HOME] = act_line_edit,
    [ACT_LE_END] = act_line_edit, [ACT_LE_BS] = act_line_edit, [ACT_LE_DEL] = act_line_edit,
    [ACT_LE_WORD] = act_line_edit, [ACT_LE_KILL_START] = act_line_edit, [ACT_LE_KILL_END] = act_line_edit,
    [ACT_LE_PREV] = act_line_history, [ACT_LE_NEXT] = act_line_history, [ACT_LE_COMPLETE] = act_line_complete,
    [ACT_LE_ACCEPT] = act_line_accept, [ACT_LE_CANCEL] = act_line_cancel,
    [ACT_OPT_STOP] = act_opt_result, [ACT_OPT_ACCEPT] = act_opt_result, [ACT_OPT_DISCARD] = act_opt_result,
    [ACT_FRONT_PREV] = act_front, [ACT_FRONT_NEXT] = act_front, [ACT_FRONT_PICK] = act_front,
    [ACT_FRONT_TOGGLE] = act_front,
    [ACT_MC_STOP] = act_mc, [ACT_MC_CLOSE] = act_mc,
    [ACT_HELP_DOWN] = act_help, [ACT_HELP_UP] = act_help, [ACT_HELP_PGDN] = act_help,
    [ACT_HELP_PGUP] = act_help, [ACT_HELP_CLOSE] = act_help,
};

/* the contexts whose keys apply now, most specific first */
static int contexts(Tui *t, TuiCtx *ctx)
{
    int n = 0;
    switch (t->mode) {
    case MODE_HELP: ctx[n++] = TUI_CTX_HELP; break;
    case MODE_PROMPT: ctx[n++] = TUI_CTX_LINE; break;
    case MODE_CONSOLE: ctx[n++] = TUI_CTX_CONSOLE, ctx[n++] = TUI_CTX_LINE; break;
    case MODE_NORMAL: {
        TuiOptState os = tui_optim_state(t->opt);
        if (os == OPT_RUNNING) ctx[n++] = TUI_CTX_OPTIM_RUN;
        if (os == OPT_DONE) ctx[n++] = TUI_CTX_OPTIM_DONE;
        if (tui_optim_has_front(t->opt)) ctx[n++] = TUI_CTX_OPTIM_FRONT;
        TuiMcState ms = tui_mc_state(t->mc);
        if (ms == MC_RUNNING) ctx[n++] = TUI_CTX_MC_RUN;
        if (ms == MC_DONE) ctx[n++] = TUI_CTX_MC_DONE;
        if (on_schedule(t)) ctx[n++] = TUI_CTX_SCHED;
        ctx[n++] = TUI_CTX_MAIN;
        break;
    }
    }
    return n;
}

static void insert_char(TuiLine *l, wint_t wc)
{
    char mb[MB_LEN_MAX + 1];
    mbstate_t st;
    memset(&st, 0, sizeof st);
    size_t n = wcrtomb(mb, (wchar_t)wc, &st);
    if (n != (size_t)-1) tui_line_insert(l, mb, n);
}

void tui_key(Tui *t, int fn, wint_t wc)
{
    int k = (int)wc;
    if (!fn && k >= KEY_MIN) k = -1; /* a wide character, not a key code */
    if (fn && k == KEY_RESIZE) {
        tui_request_plot(t);
        return;
    }
    if (t->mode == MODE_PROMPT && tui_prompt_is_question(t->prompt)) {
        tui_prompt_answer(t, k == 'y' || k == 'Y', "");
        return;
    }
    TuiCtx ctx[6];
    int nctx = contexts(t, ctx);
    TuiAction a = ACT_NONE;
    for (int i = 0; i < nctx && a == ACT_NONE; i++) a = tui_key_lookup(ctx[i], k);
    if (t->mode == MODE_NORMAL) t->msg[0] = 0;
    if (a == ACT_NONE || !handlers[a]) {
        int typing = t->mode == MODE_PROMPT || t->mode == MODE_CONSOLE;
        if (typing && !fn && wc >= 32 && wc != 127) insert_char(typed_line(t), wc);
        return;
    }
    TuiRedo r = handlers[a](t, a);
    if (r & REDO_CLEAR) clearok(curscr, TRUE);
    if (r & REDO_PLOT) tui_request_plot(t);
}
