# gnuplot driver (one process per plot target, over pipes): the library
# sjplot, used by sj.plot, the TUI, the plot tests and the plot benchmark.
# Uses only libc, libm and pthreads, plus the core's error record and the
# atomic file writer of src/util.
# plot_internal.h says which file holds which step of a plot.
plot_sources = files(
  'gp_proc.c',
  'plot.c',
  'plot_axes.c',
  'plot_braille.c',
  'plot_buf.c',
  'plot_datafile.c',
  'plot_layout.c',
  'plot_panel.c',
  'plot_table.c',
  'plot_terminal.c',
  'plot_textframe.c',
  'plot_tmpfiles.c',
  'plot_util.c',
  'plot_zoom.c',
)
plot_inc = include_directories('.')
plot_lib = static_library('sjplot', plot_sources,
  include_directories : plot_inc,
  dependencies : [core_dep, util_dep, libm, threads],
  pic : true)
plot_dep = declare_dependency(link_with : plot_lib, include_directories : plot_inc,
  dependencies : [core_dep, util_dep, libm, threads])
