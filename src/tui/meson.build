# The ncurses shell (filled by the TUI work).
