#!/bin/bash
# tests/gpu/run.sh [tiny|pairs|check|split|boundaries|walls|kleefsman|boundaries3D|validate|quick|perf|accuracy|compare|stress|features|seedCounts|writers|timeToSolution|scale] — everything that needs the GPU, for one call of the device tool.
#   tiny:     the GPU tests (CPU = GPU per field) and the 1M row of both builds (for a call with ~2 min left);
#   pairs:    the GPU tests, then each pair once against twice (sphSchemes neighbourSearch.pairs) at 1M and 4M, float
#             and double, RK2 and Verlet, the 2D and 3D tutorials' sizes, dummy and mdbc walls, ncu of both rates
#             kernels, and this build against the carried variants (about 4 min);
#   quick:    the tests, the application and bad-input tests on the CUDA backend, the previous build against
#             this one, a small benchmark and the float full runs (about 2 min);
#   perf:     issue 3 (about 8 min): the tests, the comparison, the benchmark tables (seed Tables 3 and 4 for
#             today's hardware), the full tutorial runs in float and double with their difference, ncu, 4M, the
#             CPU rows of this host and the neighbour-search variants;
#   accuracy: issue 4 (about 7 min): the run-time-against-error Pareto front to 100k particles, the 8 m tank at
#             three resolutions to 4 s, both also against the third-order solitary wave, and the seed scheme's points
#             (ACCURACY_DP, ACCURACY_LONG_DP and ACCURACY_NO_SEED=1 shorten it for a call with less time);
#   compare:  a change against earlier builds (build-gpu-variants/*.tar.xz): every build's 3D float 1M (RK2 and
#             Verlet) and 2D 21881 rows, whether each build's library gives this one's results bit for bit, the GPU
#             and application tests, the other builds' float GPU tests, every build's 3D
#             float 4M and double 1M rows, and this build's kernel times (about 3-5 min with 5 variants), and what a
#             scatter would cost a pair-once loop (sphScatterCost);
#   stress:   runStress full on the GPU (STRESS_LIMIT seconds, 540 by default);
#   features: the builds against each other (3D float 1M), the repulsive and dummy boundaries and RK2 and Verlet at
#             1M (issues 18 and 20), the GPU and application tests, the full runs, 4M and double (about 5 min);
#   seedCounts: Scott Russell at the seed's four particle counts with both boundary kinds and both integrators
#             (Eq. 15, the surface at the centres and half a spacing above), then the still tanks to 20 s (issue 18);
#   split:    the rates split over threads a particle from the tutorials' counts to 1M, the tests, the tutorials (about 6 min);
#   check:    the GPU tests, the sampling and forces tests on the device, the tutorials' float runs, RK2 and Verlet, with
#             their function objects and without, and the obstacle tutorial (about 4 min);
#   boundaries: the GPU tests, the wall kinds' tests on the device, repulsive / dummy / mdbc at 1M, the obstacle
#             scene with dummy and mdbc walls, Kleefsman's dam break (SPHERIC test 2) with each kind, mdbc on
#             Lobovsky 3D and the 3D still tank (about 9 min; COST_ONLY=1: the tests and the 1M rows, about 2 min);
#   walls:    the GPU tests, the wall kinds' tests on the device, each wall kind at 1M and the obstacle tutorial with
#             every carried variant beside this build, and ncu of the dummy and mdbc steps (a change of the walls' loops
#             on one card; about 1 min with two builds);
#   kleefsman: Kleefsman et al. (2005)'s dam break against a box (SPHERIC test 2), each wall kind (about 6 min);
#   boundaries3D: issue 18's 3D cases at GPU sizes: Lobovsky at dp 0.005 and 0.0033, the still tank at dp 0.01 to 20 s;
#   validate: the GPU tests, the builds' 1M rows and the tutorials' float RK2 runs as they are (about 4 min);
#   scale:    the largest dam break for the card, 100 steps (issue 20; SCALE_DP, SCALE_LIMIT);
#   writers:  the seed's full runs with time directories written side by side against one writer, what one time
#             directory costs with 1-8 writers (sphWriteCost), the application tests;
#   timeToSolution: the builds at 1M, the kernel times, the full runs without function objects in float and
#             double and with them in float, each integrator, 4M and double 1M rows (issue 20).
# Built on the workstation first (see NOTES.md): build-gpu/{bin,lib}, .gpu-libs and build-gpu-variants are carried. gpu.log and
# results.tgz (everything else, packed again at every section, so a call cut short still returns it) come back.
set -u -o pipefail
cd "$(dirname "$0")/../.." || exit 1
mode=${1:-quick}
OUT=${OUT:-/tmp/sph-gpu-out}
mkdir -p "$OUT"
export LD_LIBRARY_PATH=$PWD/build-gpu/lib:$PWD/.gpu-libs:${LD_LIBRARY_PATH:-}
bin=$PWD/build-gpu/bin
log=$OUT/gpu.log
# The device tool returns at most 8 files: the tables and logs go to $res, packed into $OUT/results.tgz.
res=/tmp/sph-gpu-results
rm -rf "$res" && mkdir -p "$res"
pack() { tar czf "$OUT/results.tgz.part" -C "$res" . && mv "$OUT/results.tgz.part" "$OUT/results.tgz"; }
say() { pack; echo "== $*" | tee -a "$log"; }
trap pack EXIT

say "device"
nvidia-smi --query-gpu=name,memory.total,driver_version,clocks.max.sm --format=csv 2>&1 | tee -a "$log"
nproc | sed 's/^/cpu cores: /' | tee -a "$log"

if [ "$mode" = stress ]; then
  say "stress suite, full lengths, on the GPU (tests/stress/runStress full)"
  # STRESS_LIMIT shortens it for a call shared with another mode; the rows finished by then are in stress.csv.
  SPH_BUILD_DIR=$PWD/build-gpu BACKEND=cuda OUT=$res WORK=/tmp/stress timeout ${STRESS_LIMIT:-540} bash tests/stress/runStress full 2>&1 | tee -a "$log"
  exit 0
fi

