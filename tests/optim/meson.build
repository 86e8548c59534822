# optimiser tests: parameterisations, penalty functional, minimisers on
# known optima, reproducibility and run control
optim_tests = ['param', 'penalty', 'methods', 'control', 'schedule', 'pagmo', 'front', 'names']
foreach t : optim_tests
  test('optim_' + t,
    executable('test_optim_' + t, 'test_optim_' + t + '.c',
      include_directories : test_inc, dependencies : [core_dep]),
    suite : ['skipjet', 'optim'], protocol : 'tap', timeout : 300, workdir : src_root)
endforeach

# sj.optimize through the real program
test('optim_lua', skipjet_exe, args : ['run', src_root / 'tests/optim/test_optimize.lua'],
  suite : ['skipjet', 'optim'], protocol : 'tap', timeout : 300, workdir : src_root)
test('optim_values', skipjet_exe, args : ['run', src_root / 'tests/optim/test_optimize_values.lua'],
  suite : ['skipjet', 'optim'], protocol : 'tap', timeout : 300, workdir : src_root)

# the stored best-known optima of the benchmark set flown again
test('optim_best_known', skipjet_exe, args : ['run', src_root / 'tests/optim/test_best_known.lua'],
  suite : ['skipjet', 'optim'], protocol : 'tap', timeout : 300, workdir : src_root)

test('optim_sigint', find_program('bash'),
  args : [src_root / 'tests/optim/test_optimize_sigint.sh', skipjet_exe.full_path()],
  depends : skipjet_exe, suite : ['skipjet', 'optim'], protocol : 'tap', timeout : 120,
  workdir : src_root)
