# The skipjet program.
skipjet_exe = executable('skipjet', 'main.c',
  dependencies : [core_dep],
  install : true)