gpuTests() {
  say "GPU tests"
  timeout 240 "$bin/sphGpuTests" 2>&1 | tee -a "$log" | grep -E "^\[|position"
}
# appTests [FILTER]: the application tests (or those FILTER names) on the cuda backend.
appTests() {
  say "application and bad-input tests on the cuda backend ${1:-}"
  SPH_TEST_BACKEND=cuda timeout 180 "$bin/sphUnitTests" --gtest_filter="${1:-BadInput.*:Applications.*:Guards.*:FunctionObjects.*:Warnings.*:Probes.*:DummyWall.*:Solids.*:Forces.*}" 2>&1 |
    tee -a "$log" | grep -E "^\[  (PASSED|FAILED)|tests ran|^\[forces\]"
}
# compare runs them after its first rows, so that a call cut short still times the builds.
case $mode in accuracy|compare|features|seedCounts|boundaries3D|kleefsman|writers|timeToSolution) ;; *) gpuTests ;; esac
[ "$mode" = quick ] || [ "$mode" = perf ] && appTests

# bench SECONDS ARGS: one sphBenchmark run within that limit, its table to the log and benchmark.csv.
bench() { local limit=$1; shift
  timeout "$limit" "$bin/sphBenchmark" "$@" -csv "$res/benchmark.csv" 2>&1 | tee -a "$log" | grep -vE "^$"; }
# freshCase SOURCE DEST [BOUNDARY]: a copy of a case without its results (time directories, logs, series,
# particleProperties), with `boundary BOUNDARY;` in its sphSchemes when given.
freshCase() {
  rm -rf "$2" && cp -r "$1" "$2" && rm -rf "$2"/[0-9]* "$2"/log.* "$2"/*.pvd "$2"/constant/particleProperties
  [ -z "${3:-}" ] || sed -i "s/^boundary .*/boundary        $3;/" "$2/system/sphSchemes"
}
sr=tutorials/scottRussellWave2D
db=tutorials/damBreak3D
# -dp giving the seed's particle counts (fluid): 2D 1465, 3300, 5873, 21270; 3D 30976, then 250k, 1M, 4M.
srDp=0.0233,0.0158,0.0117,0.0062
# removeFunctions (etc/RunFunctions): a controlDict without its `functions` (the earlier builds read none; the plain
# solve's time).
SPH_BUILD_DIR=$PWD/build-gpu . etc/RunFunctions
# Full tutorial runs on the GPU in the given precisions (the issue's target: each under a minute).
fullRuns() {
  say "full runs on the GPU"
  for precision in "$@"; do
    for c in scottRussellWave2D:0.0062 damBreak3D:0.0134; do
      name=${c%%:*}; dp=${c##*:}
      run=/tmp/full_${name}_$precision${FULL_INTEGRATOR:+_$FULL_INTEGRATOR}${FULL_PLAIN:+_plain}${FULL_SPLIT:+_split$FULL_SPLIT}
      freshCase tutorials/$name "$run"
      sed -i "s/^precision .*/precision       $precision;/; s/^backend .*/backend         cuda;/" "$run/system/controlDict"
      sed -i "s/^integrator .*/integrator      ${FULL_INTEGRATOR:-rungeKutta2};/" "$run/system/sphSchemes"
      # FULL_PLAIN=1: without the tutorial's function objects (probes every step cost a wait for the device each)
      [ -n "${FULL_PLAIN:-}" ] && removeFunctions "$run/system/controlDict"
      # FULL_SPLIT=N: the rates on N threads a particle instead of the backend's choice
      [ -n "${FULL_SPLIT:-}" ] && echo "neighbourSearch { threadsPerParticle $FULL_SPLIT; }" >> "$run/system/sphSchemes"
      "$bin/sphMakeCase" -case "$run" -dp "$dp" > "$run/log.sphMakeCase" 2>&1
      start=$(date +%s%N)
      # FULL_WRITERS=N: sphSolve -writers N (time directories written at once beside the loop) instead of its choice
      timeout ${FULL_LIMIT:-60} "$bin/sphSolve" -case "$run" ${FULL_WRITERS:+-writers $FULL_WRITERS} > "$run/log.sphSolve" 2>&1; rc=$?
      end=$(date +%s%N)
      echo "full run $name $precision ${FULL_INTEGRATOR:-rungeKutta2}${FULL_PLAIN:+ (no function objects)}${FULL_SPLIT:+ ($FULL_SPLIT threads a particle)}${FULL_WRITERS:+ ($FULL_WRITERS writers)} dp=$dp rc=$rc wall=$(( (end - start) / 1000000 )) ms  $(grep -E '^Particles' "$run/log.sphSolve")" | tee -a "$log"
      grep -E "^(End of run|Mean steps|Wall time)" "$run/log.sphSolve" | tee -a "$log"
      mkdir -p "$res/$(basename "$run")" && cp -r "$run/postProcessing" "$run/log.sphSolve" "$res/$(basename "$run")/" 2>/dev/null
    done
  done
}
# Earlier or alternative builds carried beside this one as build-gpu-variants/NAME.tar.xz (tests/gpu/packVariant):
# the same rows from each and from this build in the same call, so a change is timed against what it replaces on
# the same card.
variants=()
for t in build-gpu-variants/*.tar.xz; do
  [ -e "$t" ] || continue
  d=/tmp/sph-variants/$(basename "$t" .tar.xz)
  rm -rf "$d" && mkdir -p "$d" && tar xJf "$t" -C "$d" && variants+=("$d")
done
compareBase() {
  [ ${#variants[@]} -gt 0 ] || return 0
  say "builds against each other, same call: $*"
  for b in "${variants[@]}" "$PWD/build-gpu"; do
    echo "-- $(basename "$b"): $(cat "$b/VERSION" 2>/dev/null || echo this build)" | tee -a "$log"
    LD_LIBRARY_PATH=$b/lib:$PWD/.gpu-libs timeout 60 "$b/bin/sphBenchmark" "$@" -csv "$res/benchmark_$(basename "$b").csv" 2>&1 |
      tee -a "$log" | grep -vE "^$"
  done
}
# sameResults: the dam-break tutorial (with its probes) to 0.3 s in float through this build's sphSolve on each
# carried variant's library and on this build's, the states and probe records compared byte for byte: a change
# that keeps every sum's order (a launch shape, a loop's schedule) must give the same bits on the device.
sameResults() {
  say "the same results? the dam-break tutorial to 0.3 s, float, each variant's library against this build's"
  local b c name made=/tmp/same-case
  freshCase $db "$made"
  sed -i "s/^endTime .*/endTime         0.3;/; s/^writeInterval .*/writeInterval   0.3;/; s/^backend .*/backend         cuda;/" "$made/system/controlDict"
  "$bin/sphMakeCase" -case "$made" > "$made/log.sphMakeCase" 2>&1
  for b in "${variants[@]}" "$PWD/build-gpu"; do
    name=$(basename "$b") c=/tmp/same-$name
    rm -rf "$c" && cp -r "$made" "$c"
    LD_LIBRARY_PATH=$b/lib:$PWD/.gpu-libs timeout 60 "$bin/sphSolve" -case "$c" > "$c/log.sphSolve" 2>&1
    echo "$name: $(grep -E '^End of run' "$c/log.sphSolve")" | tee -a "$log"
  done
  for b in "${variants[@]}"; do
    name=$(basename "$b")
    for f in 0.3/particles.bin postProcessing/wallPressure/0/p.dat; do
      if cmp -s "/tmp/same-$name/$f" "/tmp/same-build-gpu/$f"; then echo "$name $f: the same bytes"; else echo "$name $f: DIFFERENT"; fi
    done | tee -a "$log"
  done
}
# The other builds' float GPU tests: their CPU = GPU differences beside this build's.
baseTests() {
  for b in "${variants[@]}"; do
    say "float GPU tests of $(basename "$b")"
    SPH_SOURCE_DIR=$PWD LD_LIBRARY_PATH=$b/lib:$PWD/.gpu-libs timeout 60 "$b/bin/sphGpuTests" --gtest_filter='GpuCompare.*Float' 2>&1 |
      tee -a "$log" | grep -E "^\[  (PASSED|FAILED)|position"
  done
}
if [ "$mode" = tiny ]; then   # for a call with about 2 minutes left after the start
  baseTests
  compareBase -case $db -dp 0.00423 -backend cuda -precision float -steps 200
  bench 30 -case $sr -dp 0.0062 -backend cuda -precision float -steps 1000
  exit 0
