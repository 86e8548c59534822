/* The TUI's Lua chunks, embedded at build time from src/tui/tui_model.lua,
 * tui_optim.lua, tui_options.lua and tui_montecarlo.lua (see embed_lua.c). */
#ifndef SJ_TUI_CHUNKS_H
#define SJ_TUI_CHUNKS_H

#include <stddef.h>

extern const char tui_model_lua[];
extern const size_t tui_model_lua_len;
extern const char tui_optim_lua[];
extern const size_t tui_optim_lua_len;
extern const char tui_options_lua[];
extern const size_t tui_options_lua_len;
extern const char tui_montecarlo_lua[];
extern const size_t tui_montecarlo_lua_len;

#endif
