#!/usr/bin/env bash
# skipjet sweep and skipjet merge: byte-identical points.csv and stats.csv
# whatever the thread count, the shard layout (--shard, Slurm, Kubernetes,
# GNU parallel) or an interruption (kill -9, SIGINT, a torn chunk), and
# bad input refused with a message naming what is wrong.
# usage: test_sweep_cli.sh SKIPJET SRCROOT
. "$(dirname "$0")/../lib/tap.sh"
sj=$1
root=$2
cd "$dir" || exit 1

cat > mc.lua <<'PLAN'
return {
  base = "fig7",   -- a preset name, a scenario table, or a scenario file's path
  montecarlo = { samples = 90, seed = 11, dispersions = {
    ["vehicle.K"] = { "normal", 0.05 },          -- sd about the nominal
    ["vehicle.cx"] = { "uniform", 0.28, 0.32 },  -- absolute bounds
    ["start.V"] = { "normal", 10 } } },
  outputs = { "range", "Q", "H_min" },
  events = { "range < 5700e3" },
}
PLAN
same() { cmp -s "$1/points.csv" "$2/points.csv" && cmp -s "$1/stats.csv" "$2/stats.csv" && cmp -s "$1/events.csv" "$2/events.csv"; }

"$sj" sweep mc.lua --out t1 --threads 1 -q; ok $? "sweep on 1 thread"
check "points.csv: header with units, 90 rows in index order" \
    '[ "$(head -1 t1/points.csv)" = "index,start.V [m/s],vehicle.K [-],vehicle.cx [-],range [m],Q [J/m^2],H_min [m],status" ] &&
     [ "$(tail -n +2 t1/points.csv | cut -d, -f1 | tr "\n" " ")" = "$(seq -s " " 0 89) " ]'
check "stats.csv: the issue's columns, one row per output" \
    '[ "$(head -1 t1/stats.csv)" = "output,mean,sd,se,min,p01,p05,p50,p95,p99,max,n,failed" ] && [ "$(wc -l < t1/stats.csv)" = 4 ] &&
     grep -q "^range \[m\],.*,90,0$" t1/stats.csv'
check "manifest: plan hash, version, seed, counts" 'grep -q "^plan_hash=[0-9a-f]\{16\}$" t1/manifest && grep -q "^seed=11$" t1/manifest &&
     grep -q "^points=90$" t1/manifest && grep -q "^complete=1$" t1/manifest && grep -q "^version=" t1/manifest'
for t in 2 3; do
    "$sj" sweep mc.lua --out t$t --threads $t -q
    check "$t threads: byte-identical points.csv, stats.csv, events.csv" "same t1 t$t"
done

for k in 1 2 3; do "$sj" sweep mc.lua --out sh3 --shard $k/3 -q || echo "shard $k failed"; done
check "3 shards write shard-K-of-3 folders" '[ -f sh3/shard-1-of-3/points.csv ] && [ -f sh3/shard-3-of-3/manifest ]'
"$sj" merge sh3 -q; ok $? "skipjet merge DIR joins its shard folders"
check "3 shards merged: byte-identical to one run" "same t1 sh3"
for k in 1 2; do "$sj" sweep mc.lua --out sh2 --shard $k/2 -q; done
"$sj" merge --out sh2m sh2/shard-2-of-2 sh2/shard-1-of-2 -q; ok $? "skipjet merge --out DIR SHARD_DIR... (any order)"
check "2 shards merged: byte-identical" "same t1 sh2m"
"$sj" sweep mc.lua --out sh1 --shard 1/1 -q
check "1 shard: the folder itself, byte-identical" "same t1 sh1"

# job engines' environment
for id in 3 5 7; do SLURM_ARRAY_TASK_ID=$id SLURM_ARRAY_TASK_MIN=3 SLURM_ARRAY_TASK_STEP=2 SLURM_ARRAY_TASK_COUNT=3 "$sj" sweep mc.lua --out slurm -q; done
"$sj" merge slurm -q
check "a Slurm array (ids 3,5,7): shards from SLURM_ARRAY_TASK_*, merged byte-identical" \
    '[ -d slurm/shard-3-of-3 ] && same t1 slurm'