fi

rtve() { local name=$1 limit=$2; shift 2
  say "run time against error: $name"
  PATH=$bin:$PATH OUT=$res/$name WORK=/tmp/$name timeout "$limit" tutorials/scottRussellWave2D/runTimeVsError \
    -backend cuda -precision float "$@" 2>&1 | tee -a "$log" | grep -v "^gnuplot"; }
# sphError against another solitary-wave theory on runTimeVsError's kept runs (/tmp/NAME), each through a view
# (etc/RunFunctions caseView: its times and surfaces linked, its own sphErrorDict), so the runs' Eq. 13 results stay.
retheory() { local name=$1 theory=$2
  say "$name against the $theory solitary wave"
  for run in /tmp/$name/dp*; do
    case $run in *.vs_finest|*.firstOrder|*.thirdOrder) continue ;; esac
    [ -d "$run/postProcessing/sphSurface" ] || continue
    view=$run.$theory
    caseView "$run" "$view" || continue
    sed -i -E "s/^( *theory +)[A-Za-z]+;/\1$theory;/" "$view/system/sphErrorDict"
    "$bin/sphError" -case "$view" > "$view/log.sphError" 2>&1 &&
      cp "$view/postProcessing/sphError/error.csv" "$res/$name/$(basename "$run").$theory.error.csv"
    grep -E "^Mean" "$view/log.sphError" | sed "s|^|$(basename "$run") $theory: |" | tee -a "$log"
  done
}
kernelTimes() {
  command -v ncu > /dev/null || return 0
  say "where a step's time goes: every kernel of 10 steps (5 warm-up + 5), 3D 1M float ${*:-(default search)}"
  local csv
  csv=$res/ncu_kernels$(basename "${KERNEL_CASE:-}").csv
  timeout 60 ncu --clock-control none --csv --metrics gpu__time_duration.sum --kernel-name-base demangled \
    "$bin/sphBenchmark" -case "${KERNEL_CASE:-$db}" -dp 0.00423 -precision float -backend cuda -steps 5 "$@" > "$csv" 2>&1
  python3 tests/gpu/kernelTimes.py "$csv" 10 2>&1 | tee -a "$log"
}

# ratesLimits TITLE BUILD [ARGS]: ncu of one rates launch of BUILD's library (3D 1M float, the dam-break tutorial):
# its throughputs, occupancy, launch shape, issue stalls and instruction counts into ncu_rates.txt, the key lines
# to the log.
ratesLimits() { local title=$1 b=$2; shift 2
  command -v ncu > /dev/null || return 0
  echo "== ncu rates kernel, $title ($(basename "$b"))" | tee -a "$log" >> "$res/ncu_rates.txt"
  LD_LIBRARY_PATH=$b/lib:$PWD/.gpu-libs timeout 45 ncu --clock-control none --kernel-name-base demangled \
    --kernel-name regex:${RATES_KERNEL:-EvaluateRates} --launch-skip 4 --launch-count 1 --section SpeedOfLight --section Occupancy \
    --section LaunchStats --section WarpStateStats --section InstructionStats --section ComputeWorkloadAnalysis \
    --section MemoryWorkloadAnalysis "$b/bin/sphBenchmark" -case $db -dp 0.00423 -precision float -backend cuda \
    -steps 1 "$@" 2>&1 | grep -vE "^sphBenchmark|^case|^damBreak|^CPU|^End|^$" | tee "$res/ncu_rates.last" >> "$res/ncu_rates.txt"
  grep -E "Throughput|Duration|Registers|Block Size|Achieved Occupancy|Theoretical Occupancy|Warp Cycles Per Issued|Executed Ipc A|Issue Slots Busy|Executed Instructions  |L1/TEX Hit" \
    "$res/ncu_rates.last" | tee -a "$log"
}

# The builds against each other at 1M: the dam-break tutorial without its function objects, which the earlier
# builds do not read ($plain, also for later rows).
plain=/tmp/damBreak3D-plain
compareBuilds() {
  freshCase $db "$plain"
  removeFunctions "$plain/system/controlDict"
  compareBase -case "$plain" -dp 0.00423 -backend cuda -precision float -steps 200
}

