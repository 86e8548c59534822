project('skipjet', 'c',
  version : '0.1.0',
  license : 'MIT',
  meson_version : '>=0.60',
  default_options : ['c_std=gnu11', 'cpp_std=c++17', 'warning_level=2', 'buildtype=debugoptimized',
                     'b_ndebug=if-release'])

cc = meson.get_compiler('c')
libm = cc.find_library('m', required : true)
threads = dependency('threads')
lua = dependency('lua5.4', 'lua-5.4', 'lua54', version : '>=5.4')
curses = dependency('ncursesw')
nlopt = dependency('nlopt')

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

add_project_arguments('-DSKIPJET_VERSION="' + meson.project_version() + '"', language : 'c')

src_root = meson.current_source_dir()
build_root = meson.current_build_dir()
datadir_abs = get_option('prefix') / get_option('datadir') / 'skipjet'

subdir('src/core')
subdir('src/plot')
subdir('src/lua')
subdir('src/tui')
subdir('src')
subdir('tests')

install_subdir('share/skipjet', install_dir : get_option('datadir'))
install_subdir('lua/skipjet', install_dir : get_option('datadir') / 'skipjet' / 'lua')
install_man('share/man/man1/skipjet.1')