for i in 0 1 2; do JOB_COMPLETION_INDEX=$i "$sj" sweep mc.lua --out k8s --shards 3 -q; done
"$sj" merge k8s -q
check "a Kubernetes indexed job (JOB_COMPLETION_INDEX with --shards 3): byte-identical" "same t1 k8s"
# the shipped Slurm script, with sbatch stood in for by a recorder
mkdir -p bin
printf '#!/bin/sh\necho "$@" >> "%s/sbatch.log"\n' "$dir" > bin/sbatch
chmod +x bin/sbatch
for id in 1 2 3; do
    PATH="$dir/bin:$PATH" SKIPJET="$sj" SLURM_ARRAY_JOB_ID=77 SLURM_ARRAY_TASK_ID=$id SLURM_ARRAY_TASK_MIN=1 \
        SLURM_ARRAY_TASK_COUNT=3 SKIPJET_PROGRESS=0 bash "$root/share/skipjet/examples/sweep.sbatch" mc.lua sbatch 1 2> sb.err
done
check "sweep.sbatch: each task writes its shard, the merge is submitted once, after the array" \
    '[ -f sbatch/shard-3-of-3/points.csv ] && [ "$(grep -c -- "--dependency=afterok:77" sbatch.log)" = 1 ]'
wrap=$(sed -n "s/.*--wrap=//p" sbatch.log)
eval "$wrap" 2> sb.err
check "sweep.sbatch's merge job: byte-identical to one run" "same t1 sbatch"
if command -v parallel >/dev/null; then
    parallel "$sj" sweep mc.lua --out gnu --shard {}/4 -q ::: 1 2 3 4 && "$sj" merge gnu -q
    check "GNU parallel, 4 shards at once, then merge: byte-identical" "same t1 gnu"
else
    echo "ok $((n += 1)) - GNU parallel # SKIP parallel is not installed"
fi

# interruptions: each run is stopped once its manifest vouches for 100
# points (polled; a checkpoint after every chunk), so the stop falls in
# the middle on any machine; a glide, so that 3000 points stay quick
cat > big.lua <<'PLAN'
return {
  base = { mode = "glide", vehicle = { fuel = 0 }, start = { H = 20000, V = 1500 }, output = { dt = 0 } },
  montecarlo = { samples = 3000, seed = 5, dispersions = {
    ["vehicle.K"] = { "normal", 0.05 }, ["vehicle.mass"] = { "normal", 0.01, relative = true } } },
  outputs = { "range", "duration" },
}
PLAN
export SKIPJET_CHECKPOINT_S=0
"$sj" sweep big.lua --out big -q --chunk 8
started() { # DIR: wait until DIR's manifest shows 100 points or more (30 s at most)
    local i
    for i in $(seq 3000); do
        [ "$(sed -n 's/^next=//p' "$1/manifest" 2>/dev/null || echo 0)" -ge 100 ] 2>/dev/null && return 0
        sleep 0.01
    done
    return 1
}
"$sj" sweep big.lua --out kill -q --chunk 8 --threads 1 & pid=$!
started kill; kill -9 $pid; wait $pid 2>/dev/null
check "kill -9 leaves an incomplete run whose points.csv holds whole chunks" \
    'grep -q "^complete=0$" kill/manifest && [ "$(stat -c %s kill/points.csv)" -ge "$(sed -n "s/^bytes=//p" kill/manifest)" ]'
"$sj" sweep big.lua --out kill -q --chunk 8 --resume; ok $? "--resume after kill -9"
check "killed and resumed: byte-identical to an uninterrupted run" "same big kill"
"$sj" sweep big.lua --out torn -q --chunk 8 --threads 1 & pid=$!
started torn; kill -9 $pid; wait $pid 2>/dev/null
printf '99999,1.5,3.' >> torn/points.csv
"$sj" sweep big.lua --out torn -q --chunk 8 --threads 2 --resume
check "a torn chunk past the manifest is cut off on resume (another thread count too): byte-identical" "same big torn"
"$sj" sweep big.lua --out int --chunk 8 --threads 1 2> int.err & pid=$!
started int; kill -INT $pid; wait $pid; rc=$?
check "SIGINT: exit 130 and a message saying how to go on" '[ $rc = 130 ] && grep -q "interrupted: .* --resume goes on" int.err'
"$sj" sweep big.lua --out int -q --resume
check "interrupted and resumed: byte-identical" "same big int"
# a checkpoint behind the rows (kill -9 between two checkpoints): the whole
# rows past it are kept, a torn one cut
cp -r big behind
off=$(head -n 101 behind/points.csv | wc -c)
sed -i -e "s/^next=.*/next=100/" -e "s/^bytes=.*/bytes=$off/" -e "s/^complete=.*/complete=0/" behind/manifest
head -n 2001 big/points.csv > behind/points.csv
sed -n 2002p big/points.csv | head -c 25 >> behind/points.csv
rm behind/stats.csv behind/events.csv
"$sj" sweep big.lua --out behind -q --resume
check "resume from a checkpoint 1900 rows behind the file, with a torn row: byte-identical" "same big behind"
"$sj" sweep big.lua --out int -q --resume
check "resuming a complete run changes nothing" "same big int"

