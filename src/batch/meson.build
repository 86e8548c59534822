# The batch command lines (skipjet sweep, skipjet merge): output folders,
# shards, resume; part of the program.
batch_cli_sources = files(
  'sweep_cmd.c',
  'sweep_files.c',
  'sweep_lua.c',
  'sweep_shard.c',
  'merge_cmd.c',
)

# the MPI work queue (-Dmpi=auto: built when an MPI is found)
batch_cli_deps = []
if mpi_dep.found()
  batch_cli_sources += files('sweep_mpi.c')
  batch_cli_deps += mpi_dep
endif
