# Benchmarks: figures, never pass or fail, one key=value line per result.
# `meson test -C build-release --benchmark [--suite NAME] -v` runs them;
# scripts/bench builds build-release and prints them by part (core, lua,
# optim, plot, tui, sweep). Each suite is the part's name.
bench_core = executable('bench_core', 'bench_core.c', dependencies : [core_dep])
benchmark('core', bench_core, suite : 'core', timeout : 0)
# rows on demand: flights without and with their rows, the time to make
# 43 000 rows, bytes per trajectory
bench_rows = executable('bench_rows', 'bench_rows.c', dependencies : [core_dep])
benchmark('rows', bench_rows, suite : 'core', timeout : 0)

# The peer: the same flights on Boost.Odeint (header-only, libboost-dev),
# built only where its headers are found.
boost_dep = dependency('boost', required : false)
if boost_dep.found() and add_languages('cpp', required : false, native : false)
  if meson.get_compiler('cpp').has_header('boost/numeric/odeint.hpp', dependencies : boost_dep)
    bench_peer = executable('bench_peer', 'bench_peer.cpp', 'peer_cases.c', dependencies : [core_dep, boost_dep])
    benchmark('peer', bench_peer, suite : 'peer', timeout : 0)
  endif
endif

benchmark('lua', skipjet_exe, args : ['run', src_root / 'scripts' / 'bench-lua.lua'],
  suite : 'lua', timeout : 0, workdir : src_root)

# about 10 minutes on 2 cores; SJ_BENCH_OPTIM_QUICK=1: seconds (checks it runs)
bench_optim = executable('bench_optim', 'bench_optim.c', dependencies : [core_dep])
benchmark('optim', bench_optim, suite : 'optim', timeout : 0)

bench_plot = executable('bench_plot', 'bench_plot.c', dependencies : [plot_dep])
benchmark('plot', bench_plot, suite : 'plot', timeout : 0)

if curses.found()
  benchmark('tui', find_program('bash'),
    args : [src_root / 'tests' / 'tui' / 'latency.sh', skipjet_exe.full_path()],
    depends : skipjet_exe, suite : 'tui', timeout : 0)
  # the 10-minute scripted session (tests/tui/soak.sh --long): actions, RSS
  benchmark('tui-soak', find_program('bash'),
    args : [src_root / 'tests' / 'tui' / 'soak.sh', skipjet_exe.full_path(), '--long'],
    depends : skipjet_exe, suite : 'tui', timeout : 0)
endif

# the batch engine: a 10 000-sample Monte Carlo of Fig. 7 on 1 and 2 threads
# (and mpirun -n 1/-n 2 when built with MPI), the engine's overhead, the
# RSS of a 10^6-point run (several minutes; SJ_BENCH_SWEEP_QUICK=1: 1/20 of
# the points, to check that it runs)
benchmark('sweep', find_program('bash'), args : [src_root / 'scripts' / 'bench-sweep'],
  env : ['SKIPJET=' + skipjet_exe.full_path(), 'SKIPJET_MPI=' + (mpi_dep.found() ? '1' : '0')],
  depends : skipjet_exe, suite : 'sweep', timeout : 0)
