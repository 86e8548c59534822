# TUI tests: the real program driven through tmux (skipped without tmux),
# the key documentation checked against the key table, and the TUI's Lua
# chunks in a stock lua5.4.
if curses.found()
  test('tui', find_program('bash'),
    args : [files('tui_test.sh'), skipjet_exe.full_path()],
    depends : skipjet_exe, suite : ['skipjet', 'tui'], timeout : 300, protocol : 'tap')
  # the bugs' checks at 120x40, where their messages fit whole
  foreach t : [['regress', '80', '24'], ['bugs', '120', '40'], ['recover', '80', '24'], ['friction', '120', '40'], ['hangup', '80', '24'], ['window', '80', '24'], ['montecarlo', '80', '24'], ['bounds', '120', '40'], ['tables', '120', '40'], ['optim', '120', '40'], ['front', '120', '40']]
    test('tui-' + t[0], find_program('bash'),
      args : [files(t[0] + '.sh'), skipjet_exe.full_path()], env : ['W=' + t[1], 'H=' + t[2]],
      depends : skipjet_exe, suite : ['skipjet', 'tui'], timeout : 600, protocol : 'tap')
  endforeach
  # the live plot (braille, text) where it has room: 120x40 and 80x24
  foreach sz : [['120', '40'], ['80', '24']]
    test('tui-plots-' + sz[0] + 'x' + sz[1], find_program('bash'),
      args : [files('plots.sh'), skipjet_exe.full_path()], env : ['W=' + sz[0], 'H=' + sz[1]],
      depends : skipjet_exe, suite : ['skipjet', 'tui'], timeout : 300, protocol : 'tap')
  endforeach
  # the plot pane's sixel image, in the bytes written (tmux shows none)
  foreach sz : [['120', '40'], ['80', '24']]
    test('tui-sixel-' + sz[0] + 'x' + sz[1], find_program('bash'),
      args : [files('sixel.sh'), skipjet_exe.full_path()], env : ['W=' + sz[0], 'H=' + sz[1]],
      depends : skipjet_exe, suite : ['skipjet', 'tui'], timeout : 300, protocol : 'tap')
  endforeach
  foreach sz : [['120', '40'], ['80', '24'], ['60', '15']]
    test('tui-size-' + sz[0] + 'x' + sz[1], find_program('bash'),
      args : [files('sizes.sh'), skipjet_exe.full_path()], env : ['W=' + sz[0], 'H=' + sz[1]],
      depends : skipjet_exe, suite : ['skipjet', 'tui'], timeout : 300, protocol : 'tap')
  endforeach
  # a scripted session (edits, optimiser, exports, resizes, quit) in a loop:
  # the short mode, three cycles; scripts/bench tui runs the 10-minute one
  test('tui-soak', find_program('bash'),
    args : [files('soak.sh'), skipjet_exe.full_path()],
    depends : skipjet_exe, suite : ['skipjet', 'tui'], timeout : 600, protocol : 'tap')
  tui_keys_doc = executable('tui_keys_doc', 'keys_doc.c', tui_keys_sources,
    include_directories : tui_inc, dependencies : [curses])
  test('tui-keys-doc', find_program('bash'),
    args : [files('keys_doc_test.sh'), tui_keys_doc.full_path(),
            src_root / 'share' / 'doc' / 'tui.md'],
    depends : tui_keys_doc, suite : ['skipjet', 'tui'], protocol : 'tap')
  if lua_interp.found()
    test('tui-chunks', lua_interp,
      args : [files('test_chunks.lua'), build_root / 'src/lua', src_root],
      depends : skipjet_module, suite : ['skipjet', 'tui'], protocol : 'tap', timeout : 120)
  endif
endif