if [ "$mode" = pairs ]; then   # after the GPU tests (PairsOnceMatchTheCpu): each pair once against twice, one build
  say "each pair once against twice (the rows of one build, one call): 3D 1M float, RK2 and Verlet"
  bench 60 -case $db -dp 0.00423 -backend cuda -precision float -steps 200 -integrator rungeKutta2,verlet -pairs twice,once
  bench 60 -case $db -dp 0.00266 -backend cuda -precision float -steps 200 -pairs twice,once
  bench 60 -case $db -dp 0.00423 -backend cuda -precision double -steps 200 -integrator rungeKutta2,verlet -pairs twice,once
  bench 60 -case $sr -dp 0.0062 -backend cuda -steps 1000 -pairs twice,once
  bench 60 -case $db -dp 0.0134 -backend cuda -precision float -steps 1000 -pairs twice,once
  for kind in dummy mdbc; do
    c=/tmp/damBreak3D-$kind
    freshCase $db "$c" $kind
    printf 'densityDiffusion deltaSPH;\ndeltaSPHCoeffs { delta 0.1; }\n' >> "$c/system/sphSchemes"
    bench 60 -case "$c" -dp 0.00423 -backend cuda -precision float -steps 200 -pairs twice,once
  done
  bench 60 -case tutorials/damBreakObstacle3D -backend cuda -precision float -steps 2000 -pairs twice,once
  sameResults
  say "each pair once against twice: the dam-break tutorial to 0.3 s, float, the particles side by side"
  for w in twice once; do
    rm -rf /tmp/pairs-$w && cp -r /tmp/same-case /tmp/pairs-$w
    printf 'neighbourSearch { pairs %s; }\n' $w >> /tmp/pairs-$w/system/sphSchemes
    timeout 60 "$bin/sphSolve" -case /tmp/pairs-$w > /tmp/pairs-$w/log.sphSolve 2>&1
    echo "$w: $(grep -E '^Engine' /tmp/pairs-$w/log.sphSolve); $(grep -E '^End of run' /tmp/pairs-$w/log.sphSolve)" | tee -a "$log"
  done
  python3 tests/gpu/compareStates.py /tmp/pairs-twice/0.3/particles.bin /tmp/pairs-once/0.3/particles.bin 2>&1 | tee -a "$log"
  # What float's own rounding does to the same run: twice in double against twice in float.
  rm -rf /tmp/pairs-double && cp -r /tmp/same-case /tmp/pairs-double
  sed -i "s/^precision .*/precision       double;/" /tmp/pairs-double/system/controlDict
  timeout 60 "$bin/sphSolve" -case /tmp/pairs-double > /tmp/pairs-double/log.sphSolve 2>&1
  echo "double: $(grep -E '^End of run' /tmp/pairs-double/log.sphSolve)" | tee -a "$log"
  python3 tests/gpu/compareStates.py /tmp/pairs-double/0.3/particles.bin /tmp/pairs-twice/0.3/particles.bin 2>&1 | tee -a "$log"
  compareBase -case $db -dp 0.00423 -backend cuda -precision float -steps 200
  ratesLimits "each pair twice" "$PWD/build-gpu"
  RATES_KERNEL=PairOnceRates ratesLimits "each pair once" "$PWD/build-gpu" -pairs once
  kernelTimes -pairs once
  say "done (pairs)"
  exit 0
fi

if [ "$mode" = check ]; then   # the GPU tests (above), the sampling and forces tests on the device, the tutorials as they are
  appTests 'Forces.*:Probes.*:FunctionObjects.*:DummyWall.*'
  say "the tutorials as they are (with their function objects), float, RK2 and Verlet"
  fullRuns float
  FULL_INTEGRATOR=verlet fullRuns float
  say "the obstacle tutorial as it ships (the building's force, its probes and gauges) and without them, float"
  for plainRun in "" 1; do
    obs=/tmp/damBreakObstacle3D${plainRun:+_plain} && freshCase tutorials/damBreakObstacle3D "$obs"
    sed -i "s/^backend .*/backend         cuda;/" "$obs/system/controlDict"
    [ -n "$plainRun" ] && removeFunctions "$obs/system/controlDict"
    "$bin/sphMakeCase" -case "$obs" > "$obs/log.sphMakeCase" 2>&1
    start=$(date +%s%N); timeout 120 "$bin/sphSolve" -case "$obs" > "$obs/log.sphSolve" 2>&1; rc=$?; end=$(date +%s%N)
    echo "obstacle tutorial${plainRun:+ (no function objects)} rc=$rc wall=$(( (end - start) / 1000000 )) ms" | tee -a "$log"
    grep -E "^(Wall time|Function objects)" "$obs/log.sphSolve" | tee -a "$log"
    mkdir -p "$res/$(basename "$obs")" && cp -r "$obs/postProcessing" "$obs/log.sphSolve" "$res/$(basename "$obs")/" 2>/dev/null
  done
  say "the tutorials without function objects, float, RK2 and Verlet"
  FULL_PLAIN=1 fullRuns float
  FULL_PLAIN=1 FULL_INTEGRATOR=verlet fullRuns float
  exit 0
fi

# split: the rates split over 1, 2, 4 (and 8) threads a particle (backends' max2IntoSplit) from the tutorials' counts
# to 1M, each integrator, float; the GPU tests (small scenes: split by the backend's choice against the CPU's whole
# particles), the sampling and forces tests on the device, and the tutorials on one thread a particle and on the
# backend's choice, with their function objects and without (about 6 min).
if [ "$mode" = split ]; then
  say "threads per particle: the tutorials' counts to 1M, float, RK2 and Verlet"
  bench 60 -case $sr -dp 0.0062 -backend cuda -precision float -integrator rungeKutta2,verlet -threadsPerParticle 1,2,4,8 -steps 2000
  bench 60 -case $db -dp 0.0134 -backend cuda -precision float -integrator rungeKutta2,verlet -threadsPerParticle 1,2,4,8 -steps 2000
  bench 60 -case $db -dp 0.0106,0.0085 -backend cuda -precision float -integrator rungeKutta2 -threadsPerParticle 0,1,2,4 -steps 1000
  bench 60 -case $db -dp 0.00672 -backend cuda -precision float -integrator rungeKutta2,verlet -threadsPerParticle 1,2 -steps 500
  bench 60 -case $db -dp 0.00423 -backend cuda -precision float -integrator rungeKutta2 -threadsPerParticle 0,1,2 -steps 200
  gpuTests
  appTests 'Forces.*:Probes.*:FunctionObjects.*:DummyWall.*:SplitRates.*'
  say "the tutorials as they are (with their function objects), float, RK2 and Verlet: one thread a particle, the backend's split"
  FULL_SPLIT=1 fullRuns float
  FULL_SPLIT=1 FULL_INTEGRATOR=verlet fullRuns float
  fullRuns float
  FULL_INTEGRATOR=verlet fullRuns float
  say "the tutorials without their function objects, the backend's split"
  FULL_PLAIN=1 fullRuns float
  FULL_PLAIN=1 FULL_INTEGRATOR=verlet fullRuns float
  say "done (split)"
  exit 0
