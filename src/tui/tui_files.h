/* The TUI's files: opening a scenario, saving it as Lua source, and the
 * trajectory's CSV. Each returns 0, or -1 with the message in the status
 * line (nothing of the session is lost). */
#ifndef SJ_TUI_FILES_H
#define SJ_TUI_FILES_H

#include "tui_app.h"

int tui_file_open(Tui *t, const char *path);
int tui_file_save(Tui *t, const char *path);
int tui_file_csv(Tui *t, const char *path);
/* head and text into path, whole or not at all, readable by the user
 * only (recovery files). 0 or -1. */
int tui_file_write_private(const char *path, const char *head, const char *text);

#endif
