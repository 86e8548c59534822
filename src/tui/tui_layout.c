/* The layout of the TUI's panes (see tui_draw.h): header and status line,
 * the parameter editor on the left, the plot over the results on the
 * right, the console below; the zoomed plot takes the editor's place. */
#include <curses.h>
#include <string.h>

#include "tui_draw.h"
#include "tui_sixel.h"

/* the console's rows: small when closed, larger with the focus, 2/3 with F2 */
static int console_rows(const Tui *t, int zoom, int H)
{
    if (zoom && t->mode != MODE_CONSOLE) return 0;
    int ch = t->con.big ? (H - 2) * 2 / 3 : (H / 5 < 4 ? 4 : H / 5);
    if (t->mode == MODE_CONSOLE && !t->con.big && ch < 8) ch = 8;
    if (t->mode != MODE_CONSOLE && !t->con.open && !t->con.big && H < 30) ch = 3;
    return ch;
}

void tui_layout(Tui *t)
{
    TuiLayout *lay = &t->lay;
    int W = COLS, H = LINES;
    memset(lay, 0, sizeof *lay);
    t->W = W, t->H = H;
    if (W < 50 || H < 14) {
        lay->small = 1;
        return;
    }
    lay->head = (TuiBox){0, 0, 1, W};
    lay->status = (TuiBox){H - 1, 0, 1, W};
    int ch = console_rows(t, t->zoom, H);
    lay->con = (TuiBox){H - 1 - ch, 0, ch, W};
    int mh = H - 2 - ch;
    if (t->zoom) {
        lay->plot = (TuiBox){1, 0, mh, W};
        return;
    }
    int lw = W >= 110 ? 36 : W >= 80 ? 31 : 26;
    lay->edit = (TuiBox){1, 0, mh, lw};
    int rx = lw + 1, rw = W - rx;
    int ncols = rw / 24 < 1 ? 1 : rw / 24;
    if (ncols > 3) ncols = 3;
    /* 12 results, a cruise's throttle, two differences from a pinned run */
    int items = 12 + (t->run && t->run->sc.mode == SJ_MODE_CRUISE) + (t->pin && t->pin != t->run ? 2 : 0);
    char warn[TUI_WARN_MAX][TUI_WARN_W];
    int nwarn = t->run ? tui_result_warnings(t->run, warn, TUI_WARN_MAX) : 1;
    int rh = 1 + (items + ncols - 1) / ncols + (nwarn > 0 ? nwarn : 1);
    if (rh > mh / 2) rh = mh / 2;
    lay->res = (TuiBox){1 + mh - rh, rx, rh, rw};
    lay->plot = (TuiBox){1, rx, mh - rh, rw};
}

int tui_zoomed_plot_rows(const Tui *t)
{
    return LINES - 2 - console_rows(t, 1, LINES);
}

void tui_request_plot(Tui *t)
{
    tui_layout(t);
    const TuiBox *p = &t->lay.plot;
    if (!t->run) return;
    TuiPlotReq rq = {TUI_PLOT_WINDOW, t->run, t->pin, t->view, 0, 0, t->bars, 0, NULL, SJ_PLOT_WINDOW, "", 0, 0};
    snprintf(rq.pin_label, sizeof rq.pin_label, "%s", t->pin_label);
    /* the window follows every run, whatever room the pane has */
    if (t->window) tui_plot_request(t->work, &rq);
    if (t->lay.small) return;
    if (t->view == TUI_VIEW_FIG8 && p->h < 21) return;
    if (p->w < 20 || p->h < 8) return;
    rq.kind = TUI_PLOT_PANE, rq.w = p->w, rq.h = p->h, rq.braille = t->braille, rq.term = SJ_PLOT_TEXT;
    if (t->term.sixel && t->braille) { /* the image: the pane's cells in pixels */
        int cw, ch;
        tui_sixel_cell(0, &cw, &ch);
        rq.sixel_w = p->w * cw, rq.sixel_h = p->h * ch;
    }
    tui_plot_request(t->work, &rq);
}
