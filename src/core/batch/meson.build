# The batch engine and its numerics (counter-based random numbers,
# designs of experiments, distributions, streaming statistics, plans);
# part of the core library.
batch_sources = files(
  'crng.c',
  'design.c',
  'dist.c',
  'stats.c',
  'batch.c',
  'plan_field.c',
  'plan.c',
  'plan_stats.c',
  'plan_csv.c',
)
