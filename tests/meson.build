# Every test belongs to the suite 'skipjet' (scripts/test runs that suite).
test_inc = include_directories('.')

core_tests = [
  'atmosphere', 'isp', 'integrate', 'physics', 'flight', 'validate',
]
foreach t : core_tests
  exe = executable('test_' + t, 'core/test_' + t + '.c',
    include_directories : test_inc, dependencies : [core_dep])
  test(t, exe, suite : ['skipjet', 'core'], protocol : 'tap', timeout : 300,
    workdir : src_root)
endforeach

subdir('optim')
subdir('plot')
