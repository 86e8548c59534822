# Optimiser numerics (schedule parameterisations, penalty functional,
# minimisers); part of the core library.
optim_sources = files(
  'rng.c',
  'penalty.c',
  'param.c',
  'pool.c',
  'minimize.c',
  'adaptive.c',
  'nlopt_method.c',
  'schedule_opt.c',
  'front.c',
  'schedule_front.c',
)
if have_pagmo
  optim_sources += files('pagmo_method.cpp', 'pagmo_algos.cpp', 'pagmo_front.cpp')
else
  optim_sources += files('pagmo_none.c')
endif
