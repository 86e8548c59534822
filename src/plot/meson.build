# gnuplot driver (one process per plot target, over pipes). Uses only
# libc, libm and pthreads, plus sj_error.c from the core for the error
# record (plot_sources includes it only through core_sources at link time:
# link the program and the Lua module with both). plot_internal.h says
# which file holds which step of a plot.
plot_sources = files(
  'gp_proc.c',
  'plot.c',
  'plot_axes.c',
  'plot_buf.c',
  'plot_datafile.c',
  'plot_layout.c',
  'plot_panel.c',
  'plot_table.c',
  'plot_terminal.c',
  'plot_textframe.c',
  'plot_tmpfiles.c',
  'plot_util.c',
)
plot_inc = include_directories('.')
