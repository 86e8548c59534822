/* Prompts and their answers (see tui_prompt.h). */
#define _POSIX_C_SOURCE 200809L
#include "tui_prompt.h"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>

#include "tui_actions.h"
#include "tui_files.h"
#include "tui_model.h"
#include "tui_montecarlo.h"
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
    TuiPlotReq rq = {TUI_PLOT_FILE, t->run, t->pin, t->view, 0, 0, t->bars, 0, path, (SjPlotTerm)term, "", 0, 0};
    snprintf(rq.pin_label, sizeof rq.pin_label, "%s", t->pin_label);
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

/* {==== file names ====} */

static int is_file_prompt(TuiPrompt kind)
{
    return kind == PR_OPEN || kind == PR_SAVE || kind == PR_PNG || kind == PR_CSV;
}

/* "~" and "~/..." with $HOME, as a shell would */
static void expand_home(const char *in, char *out, size_t n)
{
    const char *home = getenv("HOME");
    if (in[0] == '~' && (in[1] == '/' || !in[1]) && home && *home) snprintf(out, n, "%s%s", home, in + 1);
    else snprintf(out, n, "%s", in);
}

/* the names in dir starting with base (dot files only when base starts
 * with a dot), as many as fit; returns how many there are */
static int matches(const char *dir, const char *base, char names[][256], int max)
{
    DIR *d = opendir(dir[0] ? dir : ".");
    if (!d) return 0;
    int n = 0;
    size_t bl = strlen(base);
    struct dirent *e;
    while ((e = readdir(d))) {
        if (strncmp(e->d_name, base, bl) || (e->d_name[0] == '.' && base[0] != '.')) continue;
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..")) continue;
        if (n < max) snprintf(names[n], 256, "%s", e->d_name);
        n++;
    }
    closedir(d);
    return n;
}

void tui_prompt_complete(Tui *t)
{
    if (t->prompt == PR_OPTIM) tui_optim_complete(t);
    if (!is_file_prompt(t->prompt)) return;
    char path[TUI_LINE_MAX], dir[TUI_LINE_MAX], names[16][256];
    expand_home(t->pline.buf, path, sizeof path);
    char *slash = strrchr(path, '/');
    const char *base = slash ? slash + 1 : path;
    snprintf(dir, sizeof dir, "%.*s", slash ? (int)(slash - path + 1) : 0, path);
    int n = matches(dir, base, names, 16);
    if (n == 0) {
        tui_msg(t, 1, "no file starts with %s", path);
        return;
    }
    /* the longest prefix the matches share */
    size_t common = strlen(names[0]);
    for (int i = 1; i < n && i < 16; i++)
        for (size_t k = 0; k < common; k++)
            if (names[i][k] != names[0][k]) common = k;
    char done[TUI_LINE_MAX + 260];
    snprintf(done, sizeof done, "%s%.*s", dir, (int)common, names[0]);
    struct stat st;
    if (n == 1 && stat(done, &st) == 0 && S_ISDIR(st.st_mode)) strcat(done, "/");
    tui_line_set(&t->pline, done);
    if (n > 1) {
        char list[400] = "";
        for (int i = 0; i < n && i < 16; i++)
            snprintf(list + strlen(list), sizeof list - strlen(list), "%s%.250s", i ? "  " : "", names[i]);
        tui_msg(t, 0, "%d files: %s%s", n, list, n > 16 ? " ..." : "");
    }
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
    char path[TUI_LINE_MAX];
    if (is_file_prompt(kind)) expand_home(text, path, sizeof path);
    switch (kind) {
    case PR_EDIT: answer_edit(t, text); break;
    case PR_OPEN:
        if (*path) tui_file_open(t, path);
        break;
    case PR_SAVE:
    case PR_PNG:
    case PR_CSV: write_or_confirm(t, kind, path); break;
    case PR_OPTIM: tui_optim_start(t, text); break;
    case PR_MONTECARLO: tui_mc_start(t, text); break;
    case PR_SEARCH:
        if (*text) snprintf(t->search, sizeof t->search, "%s", text);
        tui_search(t, 1);
        break;
    default: break;
    }
}
