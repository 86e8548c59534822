/* Prompts on the status line: a line to type (a field's value, a file
 * name, the optimiser's options) or a yes/no question, and what each
 * answer does. Writing over an existing file always asks first, through
 * one confirmation for every kind of file. */
#ifndef SJ_TUI_PROMPT_H
#define SJ_TUI_PROMPT_H

#include "tui_app.h"

/* Opens a prompt (label on the status line, text prefilled). */
void tui_prompt(Tui *t, TuiPrompt kind, const char *label, const char *text);
/* A yes/no question: any key answers it ('y' is yes). */
int tui_prompt_is_question(TuiPrompt kind);
/* Ends the prompt with an answer: the typed text, or yes for a question. */
void tui_prompt_answer(Tui *t, int yes, const char *text);
void tui_prompt_cancel(Tui *t);
/* Tab in a file prompt: completes the path typed (~ is $HOME). */
void tui_prompt_complete(Tui *t);

#endif