fi

if [ "$mode" = validate ]; then   # a call with about 4 minutes: the GPU tests, the builds at 1M, the tutorials as they are
  compareBuilds
  say "the tutorials as they are (with their function objects), float, RK2"
  fullRuns float
  exit 0
fi

# scatterCost: what a rates loop that evaluates each pair once would pay for its scatter (sphScatterCost, NOTES).
scatterCost() {
  [ -x "$bin/sphScatterCost" ] || return 0
  say "each pair once: the scatter's cost on a lattice (sphScatterCost 100 159)"
  timeout 60 "$bin/sphScatterCost" 100 159 2>&1 | tee -a "$log" "$res/scatterCost.txt"
}
if [ "$mode" = compare ]; then   # the target's row and the launch-bound 2D row first
  compareBase -case $db -dp 0.00423 -backend cuda -precision float -steps 200
  compareBase -case $sr -dp 0.0062 -backend cuda -steps 1000
  compareBase -case $db -dp 0.00423 -backend cuda -precision float -steps 200 -integrator verlet
  sameResults
  scatterCost
  gpuTests
  appTests
  baseTests
  compareBase -case $db -dp 0.00266 -backend cuda -precision float -steps 200
  compareBase -case $db -dp 0.00423 -backend cuda -precision double -steps 200
  for b in "${variants[@]}" "$PWD/build-gpu"; do ratesLimits "the tutorial's search" "$b"; done
  kernelTimes
  say "done (compare)"
  exit 0
fi

# seedCounts: issue 18's Scott Russell table (Eq. 15 at the seed's particle counts, both boundary kinds, both
# integrators; the surface as the particles' centres and as half a spacing above them), then the time-to-solution
# table's double rows (issue 20).
if [ "$mode" = seedCounts ]; then
  say "Scott Russell at the seed's counts: boundary x integrator x dp, Eq. 15 over [0.5, 2.15] and [1.5, 2.15] s"
  for integrator in ${SEED_INTEGRATORS:-rungeKutta2 verlet}; do
    for b in repulsive dummy; do
      for dp in ${SEED_DP:-0.0233 0.0158 0.0117 0.0062}; do
        run=/tmp/seed_${b}_${integrator}_$dp
        freshCase $sr "$run" $b
        sed -i "s/^backend .*/backend         cuda;/; s/^precision .*/precision       float;/" "$run/system/controlDict"
        sed -i "s/^integrator .*/integrator      $integrator;/" "$run/system/sphSchemes"
        sed -i "s/min (-0.05 -0.05)/min (-0.1 -0.1)/; s/max (4.05 0.8)/max (4.1 0.8)/" "$run/system/sphMakeCaseDict"
        "$bin/sphMakeCase" -case "$run" -dp "$dp" > "$run/log.sphMakeCase" 2>&1 || { tail -3 "$run/log.sphMakeCase" | tee -a "$log"; continue; }
        start=$(date +%s%N)
        timeout ${SEED_LIMIT:-60} "$bin/sphSolve" -case "$run" > "$run/log.sphSolve" 2>&1; rc=$?
        wall=$(( ($(date +%s%N) - start) / 1000000 ))
        "$bin/sphSurface" -case "$run" > "$run/log.sphSurface" 2>&1
        row="seed $b $integrator dp=$dp rc=$rc wall=${wall} ms $(grep -m1 -E '^Particles' "$run/log.sphSolve" | sed 's/  */ /g')"
        for offset in 0 halfSpacing; do
          sed -i -E "s/^( *heightOffset +)[^;]*;/\1$offset;/" "$run/system/sphErrorDict"
          "$bin/sphError" -case "$run" > "$run/log.sphError.$offset" 2>&1
          cp "$run/postProcessing/sphError/error.csv" "$res/seed_${b}_${integrator}_${dp}_$offset.error.csv" 2>/dev/null
          row="$row | offset $offset: $(python3 tests/validation/errorWindows.py "$run/postProcessing/sphError/error.csv" 2>&1 | sed -E 's/Eq. 15 mean over //; s/ \([0-9]+ times\)//' | tr '\n' ' ')"
        done
        grep -A2 "guard failed" "$run/log.sphSolve" | tee -a "$log"
        echo "$row" | tee -a "$log"
        cp "$run/log.sphSolve" "$res/log.sphSolve.seed_${b}_${integrator}_$dp"
      done
    done
  done
  say "Lobovsky et al. (2014) in 2D at dp 0.005 and 0.0025, the still tanks to 20 s (2D dp 0.01, 3D dp 0.02), both kinds"
  for dp in 0.005 0.0025; do
    SPH_BUILD_DIR=$PWD/build-gpu BACKEND=cuda PY=python3 OUT=$res/boundaries/lobovsky$dp LOBOVSKY_DP=$dp timeout 150 \
      bash tests/validation/runBoundaries lobovsky2D 2>&1 | tee -a "$log"
  done
  SPH_BUILD_DIR=$PWD/build-gpu BACKEND=cuda PY=python3 OUT=$res/boundaries STILL_END=${STILL_END:-20} timeout 300 \
    bash tests/validation/runBoundaries stillTank2D stillTank3D 2>&1 | tee -a "$log"
  say "done (seedCounts)"
  exit 0
fi

