# plot tests: the pure helpers, then the ones that drive a real gnuplot
# (they skip when there is none).
plot_tests = ['util', 'text', 'files', 'errors', 'inject']
foreach t : plot_tests
  test('plot_' + t,
    executable('test_plot_' + t, 'test_plot_' + t + '.c', plot_sources,
      include_directories : [test_inc, plot_inc, core_inc],
      dependencies : [core_dep]),
    suite : ['skipjet', 'plot'], protocol : 'tap', timeout : 120,
    workdir : src_root)
endforeach