# bad input
"$sj" sweep mc.lua --out x --shard 3/2 2> e1; rc=$?
check "--shard 3/2 refused (usage, exit 2): $(cat e1)" '[ $rc = 2 ] && grep -q "3/2.*K must be in 1..N" e1'
"$sj" sweep mc.lua --out x --shard 0/4 2> e1
check "--shard 0/4 refused: $(cat e1)" 'grep -q "0/4.*K must be in 1..N" e1'
"$sj" sweep mc.lua --out x --shard two 2> e1
check "--shard two refused: $(cat e1)" 'grep -q "expected K/N" e1'
"$sj" sweep mc.lua --out t1 2> e1; rc=$?
check "an existing run is not overwritten without --resume: $(cat e1)" '[ $rc = 1 ] && grep -q "holds a run already" e1 && same t1 t2'
sed 's/seed = 11/seed = 12/' mc.lua > mc12.lua
"$sj" sweep mc12.lua --out t1 --resume 2> e1; rc=$?
check "a resume against a changed plan is refused: $(cat e1)" '[ $rc = 1 ] && grep -q "plan has changed.*plan hash" e1 && same t1 t2'
"$sj" sweep mc12.lua --out other --shard 2/3 -q
"$sj" merge --out bad sh3/shard-1-of-3 other/shard-2-of-3 sh3/shard-3-of-3 2> e1; rc=$?
check "merging shards of different plans is refused: $(cat e1)" '[ $rc = 1 ] && grep -q "different plans" e1 && [ ! -f bad/points.csv ]'
"$sj" merge --out bad sh3/shard-1-of-3 sh3/shard-3-of-3 2> e1
check "a missing shard is named: $(cat e1)" 'grep -q "points 30 .. 59 are missing" e1'
"$sj" merge --out bad sh3/shard-1-of-3 sh3/shard-1-of-3 sh3/shard-2-of-3 sh3/shard-3-of-3 2> e1
check "a shard given twice: $(cat e1)" 'grep -q "overlaps" e1'
"$sj" sweep big.lua --out part --shard 1/2 --chunk 8 --threads 1 -q & pid=$!
started part/shard-1-of-2; kill -9 $pid; wait $pid 2>/dev/null
"$sj" sweep big.lua --out part --shard 2/2 -q
"$sj" merge part 2> e1
check "an incomplete shard is not merged: $(cat e1)" 'grep -q "not complete" e1'
cat > badplan.lua <<'PLAN'
return { base = "fig7", montecarlo = { samples = 5, dispersions = { ["vehicle.KK"] = { "normal", 1 } } } }
PLAN
"$sj" sweep badplan.lua --out bp 2> e1; rc=$?
check "an unknown field path: $(cat e1)" '[ $rc = 1 ] && grep -q "\"vehicle.KK\": unknown field path" e1'
cat > fuel.lua <<'PLAN'
return { base = "fig7", montecarlo = { samples = 40, seed = 3, dispersions = { ["vehicle.mass"] = { "uniform", 300, 700 } } },
         outputs = { "range" } }
PLAN
"$sj" sweep fuel.lua --out fuel -q; ok $? "a plan with invalid samples runs to the end"
nf=$(grep -c '"vehicle.fuel: fuel' fuel/points.csv)
check "invalid samples are rows with their message ($nf), counted as failed in stats.csv" \
    '[ "$nf" -gt 0 ] && grep -q ",$((40 - nf)),$nf$" fuel/stats.csv && [ "$(tail -n +2 fuel/points.csv | wc -l)" = 40 ]'

# a plan's table files come from its folder and below, as a scenario file's
mkdir -p tabs/in
printf 'M,cx\n0,0.3\n10,0.3\n' > tabs/in/cx.csv
printf 'return { base = { vehicle = { cx_table = "in/cx.csv" } }, grid = { { "vehicle.K", { 3 } } }, outputs = { "range" } }\n' > tabs/ok.lua
"$sj" sweep tabs/ok.lua --out tabs/o1 -q 2> e1
check "a plan reads a table from its own folder: $(head -c 120 e1)" '[ "$(tail -n +2 tabs/o1/points.csv | wc -l)" = 1 ]'
printf 'return { base = { vehicle = { cx_table = "../tabs/in/cx.csv" } }, grid = { { "vehicle.K", { 3 } } } }\n' > tabs/up.lua
"$sj" sweep tabs/up.lua --out tabs/o2 -q 2> e1
check "and not from above it: $(head -c 160 e1)" 'grep -q "reads tables only from its own folder and below" e1 && [ ! -f tabs/o2/points.csv ]'

