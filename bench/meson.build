# Benchmarks: figures, never pass or fail, one key=value line per result.
# `meson test -C build-release --benchmark [--suite NAME] -v` runs them;
# scripts/bench builds build-release and prints them by part (core, lua,
# optim, plot, tui). Each suite is the part's name.
bench_core = executable('bench_core', 'bench_core.c', dependencies : [core_dep])
benchmark('core', bench_core, suite : 'core', timeout : 0)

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
endif
