# Helpers the views and the binding share but the core must not hold (the
# core does no I/O): whole-or-nothing file writes and the registry of
# temporary paths that SIGTERM/SIGHUP and exit remove.
util_lib = static_library('sjutil', files('atomic_file.c', 'tmp_registry.c'),
  include_directories : include_directories('.'), dependencies : [core_dep, threads], pic : true)
util_dep = declare_dependency(link_with : util_lib, include_directories : include_directories('.'),
  dependencies : [core_dep, threads])
