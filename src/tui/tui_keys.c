/* The key table (see tui_keys.h). */
#include "tui_keys.h"

#include <curses.h>

#define CTRL(c) ((c) & 0x1f)
#define ENTER_KEYS '\n', '\r', KEY_ENTER

const char *const tui_ctx_title[TUI_NCTX] = {
    "Editor and screen", "Schedule rows", "Lua console", "Typing a line (console, edits, prompts)",
    "Optimiser running", "Optimiser finished", "Pareto front (a multi-objective run)", "Monte Carlo running", "Monte Carlo finished", "Help screen and message log",
};

const TuiKey tui_keys[] = {
    {TUI_CTX_MAIN, {'j', KEY_DOWN}, ACT_DOWN, "j, Down", "next field"},
    {TUI_CTX_MAIN, {'k', KEY_UP}, ACT_UP, "k, Up", "previous field"},
    {TUI_CTX_MAIN, {KEY_NPAGE, CTRL('d')}, ACT_PGDN, "PgDn, Ctrl-D", "half a page down"},
    {TUI_CTX_MAIN, {KEY_PPAGE, CTRL('b')}, ACT_PGUP, "PgUp, Ctrl-B", "half a page up"},
    {TUI_CTX_MAIN, {'g', KEY_HOME}, ACT_TOP, "g, Home", "first field"},
    {TUI_CTX_MAIN, {'G', KEY_END}, ACT_BOTTOM, "G, End", "last field"},
    {TUI_CTX_MAIN, {'}', 'J'}, ACT_GROUP_NEXT, "}, J", "next group (vehicle, engine, ..., schedule, ...)"},
    {TUI_CTX_MAIN, {'{', 'K'}, ACT_GROUP_PREV, "{, K", "previous group"},
    {TUI_CTX_MAIN, {ENTER_KEYS}, ACT_EDIT, "Enter",
     "edit the field (numbers accept Lua expressions such as 2*3.5); enums and booleans cycle"},
    {TUI_CTX_MAIN, {'+', '='}, ACT_INC, "+, =",
     "nudge up by the field's step (K 0.1, mass 10 kg, 10 m/s, 1 deg, 1 s, 500 m; tolerances x10); next enum value"},
    {TUI_CTX_MAIN, {'-', '_'}, ACT_DEC, "-, _", "nudge down; previous enum value"},
    {TUI_CTX_MAIN, {'u'}, ACT_UNDO, "u", "undo the last accepted change"},
    {TUI_CTX_MAIN, {CTRL('r')}, ACT_REDO, "Ctrl-R", "redo what u undid"},
    {TUI_CTX_MAIN, {'r'}, ACT_DEFAULT, "r", "reset the field to its default"},
    {TUI_CTX_MAIN, {'/'}, ACT_SEARCH, "/", "search the fields (name, path or group; case does not matter)"},
    {TUI_CTX_MAIN, {'n'}, ACT_SEARCH_NEXT, "n", "next field matching the search"},
    {TUI_CTX_MAIN, {'N'}, ACT_SEARCH_PREV, "N", "previous field matching the search"},
    {TUI_CTX_MAIN, {'v', ']'}, ACT_VIEW_NEXT, "v, ]", "next plot view: H-L, V-t, theta-t, m-t, Q-t, Fig. 8 (H, V, theta against t), ground track (lon-lat: start, end, burns)"},
    {TUI_CTX_MAIN, {'V', '['}, ACT_VIEW_PREV, "V, [", "previous plot view"},
    {TUI_CTX_MAIN, {'p'}, ACT_PIN, "p", "pin the current trajectory: later runs are drawn against it (p again unpins)"},
    {TUI_CTX_MAIN, {'b'}, ACT_BARS, "b", "engine-on bars in the plot (and in its exports) on/off"},
    {TUI_CTX_MAIN, {'w'}, ACT_WINDOW, "w",
     "the plot in a gnuplot window (qt or x11; needs $DISPLAY) that follows every edit; w again stops that"},
    {TUI_CTX_MAIN, {'t'}, ACT_BRAILLE, "t", "plot as a sixel image (sixel terminals), in braille dots (8 a character; the default in a UTF-8 terminal) or gnuplot's text"},
    {TUI_CTX_MAIN, {'z'}, ACT_ZOOM, "z", "plot over the whole screen, and back"},
    {TUI_CTX_MAIN, {'o'}, ACT_OPTIMIZE, "o", "optimise the engine schedule in the background (sj.optimize)"},
    {TUI_CTX_MAIN, {'m'}, ACT_MONTECARLO, "m",
     "Monte Carlo of the scenario in the background: dispersions of mass, cx, K, Isp and V0, live range histogram and percentiles"},
    {TUI_CTX_MAIN, {':', '\t'}, ACT_CONSOLE, ":, Tab", "Lua console"},
    {TUI_CTX_MAIN, {CTRL('o')}, ACT_OPEN, "Ctrl-O", "open a scenario file"},
    {TUI_CTX_MAIN, {CTRL('s')}, ACT_SAVE, "Ctrl-S", "save the scenario (asks before overwriting another file)"},
    {TUI_CTX_MAIN, {'e'}, ACT_PNG, "e", "export the current plot to PNG"},
    {TUI_CTX_MAIN, {'c'}, ACT_CSV, "c", "export the trajectory to CSV"},
    {TUI_CTX_MAIN, {'?', KEY_F(1)}, ACT_HELP, "?, F1", "this help"},
    {TUI_CTX_MAIN, {'M'}, ACT_MESSAGES, "M", "the message log: every status message in full"},
    {TUI_CTX_MAIN, {'q', KEY_F(10)}, ACT_QUIT, "q, F10", "quit (asks when there are unsaved changes)"},
    {TUI_CTX_MAIN, {CTRL('l')}, ACT_REDRAW, "Ctrl-L", "redraw the screen"},
    {TUI_CTX_MAIN, {27}, ACT_ESC, "Esc", "close the console, a prompt or the help; clear the message"},

    {TUI_CTX_SCHED, {'h', KEY_LEFT}, ACT_COL_LEFT, "h, Left", "select the on time of the burn"},
    {TUI_CTX_SCHED, {'l', KEY_RIGHT}, ACT_COL_RIGHT, "l, Right", "select the off time of the burn"},
    {TUI_CTX_SCHED, {'a', KEY_IC}, ACT_BURN_ADD, "a, Insert", "add a burn after this one (Enter on \"+ add burn\" too)"},
    {TUI_CTX_SCHED, {'d', KEY_DC}, ACT_BURN_DEL, "d, Delete", "delete this burn"},
    {TUI_CTX_SCHED, {'<'}, ACT_BURN_EARLIER, "<", "move the whole burn 1 s earlier (both ends)"},
    {TUI_CTX_SCHED, {'>'}, ACT_BURN_LATER, ">", "move the whole burn 1 s later"},

    {TUI_CTX_CONSOLE, {'\t'}, ACT_CON_LEAVE, "Tab", "back to the editor (the console stays open)"},
    {TUI_CTX_CONSOLE, {KEY_F(2)}, ACT_CON_GROW, "F2", "enlarge the console, and back"},
    {TUI_CTX_CONSOLE, {KEY_PPAGE}, ACT_CON_SCROLL_UP, "PgUp", "scroll the output back"},
    {TUI_CTX_CONSOLE, {KEY_NPAGE}, ACT_CON_SCROLL_DOWN, "PgDn", "scroll the output forward"},
    {TUI_CTX_CONSOLE, {0}, ACT_CON_INTERRUPT, "Ctrl-C", "stop a running command (the TUI stays)"},

    {TUI_CTX_LINE, {KEY_LEFT, CTRL('b')}, ACT_LE_LEFT, "Left, Ctrl-B", "cursor left"},
    {TUI_CTX_LINE, {KEY_RIGHT, CTRL('f')}, ACT_LE_RIGHT, "Right, Ctrl-F", "cursor right"},
    {TUI_CTX_LINE, {KEY_HOME, CTRL('a')}, ACT_LE_HOME, "Home, Ctrl-A", "start of the line"},
    {TUI_CTX_LINE, {KEY_END, CTRL('e')}, ACT_LE_END, "End, Ctrl-E", "end of the line"},
    {TUI_CTX_LINE, {KEY_BACKSPACE, 127, 8}, ACT_LE_BS, "Backspace", "delete before the cursor"},
    {TUI_CTX_LINE, {KEY_DC, CTRL('d')}, ACT_LE_DEL, "Delete, Ctrl-D", "delete at the cursor"},
    {TUI_CTX_LINE, {CTRL('w')}, ACT_LE_WORD, "Ctrl-W", "delete the word before the cursor"},
    {TUI_CTX_LINE, {CTRL('u')}, ACT_LE_KILL_START, "Ctrl-U", "delete to the start of the line"},
    {TUI_CTX_LINE, {CTRL('k')}, ACT_LE_KILL_END, "Ctrl-K", "delete to the end of the line"},
    {TUI_CTX_LINE, {KEY_UP, CTRL('p')}, ACT_LE_PREV, "Up, Ctrl-P", "console: previous line of the history"},
    {TUI_CTX_LINE, {KEY_DOWN, CTRL('n')}, ACT_LE_NEXT, "Down, Ctrl-N", "console: next line of the history"},
    {TUI_CTX_LINE, {'\t'}, ACT_LE_COMPLETE, "Tab",
     "file prompts: complete the path (~ is the home folder); the optimise prompt: complete the method name, again for the next one"},
    {TUI_CTX_LINE, {ENTER_KEYS}, ACT_LE_ACCEPT, "Enter", "run the line / accept"},
    {TUI_CTX_LINE, {27, CTRL('g')}, ACT_LE_CANCEL, "Esc, Ctrl-G", "cancel (in the console: close it)"},

    {TUI_CTX_OPTIM_RUN, {27, 's'}, ACT_OPT_STOP, "Esc, s", "stop the run and keep the best so far"},
    {TUI_CTX_OPTIM_DONE, {'a', 'y'}, ACT_OPT_ACCEPT, "a, y", "accept the best schedule into the editor (u undoes it)"},
    {TUI_CTX_OPTIM_DONE, {'d', 'n'}, ACT_OPT_DISCARD, "d, n", "discard the result"},
    {TUI_CTX_OPTIM_FRONT, {'<', ','}, ACT_FRONT_PREV, "<, ,", "previous point of the front (smaller first objective)"},
    {TUI_CTX_OPTIM_FRONT, {'>', '.'}, ACT_FRONT_NEXT, ">, .", "next point of the front"},
    {TUI_CTX_OPTIM_FRONT, {ENTER_KEYS}, ACT_FRONT_PICK, "Enter",
     "pick the point: its schedule is the result, for a (accept) or d (discard); after the run"},
    {TUI_CTX_OPTIM_FRONT, {'f'}, ACT_FRONT_TOGGLE, "f", "plot pane: the front or the trajectory"},

    {TUI_CTX_MC_RUN, {27}, ACT_MC_STOP, "Esc", "stop the Monte Carlo and keep the samples done (their statistics stay)"},
    {TUI_CTX_MC_DONE, {27}, ACT_MC_CLOSE, "Esc", "close the Monte Carlo's results (m runs another)"},

    {TUI_CTX_HELP, {'j', KEY_DOWN}, ACT_HELP_DOWN, "j, Down", "scroll down"},
    {TUI_CTX_HELP, {'k', KEY_UP}, ACT_HELP_UP, "k, Up", "scroll up"},
    {TUI_CTX_HELP, {' ', KEY_NPAGE}, ACT_HELP_PGDN, "Space, PgDn", "page down"},
    {TUI_CTX_HELP, {KEY_PPAGE}, ACT_HELP_PGUP, "PgUp", "page up"},
    {TUI_CTX_HELP, {27, 'q', '?', KEY_F(1)}, ACT_HELP_CLOSE, "Esc, q, ?", "close the help (or the message log)"},
};

const int tui_nkeys = (int)(sizeof tui_keys / sizeof tui_keys[0]);

TuiAction tui_key_lookup(TuiCtx ctx, int key)
{
    if (key == 0) return ACT_NONE;
    for (int i = 0; i < tui_nkeys; i++) {
        if (tui_keys[i].ctx != ctx) continue;
        for (int k = 0; k < TUI_MAX_KEYS && tui_keys[i].keys[k]; k++)
            if (tui_keys[i].keys[k] == key) return tui_keys[i].act;
    }
    return ACT_NONE;
}

void tui_keys_markdown(FILE *out)
{
    for (int c = 0; c < TUI_NCTX; c++) {
        fprintf(out, "%s### %s\n\n| key | action |\n|---|---|\n", c ? "\n" : "", tui_ctx_title[c]);
        for (int i = 0; i < tui_nkeys; i++) {
            if (tui_keys[i].ctx != (TuiCtx)c) continue;
            fprintf(out, "| `%s` | ", tui_keys[i].label);
            for (const char *s = tui_keys[i].help; *s; s++) {
                if (*s == '|') fputs("\\|", out);
                else fputc(*s, out);
            }
            fputs(" |\n", out);
        }
    }
}
