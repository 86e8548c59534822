# Every test belongs to the suite 'skipjet' (scripts/test runs that suite).
test_inc = include_directories('.')

core_tests = [
  'atmosphere', 'isp', 'integrate', 'physics', 'flight', 'flight_limits', 'validate', 'schema', 'heating', 'throttle', 'earth', 'table_grid',
  'bank', 'aero_table', 'summary_steps', 'traj_block',
]
foreach t : core_tests
  exe = executable('test_' + t, 'core/test_' + t + '.c',
    include_directories : test_inc, dependencies : [core_dep])
  test(t, exe, suite : ['skipjet', 'core'], protocol : 'tap', timeout : 300,
    workdir : src_root)
endforeach

# the cutoff policy's slide along the Isp table's top Mach edge
test('cutoff', executable('test_cutoff', 'core/test_cutoff.c',
    include_directories : test_inc, dependencies : [core_dep]),
  suite : ['skipjet', 'core'], protocol : 'tap', timeout : 300, workdir : src_root)

# a cancel flag set from another thread (build-tsan runs the 'threads' suite)
test('cancel', executable('test_cancel', 'core/test_cancel.c',
    include_directories : test_inc, dependencies : [core_dep, threads]),
  suite : ['skipjet', 'core', 'threads'], protocol : 'tap', timeout : 300)

# the rows of a flight cancelled inside a step (the TUI's edits)
test('cancel_rows', executable('test_cancel_rows', 'core/test_cancel_rows.c',
    include_directories : test_inc, dependencies : [core_dep, threads]),
  suite : ['skipjet', 'core', 'threads'], protocol : 'tap', timeout : 300)

# the Isp patches built once per table and the table cell, from several threads
test('isp_threads', executable('test_isp_threads', 'core/test_isp_threads.c',
    include_directories : test_inc, dependencies : [core_dep, threads]),
  suite : ['skipjet', 'core', 'threads'], protocol : 'tap', timeout : 300)

test('atomic_file', executable('test_atomic_file', 'util/test_atomic_file.c',
    include_directories : test_inc, dependencies : [util_dep]),
  suite : ['skipjet', 'util'], protocol : 'tap', timeout : 60)

subdir('optim')
subdir('plot')
subdir('batch')

# Lua API through the real program, the C module in a stock lua5.4,
# SIGINT handling, and every example script.
lua_interp = find_program('lua5.4', required : false)
test('lua_api', skipjet_exe, args : ['run', src_root / 'tests/lua/test_api.lua'],
  suite : ['skipjet', 'lua'], protocol : 'tap', timeout : 300, workdir : src_root)
test('lua_scenario_input', skipjet_exe, args : ['run', src_root / 'tests/lua/test_scenario_input.lua'],
  suite : ['skipjet', 'lua'], protocol : 'tap', timeout : 300, workdir : src_root)
# table files: where they are found, malformed ones, Table 1 from its CSV
test('lua_tables', skipjet_exe, args : ['run', src_root / 'tests/lua/test_tables.lua'],
  suite : ['skipjet', 'lua'], protocol : 'tap', timeout : 300, workdir : src_root)
# Cx and K tables: constants bit for bit, a K(M) glide against an RK4, bad tables
test('lua_aero_tables', skipjet_exe, args : ['run', src_root / 'tests/lua/test_aero_tables.lua'],
  suite : ['skipjet', 'lua'], protocol : 'tap', timeout : 300, workdir : src_root)
test('lua_models', skipjet_exe, args : ['run', src_root / 'tests/lua/test_models.lua'],
  suite : ['skipjet', 'lua'], protocol : 'tap', timeout : 300, workdir : src_root)
# rows made on demand against the rows the flight recorded as it flew
test('lua_rows', skipjet_exe, args : ['run', src_root / 'tests/lua/test_rows.lua'],
  suite : ['skipjet', 'lua'], protocol : 'tap', timeout : 300, workdir : src_root)
test('lua_bank', skipjet_exe, args : ['run', src_root / 'tests/lua/test_bank.lua'],
  suite : ['skipjet', 'lua'], protocol : 'tap', timeout : 300, workdir : src_root)
test('lua_earth', skipjet_exe, args : ['run', src_root / 'tests/lua/test_earth.lua'],
  suite : ['skipjet', 'lua'], protocol : 'tap', timeout : 300, workdir : src_root)
# the scenario table of lua-api.md is the schema's (tools/doc_fields.lua --write remakes it)
test('doc_fields', skipjet_exe, args : ['run', src_root / 'tools/doc_fields.lua', '--check'],
  suite : ['skipjet', 'lua'], protocol : 'tap', timeout : 60, workdir : src_root)
if lua_interp.found()
  test('lua_module', lua_interp,
    args : [src_root / 'tests/lua/test_module.lua', build_root / 'src/lua'],
    depends : skipjet_module, suite : ['skipjet', 'lua'], protocol : 'tap', timeout : 120,
    workdir : src_root)
endif
test('lua_apicheck', executable('test_apicheck', 'lua/test_apicheck.c',
    include_directories : test_inc, dependencies : [lua]),
  suite : ['skipjet', 'lua'], protocol : 'tap', timeout : 60)
