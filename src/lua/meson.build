# The Lua binding: one set of sources, built into the program (sjlua_dep)
# and as the C module skipjet.so for a stock lua5.4.
sjlua_sources = files('lskipjet.c', 'lpaths.c', 'lsandbox.c', 'lfiles.c',
  'lscenario.c', 'lscenario_read.c', 'lscenario_push.c', 'lscenario_source.c', 'ltable_file.c', 'ltrajectory.c',
  'lplot.c', 'lplot_spec.c',
  'loptimize.c', 'loptimize_opts.c', 'loptimize_run.c', 'loptimize_result.c', 'loptimize_front.c',
  'lbatch_plan.c', 'lbatch_run.c', 'lprogress.c')
sjlua_deps = [core_dep, util_dep, plot_dep, lua]
sjlua_inc = include_directories('.')
sjlua_lib = static_library('sjlua', sjlua_sources,
  include_directories : [sjlua_inc, config_inc], dependencies : sjlua_deps, pic : true)
sjlua_dep = declare_dependency(link_with : sjlua_lib, include_directories : sjlua_inc,
  dependencies : sjlua_deps)

# `lua5.4 -e 'package.cpath="build/src/lua/?.so;"..package.cpath' -l skipjet`
skipjet_module = shared_module('skipjet', link_whole : sjlua_lib, name_prefix : '',
  dependencies : [core_dep, util_dep, plot_dep, lua.partial_dependency(compile_args : true)],
  install : true, install_dir : lua_cmod_dir)
