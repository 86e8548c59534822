# batch engine tests: random numbers and designs, statistics, the engine,
# plans (the last two on threads: build-tsan runs the 'threads' suite)
batch_tests = ['random', 'stats', 'engine', 'plan']
foreach t : batch_tests
  test('batch_' + t,
    executable('test_batch_' + t, 'test_batch_' + t + '.c',
      include_directories : test_inc, dependencies : [core_dep]),
    suite : ['skipjet', 'batch'] + (t in ['engine', 'plan'] ? ['threads'] : []), protocol : 'tap',
    timeout : 300, workdir : src_root)
endforeach
