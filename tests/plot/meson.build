# plot tests: the pure helpers, then the ones that drive a real gnuplot
# (they skip when there is none).
plot_tests = ['util', 'text', 'braille', 'sixel', 'files', 'errors', 'inject', 'track']
foreach t : plot_tests
  test('plot_' + t,
    executable('test_plot_' + t, 'test_plot_' + t + '.c',
      include_directories : test_inc, dependencies : [plot_dep]),
    suite : ['skipjet', 'plot'], protocol : 'tap', timeout : 120,
    workdir : src_root)
endforeach

# sj.plot and sj.gnuplot: through the program, through the C module in a
# stock lua5.4, and without gnuplot (by SKIPJET_GNUPLOT and by PATH).
test('plot_lua', skipjet_exe, args : ['run', src_root / 'tests/plot/test_lplot.lua'],
  suite : ['skipjet', 'plot'], protocol : 'tap', timeout : 300, workdir : src_root)
test('plot_lua_options', skipjet_exe, args : ['run', src_root / 'tests/plot/test_lplot_options.lua'],
  suite : ['skipjet', 'plot'], protocol : 'tap', timeout : 300, workdir : src_root)
plot_lua54 = find_program('lua5.4', required : false)
if plot_lua54.found()
  test('plot_lua_module', plot_lua54,
    args : [src_root / 'tests/plot/test_lplot.lua', build_root / 'src/lua'],
    depends : skipjet_module, suite : ['skipjet', 'plot'], protocol : 'tap', timeout : 300,
    workdir : src_root)
endif
test('plot_lua_nognuplot', skipjet_exe,
  args : ['run', src_root / 'tests/plot/test_lplot_nognuplot.lua'],
  env : ['SKIPJET_GNUPLOT=/nonexistent/gnuplot'],
  suite : ['skipjet', 'plot'], protocol : 'tap', timeout : 120, workdir : src_root)
test('plot_lua_nopath', skipjet_exe,
  args : ['run', src_root / 'tests/plot/test_lplot_nognuplot.lua'],
  env : ['PATH=/nonexistent-bin', 'SKIPJET_GNUPLOT='],
  suite : ['skipjet', 'plot'], protocol : 'tap', timeout : 120, workdir : src_root)

test('plot_targets', skipjet_exe, args : ['run', src_root / 'tests/plot/test_plot_targets.lua'],
  suite : ['skipjet', 'plot'], protocol : 'tap', timeout : 120, workdir : src_root)

# SIGPIPE after a plot, SIGTERM/SIGHUP during an export (a fake gnuplot
# that hangs keeps the export's temporary files on disk)
test('plot_signals', find_program('bash'),
  args : [src_root / 'tests/plot/test_plot_signals.sh', skipjet_exe.full_path()],
  depends : skipjet_exe, suite : ['skipjet', 'plot'], protocol : 'tap', timeout : 120,
  workdir : src_root)

# a real gnuplot window under Xvfb, screenshot checked (skips without
# Xvfb, xwd or a gnuplot with a window terminal)
test('plot_window', find_program('bash'),
  args : [src_root / 'tests/plot/test_plot_window.sh', skipjet_exe.full_path()],
  depends : skipjet_exe, suite : ['skipjet', 'plot'], protocol : 'tap', timeout : 120,
  workdir : src_root)
