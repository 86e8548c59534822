# The skipjet program.
skipjet_sources = ['main.c', 'script.c']
skipjet_deps = [core_dep, sjlua_dep, lua, libm]
skipjet_args = []
if tui_sources.length() > 0
  skipjet_sources += tui_sources
  skipjet_deps += [curses, plot_dep]
  skipjet_args += '-DSJ_HAVE_TUI'
endif
skipjet_exe = executable('skipjet', skipjet_sources,
  c_args : skipjet_args,
  include_directories : [include_directories('.'), tui_inc],
  dependencies : skipjet_deps,
  export_dynamic : true,
  install : true)

bench_core = executable('bench_core', '../bench/bench_core.c', dependencies : [core_dep])