# boundaries3D: issue 18's 3D cases at GPU sizes: Lobovsky et al. (2014) at dp 0.005 (216k fluid) and 0.0033 (745k),
# each kind (and the dummy walls' no slip at 0.005), then the still tank at dp 0.01 (16000 fluid) to 20 s (about 5 min
# in all on an H200, 2026-12-24: NOTES "Repulsive against dummy walls").
if [ "$mode" = boundaries3D ]; then
  say "Lobovsky et al. (2014) in 3D at dp 0.005 and 0.0033, the still tank 3D at dp 0.01 to 20 s"
  for v in "0.005 repulsive -" "0.005 dummy -" "0.005 dummy noSlip" "0.0033 repulsive -" "0.0033 dummy -"; do
    set -- $v
    slip=$3; [ "$slip" = - ] && slip=
    SLIP=$slip SPH_BUILD_DIR=$PWD/build-gpu BACKEND=cuda PY=python3 OUT=$res/boundaries3D/lobovsky$1 BOUNDARIES=$2 \
      LOBOVSKY3D_DP=$1 timeout 170 bash tests/validation/runBoundaries lobovsky3D 2>&1 | tee -a "$log"
  done
  SPH_BUILD_DIR=$PWD/build-gpu BACKEND=cuda PY=python3 OUT=$res/boundaries3D STILL_END=20 STILL3D_DP=0.01 timeout 300 \
    bash tests/validation/runBoundaries stillTank3D 2>&1 | tee -a "$log"
  say "done (boundaries3D)"
  exit 0
fi

# timeToSolution: issue 20's GPU rows: the builds against each other at 1M (the rates kernel without the body loop),
# where the step's time goes, the full runs without function objects (float) and in double, each integrator, and
# with them in float (each run's log says how its wall time divides between steps, writing and function objects).
# writers: the time directories written several at once beside the loop (sphSolve -writers) against one writer, the
# seed's full runs in float with both integrators, without and with their function objects, then the application tests.
if [ "$mode" = writers ]; then
  for plain in 1 ""; do
    for writers in 1 ""; do
      FULL_PLAIN=$plain FULL_WRITERS=$writers fullRuns float
      FULL_PLAIN=$plain FULL_WRITERS=$writers FULL_INTEGRATOR=verlet fullRuns float
    done
  done
  say "what one time directory of the dam break in flow costs, writers side by side (sphWriteCost)"
  "$bin/sphWriteCost" -case /tmp/full_damBreak3D_float_verlet -time 2 -csv "$res/writeCost.csv" 2>&1 | tee -a "$log"
  appTests
  say "done (writers)"
  exit 0
fi
if [ "$mode" = timeToSolution ]; then
  compareBuilds
  gpuTests
  appTests 'Forces.*:DummyWall.*'
  say "the tutorials as they are (with their function objects), float"
  fullRuns float
  FULL_INTEGRATOR=verlet fullRuns float
  say "time to solution: the full runs without function objects, float, then double"
  FULL_PLAIN=1 fullRuns float
  FULL_PLAIN=1 FULL_INTEGRATOR=verlet fullRuns float
  bench 60 -case "$plain" -dp 0.00423 -backend cuda -precision float -steps 200 -integrator verlet
  bench 60 -case "$plain" -dp 0.00266 -backend cuda -precision float -steps 200 -integrator rungeKutta2,verlet
  bench 60 -case "$plain" -dp 0.00423 -backend cuda -precision double -steps 200 -integrator rungeKutta2,verlet
  FULL_PLAIN=1 FULL_LIMIT=150 fullRuns double
  FULL_PLAIN=1 FULL_LIMIT=150 FULL_INTEGRATOR=verlet fullRuns double
  kernelTimes
  say "done (timeToSolution)"
  exit 0
fi

# scale: issue 20's largest dam break for the card (target >= 400M particles, <= 150 B a particle), float, RK2, 100
# steps after 5, the set-up's time and host memory in sphBenchmark's lines; SCALE_DP (default 0.000572: about 400M
# fluid) and SCALE_LIMIT (s, default 480) for a card or a call with less room.
if [ "$mode" = scale ]; then
  say "scale: the dam break at dp ${SCALE_DP:-0.000572}, float, RK2, 100 steps"
  freshCase $db "$plain"
  removeFunctions "$plain/system/controlDict"
  nvidia-smi --query-gpu=memory.used,memory.total --format=csv | tee -a "$log"
  start=$(date +%s)
  # Support-wide cells (SCALE_CPS, default 1): half-support ones would be 3.2e9 at 412M particles in this domain,
  # past what a cell index holds (CellGrid refuses them), and their cellStart alone 31 B a particle.
  bench "${SCALE_LIMIT:-480}" -case "$plain" -dp "${SCALE_DP:-0.000572}" -backend cuda -precision float -steps 100 \
    -cellsPerSupport "${SCALE_CPS:-1}"
  echo "scale: rc $? after $(( $(date +%s) - start )) s" | tee -a "$log"
  say "done (scale)"
  exit 0
fi

