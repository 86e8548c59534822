/* Prompts and their answers (see tui_prompt.h). */
#define _POSIX_C_SOURCE 200809L
#include "tui_prompt.h"

#include <stdio.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>

#include "tui_files.h"
#include "tui_model.h"
#include "tui_optim.h"
#include "tui_recover.h"

void tui_prompt(Tui *t, TuiPrompt kind, const char *label, const char *text)
{
    t->back_mode = t->mode == MODE_PROMPT ? t->back_mode : t->mode;
    t->mode = MODE_PROMPT;
    t->prompt = kind;
    snprintf(t->prompt_label, sizeof t->prompt_label, "%.150s", label);
    tui_line_set(&t->pline, text ? text : "");
}

int tui_prompt_is_question(TuiPrompt kind)
{
    return kind == PR_OVERWRITE_CONFIRM || kind == PR_QUIT_CONFIRM || kind == PR_OPEN_CONFIRM ||
           kind == PR_RECOVER_CONFIRM;
}

void tui_prompt_cancel(Tui *t)
{
    t->mode = t->back_mode;
    tui_msg(t, 0, "cancelled");
}

/* {==== files ====} */

/* the terminal a file's extension asks for (-1: none skipjet writes) */
static int export_term(const char *path)
{
    static const struct {
        const char *ext;
        SjPlotTerm term;
    } known[] = {{"png", SJ_PLOT_PNG}, {"svg", SJ_PLOT_SVG}, {"pdf", SJ_PLOT_PDF}};
    const char *dot = strrchr(path, '.'), *slash = strrchr(path, '/');
    if (!dot || (slash && dot < slash)) return -1;
    for (size_t i = 0; i < sizeof known / sizeof known[0]; i++)
        if (!strcasecmp(dot + 1, known[i].ext)) return (int)known[i].term;
    return -1;
}

static void export_plot(Tui *t, const char *path)
{
    int term = export_term(path);
    if (term < 0) {
        const char *dot = strrchr(path, '.');
        tui_msg(t, 1, "export: unknown file type '%.20s' (known: png, svg, pdf)", dot ? dot : path);
        return;
    }
    if (!t->run) {
        tui_msg(t, 1, "export: no trajectory yet");
        return;
    }
    TuiPlotReq rq = {t->run, t->pin, t->view, 0, 0, 1, path, (SjPlotTerm)term};
    tui_plot_request(t->work, &rq);
    tui_msg(t, 0, "exporting %s ...", path);
}

/* writes the file a prompt of this kind names */
static void write_file(Tui *t, TuiPrompt kind, const char *path)
{
    switch (kind) {
    case PR_SAVE: tui_file_save(t, path); break;
    case PR_PNG: export_plot(t, path); break;
    case PR_CSV: tui_file_csv(t, path); break;
    default: break;
    }
}

/* the one overwrite check: an existing file (other than the scenario's
 * own, when saving) is written only after a yes */
static void write_or_confirm(Tui *t, TuiPrompt kind, const char *path)
{
    struct stat st;
    if (!*path) return;
    if (kind == PR_PNG && export_term(path) < 0) {
        export_plot(t, path); /* says which types there are */
        return;
    }
    if (stat(path, &st) != 0 || (kind == PR_SAVE && !strcmp(path, t->file))) {
        write_file(t, kind, path);
        return;
    }
    snprintf(t->pending_path, sizeof t->pending_path, "%s", path);
    t->confirm_for = kind;
    char label[sizeof t->prompt_label];
    snprintf(label, sizeof label, "%.120s exists. Overwrite? (y/n) ", path);
    tui_prompt(t, PR_OVERWRITE_CONFIRM, label, "");
}

/* {==== answers ====} */

static void answer_edit(Tui *t, const char *text)
{
    if (t->sel >= t->nrows) return;
    TuiRow r = t->rows[t->sel];
    TuiOp op = {OP_EDIT, r.path, text, r.burn, t->col, 0};
    if (tui_model_op(t, &op) != 0) return;
    const TuiRow *n = t->sel < t->nrows ? &t->rows[t->sel] : NULL;
    if (n && n->kind == ROW_BURN) tui_msg(t, 0, "schedule[%d] = %s - %s s", n->burn, n->on, n->off);
    else if (n) tui_msg(t, 0, "%s = %s", r.path, n->value);
}

static void answer_question(Tui *t, TuiPrompt kind, int yes)
{
    switch (kind) {
    case PR_QUIT_CONFIRM:
        if (yes) t->quit = 1;
        break;
    case PR_OPEN_CONFIRM:
        if (yes) tui_prompt(t, PR_OPEN, "open scenario: ", t->file[0] ? t->file : "./");
        break;
    case PR_OVERWRITE_CONFIRM:
        if (yes) write_file(t, t->confirm_for, t->pending_path);
        else tui_msg(t, 0, "not written: %s exists", t->pending_path);
        break;
    case PR_RECOVER_CONFIRM: tui_recover_answer(t, yes); break;
    default: break;
    }
}

void tui_prompt_answer(Tui *t, int yes, const char *text)
{
    TuiPrompt kind = t->prompt;
    t->mode = t->back_mode;
    if (tui_prompt_is_question(kind)) {
        answer_question(t, kind, yes);
        return;
    }
    switch (kind) {
    case PR_EDIT: answer_edit(t, text); break;
    case PR_OPEN:
        if (*text) tui_file_open(t, text);
        break;
    case PR_SAVE:
    case PR_PNG:
    case PR_CSV: write_or_confirm(t, kind, text); break;
    case PR_OPTIM: tui_optim_start(t, text); break;
    default: break;
    }
}
