project('skipjet', 'c',
  version : '0.1.0',
  license : 'MIT',
  meson_version : '>=1.0',
  default_options : ['c_std=gnu11', 'cpp_std=c++17', 'warning_level=2', 'buildtype=debugoptimized',
                     'b_ndebug=if-release'])

cc = meson.get_compiler('c')
# config.h switches are #if SJ_HAVE_X: -Wundef catches a file that forgot it
add_project_arguments(cc.get_supported_arguments('-Wundef'), language : 'c')

libm = cc.find_library('m', required : true)
threads = dependency('threads')
lua = dependency('lua5.4', 'lua-5.4', 'lua54', version : '>=5.4')
nlopt = dependency('nlopt')

# The build's configuration, generated into config.h (no string -D flags).
conf = configuration_data()
conf.set_quoted('SKIPJET_VERSION', meson.project_version())

# Optional features (meson_options.txt): one dependency and one SJ_HAVE_X each.
curses = dependency('ncursesw', required : get_option('tui'))
conf.set10('SJ_HAVE_TUI', curses.found())

# pagmo2 (the pagmo:NAME optimisers) is C++17; the C core stays C11 and
# calls it through src/core/optim/pagmo_method.h. libpagmo-dev ships no
# pkg-config file: the library and headers are found directly.
pagmo_opt = get_option('pagmo')
pagmo_dep = dependency('', required : false)
if not pagmo_opt.disabled() and add_languages('cpp', required : pagmo_opt, native : false)
  cxx = meson.get_compiler('cpp')
  pagmo_lib = cxx.find_library('pagmo', required : pagmo_opt,
    has_headers : ['pagmo/algorithm.hpp'])
  pagmo_boost = dependency('boost', modules : ['serialization'], required : pagmo_opt)
  pagmo_eigen = dependency('eigen3', required : pagmo_opt)
  if pagmo_lib.found() and pagmo_boost.found() and pagmo_eigen.found()
    # libpagmo was built against glibc's malloc, which Eigen trusts to align;
    # Eigen switches to its own aligned allocator under AddressSanitizer, and
    # pagmo objects allocated in the library would then be freed the wrong
    # way in ours: keep Eigen's choice the library's
    pagmo_dep = declare_dependency(dependencies : [pagmo_lib, pagmo_boost, pagmo_eigen, threads],
      compile_args : ['-DEIGEN_MALLOC_ALREADY_ALIGNED=1'])
  endif
endif
have_pagmo = pagmo_dep.found()
conf.set10('SJ_HAVE_PAGMO', have_pagmo)

# MPI (Open MPI) for the work queue of `skipjet sweep` under mpirun.
mpi_dep = dependency('mpi', language : 'c', required : get_option('mpi'))
conf.set10('SJ_HAVE_MPI', mpi_dep.found())

# Install folders. The program looks for its data and Lua modules there;
# run from a build tree it uses the source tree instead (see the generated
# skipjet-uninstalled file below), so no build path is compiled in.
prefix = get_option('prefix')
datadir_sj = get_option('datadir') / 'skipjet'
# the documents and the example scripts, where distributions keep a
# package's: DATADIR/doc/skipjet and its examples/
docdir_sj = get_option('datadir') / 'doc' / 'skipjet'
# Lua modules (meson_options.txt): lua5.4.pc's INSTALL_LMOD under our
# prefix; its INSTALL_CMOD for the .pc's own prefix (a distribution's lua
# searches it), else Lua's own layout PREFIX/lib/lua/V, which lua searches
# under /usr/local (Debian's multiarch INSTALL_CMOD there it does not).
lua_ver = lua.get_variable(pkgconfig : 'major_version', default_value : '5.4')
lua_cmod_dir = get_option('lua_cmod_dir')
if lua_cmod_dir == ''
  if prefix == lua.get_variable(pkgconfig : 'prefix', default_value : '')
    lua_cmod_dir = lua.get_variable(pkgconfig : 'INSTALL_CMOD')
  else
    lua_cmod_dir = prefix / 'lib' / 'lua' / lua_ver
  endif
endif
lua_lmod_dir = get_option('lua_lmod_dir')
if lua_lmod_dir == ''
  lua_lmod_dir = lua.get_variable(pkgconfig : 'INSTALL_LMOD',
    pkgconfig_define : ['prefix', prefix], default_value : prefix / 'share' / 'lua' / lua_ver)
endif
conf.set_quoted('SKIPJET_DATADIR', prefix / datadir_sj)
conf.set_quoted('SKIPJET_LUADIR', prefix / lua_lmod_dir)
conf.set_quoted('SKIPJET_DOCDIR', prefix / docdir_sj)
configure_file(output : 'config.h', configuration : conf)
config_inc = include_directories('.')

# Marks this folder as a build tree of the source tree named inside; the
# program and skipjet.so look for it next to themselves (a few folders up)
# and then read presets and Lua modules from that source tree. Never installed.
configure_file(output : 'skipjet-uninstalled', configuration : {'SRC' : meson.project_source_root()},
  input : 'tools/skipjet-uninstalled.in')

src_root = meson.current_source_dir()
build_root = meson.current_build_dir()

subdir('src/core')
subdir('src/util')
subdir('src/plot')
subdir('src/lua')
subdir('src/tui')
subdir('src')
subdir('bench')
subdir('tests')

install_subdir('share/skipjet', install_dir : get_option('datadir'))
install_subdir('lua/skipjet', install_dir : lua_lmod_dir)
install_man('share/man/man1/skipjet.1')
install_data('share/doc/batch.md', 'share/doc/lua-api.md', 'share/doc/model.md', 'share/doc/optimisers.md',
  'share/doc/paper.md', 'share/doc/tui.md', install_dir : docdir_sj)
install_subdir('scripts/examples', install_dir : docdir_sj)