# kleefsman: Kleefsman et al. (2005)'s dam break against a box (SPHERIC test 2) to 6 s, each wall kind at dp 0.02
# (82k fluid), then the dummy walls and mdbc at KLEEFSMAN_FINE (default 0.0133: 280k fluid); KLEEFSMAN_RUNS replaces
# that list ("DP KIND..." items, ";" between them), KLEEFSMAN_WALL the tank's height (runBoundaries), KLEEFSMAN_LIMIT
# each item's seconds (200).
# Where a run stops on a guard, its last good state's fluid outside the tank's walls is counted.
outside() {
  python3 - "$1" <<'PY'
import sys, os
sys.path.insert(0, "etc/python")
import sphState, numpy as np
case = sys.argv[1]
times = sphState.timeDirectories(case)
s = sphState.read(os.path.join(times[-1][1], "particles.bin"))
x = s.position
out = (x[:, 0] < 0) | (x[:, 0] > 3.22) | (x[:, 1] < 0) | (x[:, 1] > 1)
print("last good state t = %.4f s: %d fluid particles, %d outside the tank's walls (x 0-3.22, y 0-1), %d above z = 1 m"
      % (s.time, len(x), int(out.sum()), int((x[:, 2] > 1).sum())))
for i in np.nonzero(out)[0][:10]:
    print("  outside: id %d position (%.4f %.4f %.4f) velocity (%.3f %.3f %.3f)" % ((s.fluidId[i],) + tuple(x[i]) + tuple(s.velocity[i])))
PY
}
if [ "$mode" = kleefsman ]; then
  IFS=';' read -ra runs <<< "${KLEEFSMAN_RUNS:-0.02 dummy mdbc repulsive;${KLEEFSMAN_FINE:-0.0133} dummy;${KLEEFSMAN_FINE:-0.0133} mdbc}"
  for v in "${runs[@]}"; do
    set -- $v; dp=$1; shift
    say "Kleefsman et al. (2005), SPHERIC test 2, dp $dp to 6 s: $*"
    SPH_BUILD_DIR=$PWD/build-gpu BACKEND=cuda PY=python3 OUT=/tmp/kleefsman/$dp BOUNDARIES="$*" KLEEFSMAN_DP=$dp \
      timeout "${KLEEFSMAN_LIMIT:-200}" bash tests/validation/runBoundaries kleefsman3D 2>&1 | tee -a "$log"
    for k in "$@"; do
      c=/tmp/kleefsman/$dp/kleefsman3D${KLEEFSMAN_WALL:+-wall$KLEEFSMAN_WALL}-$k
      grep -q "guard failed" "$c/log.sphSolve" 2>/dev/null && outside "$c" 2>&1 | tee -a "$log"
    done
    for f in /tmp/kleefsman/$dp/*.txt /tmp/kleefsman/$dp/*.csv; do
      [ -e "$f" ] && mkdir -p "$res/kleefsman" && cp "$f" "$res/kleefsman/$dp-$(basename "$f")"
    done
    # Each run's records and log as a file of its own in $OUT (five of the eight files a call returns), so that
    # kleefsman.py can draw them on the workstation (no gnuplot on the GPU machine).
    for k in "$@"; do
      n=kleefsman3D${KLEEFSMAN_WALL:+-wall$KLEEFSMAN_WALL}-$k
      [ -d "/tmp/kleefsman/$dp/$n/postProcessing" ] && tar cJf "$OUT/kleefsman-$dp-$n.tar.xz" \
        -C "/tmp/kleefsman/$dp" "$n/postProcessing" "$n/log.sphSolve"
    done
  done
  say "done (kleefsman)"
  exit 0
fi

if [ "$mode" = walls ]; then   # after the GPU tests: the walls' loops against the carried variants, one card
  appTests "MdbcWall.*:DummyWall.*"
  say "the walls' cost at 1M fluid, float, RK2, 200 steps: each carried variant (tests/gpu/packVariant) and this build"
  for kind in repulsive dummy mdbc; do
    c=/tmp/damBreak3D-$kind
    freshCase $db "$c" $kind
    # mdbc needs a density diffusion (NOTES), so its cost as a user runs it includes delta-SPH.
    [ $kind = mdbc ] && printf 'densityDiffusion deltaSPH;\ndeltaSPHCoeffs { delta 0.1; }\n' >> "$c/system/sphSchemes"
    compareBase -case "$c" -dp 0.00423 -backend cuda -precision float -steps 200
  done
  say "the obstacle tutorial as it ships (dummy walls, 26896 wall particles to 9900 fluid), 2000 steps"
  compareBase -case tutorials/damBreakObstacle3D -backend cuda -precision float -steps 2000
  say "repulsive walls with delta-SPH at 1M: the like-for-like cost of mdbc, which needs the diffusion"
  printf 'densityDiffusion deltaSPH;\ndeltaSPHCoeffs { delta 0.1; }\n' >> /tmp/damBreak3D-repulsive/system/sphSchemes
  compareBase -case /tmp/damBreak3D-repulsive -dp 0.00423 -backend cuda -precision float -steps 200
  # Where each wall kind's step goes (ncu, this build).
  for kind in dummy mdbc; do KERNEL_CASE=/tmp/damBreak3D-$kind kernelTimes; done
  say "done (walls)"
  exit 0
fi

if [ "$mode" = boundaries ]; then   # after the GPU tests (GpuSchemes: every boundary kind CPU = GPU): issue 18's cost at 1M
  appTests "MdbcWall.*:DummyWall.*"
  say "boundaries at 1M fluid, float, RK2, 200 steps: repulsive (the tutorial), dummy and mdbc (the same case)"
  bench 60 -case $db -dp 0.00423 -backend cuda -precision float -steps 200
  for kind in dummy mdbc; do
    c=/tmp/damBreak3D-$kind
    freshCase $db "$c" $kind
    bench 60 -case "$c" -dp 0.00423 -backend cuda -precision float -steps 200
  done
  # mdbc needs a density diffusion (NOTES), so its cost as a user runs it includes delta-SPH.
  printf 'densityDiffusion deltaSPH;\ndeltaSPHCoeffs { delta 0.1; }\n' >> "$c/system/sphSchemes"
  bench 60 -case "$c" -dp 0.00423 -backend cuda -precision float -steps 200
  # Carried variants (tests/gpu/packVariant) against this build on the same mdbc case, twice (the rows' noise).
  compareBase -case "$c" -dp 0.00423 -backend cuda -precision float -steps 200
  compareBase -case "$c" -dp 0.00423 -backend cuda -precision float -steps 200
  [ -n "${COST_ONLY:-}" ] && { say "done (boundaries: COST_ONLY, the tests and the 1M rows)"; exit 0; }
  say "the obstacle tutorial's scene (dummy walls as it ships, and mdbc), float, RK2, 2000 steps"
  obs=tutorials/damBreakObstacle3D
  bench 60 -case $obs -backend cuda -precision float -steps 2000
  c=/tmp/obstacle-mdbc
  freshCase $obs "$c" mdbc
  sed -i "s/dummyCoeffs/mdbcCoeffs/" "$c/system/sphSchemes"
  bench 60 -case "$c" -backend cuda -precision float -steps 2000
  # The cases' time directories stay in /tmp; their tables, CSVs and plots are copied into the results.
  keep() { mkdir -p "$res/boundaries" && cp /tmp/boundaries/*.txt /tmp/boundaries/*.csv /tmp/boundaries/*.png /tmp/boundaries/*.dat "$res/boundaries/" 2>/dev/null; }
  say "Kleefsman et al. (2005)'s dam break against a box (SPHERIC test 2) at dp 0.02 to 6 s, each wall kind"
  SPH_BUILD_DIR=$PWD/build-gpu BACKEND=cuda PY=python3 OUT=/tmp/boundaries BOUNDARIES="dummy mdbc repulsive" \
    KLEEFSMAN_DP=0.02 KLEEFSMAN_PNG=1 timeout 200 bash tests/validation/runBoundaries kleefsman3D 2>&1 | tee -a "$log"
  keep
  say "mdbc (with delta-SPH 0.1, which it needs) on Lobovsky 3D at dp 0.005 and the still tank 3D at dp 0.01 to 20 s"
  SPH_BUILD_DIR=$PWD/build-gpu BACKEND=cuda PY=python3 OUT=/tmp/boundaries BOUNDARIES=mdbc LOBOVSKY3D_DP=0.005 \
    timeout 100 bash tests/validation/runBoundaries lobovsky3D 2>&1 | tee -a "$log"
  SPH_BUILD_DIR=$PWD/build-gpu BACKEND=cuda PY=python3 OUT=/tmp/boundaries BOUNDARIES=mdbc DELTA=0.1 STILL_END=20 \
    STILL3D_DP=0.01 timeout 130 bash tests/validation/runBoundaries stillTank3D 2>&1 | tee -a "$log"
  keep
  say "done (boundaries)"
  exit 0
fi

if [ "$mode" = features ]; then
  compareBuilds
  say "boundaries at 1M fluid, float, 200 steps: repulsive (the tutorial) against dummy (the same case)"
  dummy=/tmp/damBreak3D-dummy
  freshCase $db "$dummy" dummy
  bench 60 -case $db -dp 0.00423 -backend cuda -precision float -steps 200
  bench 60 -case "$dummy" -dp 0.00423 -backend cuda -precision float -steps 200
  say "integrators at 1M fluid, float, 200 steps"
  bench 60 -case $db -dp 0.00423 -backend cuda -precision float -steps 200 -integrator rungeKutta2,verlet
  fullRuns float
  FULL_INTEGRATOR=verlet fullRuns float
  gpuTests
  appTests
  bench 60 -case $db -dp 0.00266 -backend cuda -precision float -steps 200 -integrator rungeKutta2,verlet
  bench 60 -case $db -dp 0.00423 -backend cuda -precision double -steps 200 -integrator rungeKutta2,verlet
  bench 60 -case "$dummy" -dp 0.00266 -backend cuda -precision float -steps 200
  say "done (features)"
  exit 0
fi

if [ "$mode" = accuracy ]; then
  # Run time against error in the 4 m tank, 1465 to 100k particles (issue 4's Pareto front), then the seed
  # scheme, then the 8 m tank where the wave leaves its tail behind before it is compared (to 4 s).
  rtve rtve 170 -dp "${ACCURACY_DP:-0.0233 0.0158 0.0117 0.0062 0.0045 0.0029}" -scheme deltaSPH
  retheory rtve thirdOrder
  rtve rtveLong 240 -dp "${ACCURACY_LONG_DP:-0.005 0.0035 0.0025}" -scheme deltaSPH -length 8 -endTime 4 -writeInterval 0.1
  retheory rtveLong thirdOrder
  [ -n "${ACCURACY_NO_SEED:-}" ] || rtve rtveSeed 60 -dp "0.0117 0.0045" -scheme seed
  say "done (accuracy)"
  exit 0
fi

compareBase -case $db -dp 0.00423 -backend cuda -precision float -cellsPerSupport 1,2 -chunk 1,32 -steps 300
if [ "$mode" = quick ]; then
  say "benchmark (quick)"
  bench 30 -case $sr -dp 0.0233,0.0062 -backend cuda -steps 500
  bench 60 -case $db -dp 0.0134,0.00423 -backend cuda -steps 200
  fullRuns float
  exit 0
fi

# perf, ordered by what matters most, so that a call cut short by its limit still returns the first parts:
# the tables, the targets' full runs, what bounds the rates kernel, 4M; then the rest.
say "benchmark: GPU, 1000 steps, the default neighbour search (cells of h, chunk 32)"
bench 40 -case $sr -dp $srDp -backend cuda -steps 1000
bench 60 -case $db -dp 0.0134,0.00669,0.00423 -backend cuda -steps 1000

fullRuns float
cp /tmp/full_scottRussellWave2D_float/log.sphSolve "$res/log.sphSolve.scottRussell.float" 2>/dev/null

say "ncu: the rates kernel's limits, 3D 1M float (cells of 2h, plain loop; the default: cells of h, chunk 32)"
ratesLimits "cellsPerSupport 1, chunk 1" "$PWD/build-gpu" -cellsPerSupport 1 -chunk 1
ratesLimits "cellsPerSupport 2, chunk 32" "$PWD/build-gpu" -cellsPerSupport 2 -chunk 32

kernelTimes

say "benchmark: GPU, 4M particles, 200 steps"
bench 50 -case $db -dp 0.00266 -backend cuda -steps 200

fullRuns double
for name in scottRussellWave2D damBreak3D; do
  last=$(ls -d /tmp/full_${name}_double/[0-9]* | sort -g | tail -1 | xargs basename)
  say "float against double, $name at $last"
  python3 tests/gpu/compareStates.py /tmp/full_${name}_float/$last/particles.bin /tmp/full_${name}_double/$last/particles.bin 2>&1 | tee -a "$log"
done

say "benchmark: CPU on this machine, 1 core and all cores"
bench 25 -case $sr -dp 0.0233,0.0062 -backend cpu -threads 1,$(nproc) -steps 50
bench 30 -case $db -dp 0.0134,0.00669 -backend cpu -precision float -threads 1,$(nproc) -steps 5

say "neighbour-search variants: cells of 2h or h (cps 1, 2), chunk 1 (the plain loop), 8, 16 and 32 (the default)"
bench 20 -case $sr -dp 0.0062 -backend cuda -precision float -cellsPerSupport 1,2 -chunk 1,32 -steps 1000
bench 40 -case $db -dp 0.00423 -backend cuda -precision float -cellsPerSupport 2 -chunk 8,16 -steps 300

say "done (perf)"
