# The flight-dynamics core: pure C11 + libm (+ threads and NLopt for the
# optimiser). No I/O, no Lua, no curses.
subdir('optim')
subdir('batch')

core_sources = files(
  'sj_error.c',
  'sj_clock.c',
  'sj_cancel.c',
  'atmosphere.c',
  'aero.c',
  'aero_table.c',
  'isp.c',
  'isp_patches.c',
  'table_grid.c',
  'booster.c',
  'dynamics.c',
  'dynamics_rotating.c',
  'integrate.c',
  'steppers.c',
  'dop853.c',
  'schedule.c',
  'bank.c',
  'scenario_fields.c',
  'scenario.c',
  'trajectory.c',
  'row_block.c',
  'summary_fields.c',
  'flight_models.c',
  'row_store.c',
  'flight_rows.c',
  'flight_track.c',
  'flight.c',
  'flight_events.c',
  'flight_slide.c',
) + optim_sources + batch_sources

core_inc = include_directories('.', 'optim', 'batch')
# The library is position-independent (the Lua module links it); without
# semantic interposition its functions still inline into their callers in
# the same file (the right-hand side's forces, the atmosphere's pieces).
core_args = cc.get_supported_arguments('-fno-semantic-interposition')
core_lib = static_library('skipjet_core', core_sources,
  include_directories : core_inc,
  c_args : core_args,
  dependencies : [libm, threads, nlopt, pagmo_dep],
  pic : true)
core_dep = declare_dependency(link_with : core_lib, include_directories : core_inc,
  dependencies : [libm, threads, nlopt, pagmo_dep])
