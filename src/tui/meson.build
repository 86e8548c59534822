# The ncurses shell (ncursesw), linked into the skipjet program by
# src/meson.build together with the plot library.
tui_sources = files(
  'tui.c',
  'tui_keys.c',
  'tui_line.c',
  'tui_model.c',
  'tui_optim.c',
  'tui_work.c',
)
tui_inc = include_directories('.')
