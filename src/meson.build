# The skipjet program.
subdir('batch')
skipjet_sources = ['main.c', 'script.c'] + batch_cli_sources
skipjet_deps = [core_dep, sjlua_dep, plot_dep, lua, libm] + batch_cli_deps
if curses.found()
  skipjet_sources += tui_sources
  skipjet_deps += curses
endif
skipjet_exe = executable('skipjet', skipjet_sources,
  include_directories : [include_directories('.', 'batch'), tui_inc, config_inc],
  dependencies : skipjet_deps,
  export_dynamic : true,
  install : true)
