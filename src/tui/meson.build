# The ncurses shell: tui_sources is empty until the TUI is built.
tui_sources = []
tui_inc = include_directories('.')
