# The ncurses shell (ncursesw), linked into the skipjet program by
# src/meson.build when the 'tui' feature is on.
tui_sources = files(
  'tui.c',
  'tui_keys.c',
  'tui_line.c',
  'tui_model.c',
  'tui_optim.c',
  'tui_work.c',
)
tui_inc = include_directories('.')
# the key table alone, for tests/tui (the help and tui.md come from it)
tui_keys_sources = files('tui_keys.c')
