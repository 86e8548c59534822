project('skipjet', 'c',
  version : '0.1.0',
  license : 'MIT',
  meson_version : '>=0.60',
  default_options : ['c_std=gnu11', 'warning_level=2', 'buildtype=debugoptimized',
                     'b_ndebug=if-release'])

cc = meson.get_compiler('c')
libm = cc.find_library('m', required : true)
threads = dependency('threads')
lua = dependency('lua5.4', 'lua-5.4', 'lua54', version : '>=5.4')
curses = dependency('ncursesw')
nlopt = dependency('nlopt')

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
