# The ncurses shell (ncursesw), linked into the skipjet program by
# src/meson.build when the 'tui' feature is on. Its Lua chunks
# (tui_model.lua, tui_optim.lua, tui_options.lua,
# tui_montecarlo.lua) are compiled in as byte
# arrays by the embed_lua build tool.
embed_lua = executable('embed_lua', 'embed_lua.c', native : true)
tui_lua_chunks = custom_target('tui_chunks',
  input : ['tui_model.lua', 'tui_optim.lua', 'tui_options.lua', 'tui_montecarlo.lua'],
  output : 'tui_chunks.c',
  command : [embed_lua, '@OUTPUT@', 'tui_model_lua', '@INPUT0@', 'tui_optim_lua', '@INPUT1@',
             'tui_options_lua', '@INPUT2@', 'tui_montecarlo_lua', '@INPUT3@'])
tui_sources = files(
  'tui.c',
  'tui_actions.c',
  'tui_console.c',
  'tui_draw.c',
  'tui_files.c',
  'tui_help.c',
  'tui_keys.c',
  'tui_layout.c',
  'tui_line.c',
  'tui_lua.c',
  'tui_model.c',
  'tui_montecarlo.c',
  'tui_montecarlo_draw.c',
  'tui_optim.c',
  'tui_optim_prompt.c',
  'tui_front.c',
  'tui_front_draw.c',
  'tui_prompt.c',
  'tui_recover.c',
  'tui_sixel.c',
  'tui_term.c',
  'tui_work.c',
) + [tui_lua_chunks]
tui_inc = include_directories('.')
# the key table alone, for tests/tui (the help and tui.md come from it)
tui_keys_sources = files('tui_keys.c')