# plans are sandboxed; point functions run in one Lua state per thread
cat > evil.lua <<'PLAN'
local f = io.open("/etc/passwd")
return { base = "fig7", grid = { { "vehicle.K", { 3 } } } }
PLAN
"$sj" sweep evil.lua --out evil 2> e1
check "a plan file runs in the sandbox (no io): $(head -c 120 e1)" 'grep -q "io" e1 && [ ! -f evil/points.csv ]'
cat > fn.lua <<'PLAN'
local n = 0
return {
  base = "fig5",
  grid = { { "vehicle.K", { 2, 2.5, 3, 3.5 } }, { "start.V", { 1200, 1500 } } },
  outputs = { "range", "calls" },
  run = function(sc, p)
    n = n + 1                      -- per worker state: counts that thread's calls
    local s = sj.simulate(sc).summary
    if p.index == 5 then error("point five fails") end
    return { range = s.range, calls = 0 * n + p["vehicle.K"] }
  end,
}
PLAN
"$sj" sweep fn.lua --out fn1 --threads 1 -q && "$sj" sweep fn.lua --out fn2 --threads 2 -q
check "a point function: 1 and 2 threads (one Lua state each) byte-identical" "same fn1 fn2"
check "a failing point function is a row with its message" 'grep -q "^5,.*point five fails" fn1/points.csv && grep -q "^calls,.*,7,1$" fn1/stats.csv'
# the MPI work queue (when built with MPI and mpirun is there)
if [ "${SKIPJET_MPI:-0}" = 1 ] && command -v mpirun >/dev/null; then
    mpi=(mpirun --oversubscribe --allow-run-as-root)
    # Open MPI leaks at MPI_Finalize, from components it has unloaded, which
    # LeakSanitizer can neither attribute nor suppress: under the sanitizers
    # the MPI runs check memory errors, not leaks (the same code paths'
    # leaks are checked by the runs above)
    if [ "${SKIPJET_SANITIZED:-0}" = 1 ]; then
        export ASAN_OPTIONS="${ASAN_OPTIONS:-}:detect_leaks=0"
        mpi+=(-x ASAN_OPTIONS -x UBSAN_OPTIONS)
    fi
    "${mpi[@]}" -n 3 "$sj" sweep mc.lua --out mpi3 -q 2> mpi.err; ok $? "mpirun -n 3 skipjet sweep"
    check "MPI, 3 ranks: byte-identical to one thread" "same t1 mpi3"
    # big.lua's points, each flown 10 times (the same rows, slower): a run
    # that a SIGINT through mpirun reaches before its end
    cat > slow.lua <<'PLAN'
return {
  base = { mode = "glide", vehicle = { fuel = 0 }, start = { H = 20000, V = 1500 }, output = { dt = 0 } },
  montecarlo = { samples = 3000, seed = 5, dispersions = {
    ["vehicle.K"] = { "normal", 0.05 }, ["vehicle.mass"] = { "normal", 0.01, relative = true } } },
  outputs = { "range", "duration" },
  run = function(sc)
    for _ = 1, 9 do sj.simulate(sc) end
    return sj.simulate(sc)
  end,
}
PLAN
    "${mpi[@]}" -n 2 "$sj" sweep slow.lua --out mpik --chunk 8 2> mpi.err & pid=$!
    started mpik; kill -INT $pid; wait $pid
    check "MPI, interrupted: a checkpoint short of the end" 'grep -q "^complete=0$" mpik/manifest'
    "${mpi[@]}" -n 3 "$sj" sweep slow.lua --out mpik -q --resume 2> mpi.err
    check "MPI: interrupted with 2 ranks, resumed with 3: byte-identical" "same big mpik"
    "${mpi[@]}" -n 2 "$sj" sweep mc.lua --out t1 > /dev/null 2> mpi.err
    check "MPI: an existing run without --resume is refused by rank 0" 'grep -q "holds a run already" mpi.err && same t1 t2'
else
    echo "ok $((n += 1)) - MPI work queue # SKIP not built with MPI (or no mpirun)"
fi
tap_done