test('lua_isolated', executable('test_isolated', 'lua/test_isolated.c',
    include_directories : test_inc, dependencies : [sjlua_dep, threads]),
  suite : ['skipjet', 'lua'], protocol : 'tap', timeout : 60)
test('lua_sandbox', skipjet_exe, args : ['run', src_root / 'tests/lua/test_sandbox.lua'],
  suite : ['skipjet', 'lua'], protocol : 'tap', timeout : 120, workdir : src_root)
test('lua_files', skipjet_exe, args : ['run', src_root / 'tests/lua/test_files.lua'],
  suite : ['skipjet', 'lua'], protocol : 'tap', timeout : 120, workdir : src_root)
test('lua_userdata', skipjet_exe, args : ['run', src_root / 'tests/lua/test_userdata.lua'],
  suite : ['skipjet', 'lua'], protocol : 'tap', timeout : 120, workdir : src_root)
test('lua_memory', skipjet_exe, args : ['run', src_root / 'tests/lua/test_memory.lua'],
  suite : ['skipjet', 'lua'], protocol : 'tap', timeout : 120, workdir : src_root)
test('lua_sigint', find_program('bash'), args : [src_root / 'tests/lua/test_sigint.sh', skipjet_exe.full_path()],
  depends : skipjet_exe, suite : ['skipjet', 'lua'], protocol : 'tap', timeout : 120, workdir : src_root)
foreach ex : ['glide_k', 'cruise_table', 'skip_schedule', 'optimise_schedule', 'montecarlo_fig7',
             'sensitivity_fig7', 'east_west_launch', 'nose_temperature',
             'scramjet_tables']
  test('example_' + ex, skipjet_exe, args : ['run', src_root / 'scripts/examples' / ex + '.lua',
    build_root / 'examples-out'],
    suite : ['skipjet', 'examples'], timeout : 300, workdir : src_root)
endforeach
test('lua_batch', skipjet_exe, args : ['run', src_root / 'tests/lua/test_batch.lua'],
  suite : ['skipjet', 'batch'], protocol : 'tap', timeout : 300, workdir : src_root)
test('sweep_cli', find_program('bash'),
  args : [src_root / 'tests/batch/test_sweep_cli.sh', skipjet_exe.full_path(), src_root],
  depends : skipjet_exe, suite : ['skipjet', 'batch'], protocol : 'tap', timeout : 600, workdir : src_root,
  env : ['SKIPJET_MPI=' + (mpi_dep.found() ? '1' : '0')])
test('cli', find_program('bash'), args : [src_root / 'tests/lua/test_cli.sh', skipjet_exe.full_path()],
  depends : skipjet_exe, suite : ['skipjet', 'lua'], protocol : 'tap', timeout : 120, workdir : src_root)
test('docs', find_program('bash'), args : [src_root / 'tests/lua/test_docs.sh', skipjet_exe.full_path(), src_root],
  depends : skipjet_exe, suite : ['skipjet', 'lua'], protocol : 'tap', timeout : 600)

# the paper's figures in quick mode: every PNG and CSV, every key number
# against its bound (tests/paper/expect_quick.lua); the presets' summaries
# against golden values (tests/paper/golden_presets.lua)
test('paper_quick', skipjet_exe, args : ['run', src_root / 'tests/paper/test_paper.lua', src_root],
  suite : ['skipjet', 'paper'], protocol : 'tap', timeout : 900, workdir : src_root)
test('golden', skipjet_exe, args : ['run', src_root / 'tests/paper/test_golden.lua'],
  suite : ['skipjet', 'paper'], protocol : 'tap', timeout : 300, workdir : src_root)
subdir('tui')

# the build itself: no build path compiled in; a tui-disabled build's program
test('build_paths', find_program('bash'),
  args : [src_root / 'tests/build/test_build_paths.sh', src_root, build_root,
          skipjet_exe.full_path(), skipjet_module.full_path()],
  depends : [skipjet_exe, skipjet_module], suite : ['skipjet', 'build'], protocol : 'tap')
# meson install into a scratch DESTDIR: the files where --help and the man page say
test('install', find_program('bash'),
  args : [src_root / 'tests/build/test_install.sh', find_program('meson').full_path(), build_root, src_root,
          skipjet_exe.full_path()],
  depends : [skipjet_exe, skipjet_module], suite : ['skipjet', 'build'], protocol : 'tap', timeout : 120)
test('tui_headers', find_program('bash'),
  args : [src_root / 'tests/build/test_tui_headers.sh', src_root],
  suite : ['skipjet', 'build'], protocol : 'tap')
if not curses.found()
  test('no_tui', find_program('bash'),
    args : [src_root / 'tests/build/test_no_tui.sh', skipjet_exe.full_path()],
    depends : skipjet_exe, suite : ['skipjet', 'build'], protocol : 'tap', workdir : src_root)
endif

# fuzzed scenario files: 2000 in each build that runs the suite 'fuzz', a worker's timeout per file
test('fuzz_scenarios', find_program('python3'),
  args : [src_root / 'tests/fuzz/run_fuzz.py', skipjet_exe.full_path(), '--files', '2000', '--seed', '1',
          '--timeout', '120', '--tap'],
  depends : skipjet_exe, suite : ['skipjet', 'fuzz'], protocol : 'tap', timeout : 1800, workdir : src_root)
