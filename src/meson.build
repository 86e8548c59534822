# The skipjet program.
skipjet_exe = executable('skipjet', 'main.c',
  dependencies : [core_dep],
  install : true)

bench_core = executable('bench_core', '../bench/bench_core.c', dependencies : [core_dep])
