# The Lua binding: one set of sources, built into the program (sjlua_dep)
# and as the C module skipjet.so for a stock lua5.4.
fs = import('fs')
sjlua_sources = files('lskipjet.c', 'lscenario.c', 'lscenario_read.c', 'lscenario_push.c',
  'lscenario_source.c', 'ltrajectory.c')
sjlua_args = [
  '-DSKIPJET_SRCDATA="' + src_root / 'share' / 'skipjet' + '"',
  '-DSKIPJET_DATADIR="' + datadir_abs + '"',
  '-DSKIPJET_SRCLUA="' + src_root / 'lua' + '"',
  '-DSKIPJET_LUADIR="' + datadir_abs / 'lua' + '"',
  '-DSKIPJET_BUILDDIR="' + build_root + '"',
]
sjlua_deps = [core_dep, lua]
# the gnuplot driver as a library of its own (used by sj.plot and the TUI)
plot_dep = declare_dependency()
if plot_sources.length() > 0
  plot_lib = static_library('sjplot', plot_sources, include_directories : [plot_inc, core_inc],
    pic : true)
  plot_dep = declare_dependency(link_with : plot_lib, include_directories : plot_inc)
endif
if fs.exists('lplot.c')
  sjlua_sources += files('lplot.c', 'lplot_spec.c')
  sjlua_deps += plot_dep
  sjlua_args += '-DSJL_HAVE_PLOT'
endif
if fs.exists('loptimize.c')
  sjlua_sources += files('loptimize.c', 'loptimize_opts.c', 'loptimize_run.c', 'loptimize_result.c',
    'loptimize_front.c')
  sjlua_args += '-DSJL_HAVE_OPTIMIZE'
endif
sjlua_inc = include_directories('.', '../plot')
sjlua_lib = static_library('sjlua', sjlua_sources, c_args : sjlua_args,
  include_directories : sjlua_inc, dependencies : sjlua_deps, pic : true)
sjlua_dep = declare_dependency(link_with : sjlua_lib, include_directories : sjlua_inc,
  dependencies : sjlua_deps)

# `lua5.4 -e 'package.cpath="build/src/lua/?.so;"..package.cpath' -l skipjet`
skipjet_module = shared_module('skipjet', link_whole : sjlua_lib, name_prefix : '',
  dependencies : [core_dep, lua.partial_dependency(compile_args : true)],
  install : true, install_dir : get_option('prefix') / 'lib' / 'lua' / '5.4')
