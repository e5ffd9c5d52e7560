#!/usr/bin/env bash
# Decomposed runs against the serial run: each tutorial, shortened, on 1, 2 and 3 processes (oversubscribed where
# the machine has fewer cores) must write the serial run's state, since every fluid particle sums over the same
# neighbours in the same order whichever process holds it, and every parallel loop computes an index with one
# compiled copy of its body (core/ParallelLoops.hpp): to the bit (DESIGN.md section 8), and its function objects
# must record the serial run's samples (sameSamples). Then a process is killed
# mid-run: the job must stop with the last written time whole, and a restart from it on another number of
# processes must end as the run that was never killed.
#   testDecomposed.sh BIN SOURCE [TUTORIAL ...]     (BIN: sluice, sluiceParticles, compareTimes)
set -euo pipefail
bin=$1 src=$2
shift 2
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAILED: $*"; exit 1; }

# The end time of each shortened tutorial: some tens of advection steps, written twice (floatingBox2D: until its
# falling box is in the water).
declare -A endTime=(
  [damBreak2D]=0.03 [damBreak3D]=0.03 [damBreakObstacle3D]=0.02 [floatingBox2D]=0.1 [floatingBox3D]=0.03
  [hydrostaticTank2D]=0.2 [rotatingPaddle3D]=0.01 [sloshingTank2D]=0.03 [sloshingTankFrame2D]=0.03
  [taylorGreen2D]=0.05 [waveFlume2D]=0.04)
# The process counts of each tutorial: floatingBox2D also on 4, whose cuts (at x = 0.2, 0.4 and 0.6 m of its tank)
# pass through both bodies, so that each body's load is a sum over two processes.
declare -A counts=([floatingBox2D]="1 2 3 4")
tutorials=("$@")
[ ${#tutorials[@]} -gt 0 ] || tutorials=(damBreak2D damBreak3D damBreakObstacle3D floatingBox2D floatingBox3D
                                         hydrostaticTank2D rotatingPaddle3D sloshingTank2D sloshingTankFrame2D
                                         taylorGreen2D waveFlume2D)

# prepare TUTORIAL DIR END [INTERVAL]: the tutorial's case files with its particles, ending at END, writing every
# INTERVAL (default END/2). floatingBox3D, as no tutorial has a floating body in 3-D: damBreak3D with a box floating
# and turning in its column, which the cuts between the processes pass through.
prepare() {
  mkdir -p "$2"
  local from=$1
  [ "$1" = floatingBox3D ] && from=damBreak3D
  cp -r "$src/tutorials/$from/system" "$src/tutorials/$from/constant" "$2"   # not the times of a run in the source tree
  if [ "$1" = floatingBox3D ]; then
    echo "  - { type: box, wall: box, min: [0.1, 0.15, 0.25], max: [0.2, 0.25, 0.35] }" >> "$2/system/particleDict"
    echo "  box: { floating: { density: 500, angularVelocity: [0.5, 0.3, 0] } }" >> "$2/constant/physicalProperties"
  fi
  (cd "$2" && "$bin/sluiceParticles" > log.sluiceParticles)
  sed -i -e "s/^endTime:.*/endTime: $3/" -e "s/^writeInterval:.*/writeInterval: ${4:-$(awk "BEGIN { print $3 / 2 }")}/" \
         -e "s/^writeControl:.*/writeControl: adjustableRunTime/" -e "s/^purgeWrite:.*/purgeWrite: 0/" "$2/system/controlDict"
}
latest() { "$bin/sluiceListTimes" -case "$1" | tail -1; }
same() { "$bin/compareTimes" -tolerance 0 "$@"; }
dimension() { grep -q "^dimension: *3" "$1/constant/physicalProperties" && echo 3 || echo 2; }
# sameSamples A B: the function objects' CSV files under two cases' postProcessing/ hold the same samples: the same
# files, headers and times, and each value within two units of the 9th printed digit of its column's largest
# magnitude, 2e-8 of it (or 2e-12, for a column that is round-off about zero, such as a turning body's centroid
# velocity), NaN where NaN. A decomposed run samples on the root from the particles gathered there, whose storage
# order differs from the serial run's, so that a sum over particles adds the same terms in another order:
# round-off, seen through 9 printed digits.
sameSamples() {
  local a=$1/postProcessing b=$2/postProcessing f
  [ "$(cd "$a" 2> /dev/null && find . -name '*.csv' | sort)" = "$(cd "$b" 2> /dev/null && find . -name '*.csv' | sort)" ] ||
    { echo "not the same function-object files in $a and $b"; return 1; }
  for f in $(cd "$a" 2> /dev/null && find . -name '*.csv'); do
    awk -F, -v other="$b/$f" -v name="$f" '
      function fail(why) { print name ": " why; bad = 1; exit 1 }
      function magnitude(x) { return x < 0 ? -x : x }
      { if ((getline line < other) <= 0) fail("fewer rows in the decomposed run") }
      /^#/ || NR == 1 || $0 !~ /^[-0-9.]/ { if ($0 != line) fail("line " NR " differs: " $0 " / " line); next }
      { m = split(line, o, ",")
        if (m != NF) fail("row " NR " has " m " values, not " NF)
        for (k = 1; k <= NF; ++k) {
          if (($k ~ /nan/) != (o[k] ~ /nan/)) fail("row " NR ": " $k " against " o[k])
          x[NR, k] = $k + 0; y[NR, k] = o[k] + 0
          if (magnitude($k + 0) > scale[k]) scale[k] = magnitude($k + 0)
        }
        rows[++n] = NR; columns = NF }
      END { if (bad) exit 1
            if ((getline line < other) > 0) fail("more rows in the decomposed run")
            for (r = 1; r <= n; ++r) for (k = 1; k <= columns; ++k)
              if (magnitude(x[rows[r], k] - y[rows[r], k]) > 2e-8 * (scale[k] > 1e-4 ? scale[k] : 1e-4))
                fail("row " rows[r] ", column " k ": " x[rows[r], k] " against " y[rows[r], k]) }' "$a/$f" || return 1
  done
}
# A deadlock fails the test in minutes, not at the CTest timeout.
decomposed() { local n=$1 dir=$2; shift 2; timeout 300 mpirun -np "$n" "$bin/sluice" -parallel -threads 1 -case "$dir" "$@" > "$dir/log.np$n" 2>&1; }

for t in "${tutorials[@]}"; do
  dir=$work/$t
  prepare "$t" "$dir/serial" "${endTime[$t]}"
  for n in ${counts[$t]:-1 2 3}; do cp -r "$dir/serial" "$dir/np$n"; done
  "$bin/sluice" -case "$dir/serial" -threads 2 > "$dir/serial/log.sluice" 2>&1 || fail "$t: the serial run: $(tail -1 "$dir/serial/log.sluice")"
  time=$(latest "$dir/serial")
  for n in ${counts[$t]:-1 2 3}; do
    decomposed "$n" "$dir/np$n" || fail "$t on $n processes: $(tail -3 "$dir/np$n/log.np$n")"
    echo "$t, $n process(es), time $time:"
    same -dimension "$(dimension "$dir/serial")" -a "$dir/serial/$time" -b "$dir/np$n/$time" ||
      fail "$t on $n processes differs from the serial run"
    sameSamples "$dir/serial" "$dir/np$n" || fail "$t on $n processes: its function objects differ from the serial run's"
  done
done

# Killed: one of two processes, once a time after the start is written. The job must stop; its last time must be
# whole (the straight run's state), and three processes restarting from it must end as the straight
# run, repartitioning on the way (a tolerance of 0.2 % makes the flow's migrations trigger it).
k=$work/killed
prepare damBreak2D "$k/straight" 0.06 0.01
cp -r "$k/straight" "$k/run"
echo "imbalanceTolerance: 0.002" > "$k/run/system/decomposeParDict"
"$bin/sluice" -case "$k/straight" -threads 2 > "$k/straight/log.sluice" 2>&1 || fail "the straight run"
decomposed 2 "$k/run" & job=$!
until [ "$(latest "$k/run")" != 0 ] || ! kill -0 $job 2> /dev/null; do sleep 0.1; done
victim=$(pgrep -f -- "^$bin/sluice -parallel .*-case $k/run" | tail -1)
kill -9 "$victim" || fail "no process to kill: the run ended first"
if wait $job; then fail "the job went on after one of its processes was killed"; fi
time=$(latest "$k/run")
echo "killed process $victim; the last time on disk is $time:"
same -a "$k/straight/$time" -b "$k/run/$time" || fail "the last time on disk is not the straight run's"
decomposed 3 "$k/run" || fail "the restart on 3 processes: $(tail -3 "$k/run/log.np3")"
echo "restarted from $time on 3 processes, to 0.06:"
same -a "$k/straight/0.06" -b "$k/run/0.06" || fail "the restart did not end as the straight run"
partitions=$(sed -n 's/^Decomposition: .* partitioned \([0-9]*\) time.*/\1/p' "$k/run/log.np3")
[ "${partitions:-0}" -gt 1 ] || fail "the restart never repartitioned: $(grep Decomposition "$k/run/log.np3")"
echo "the restart repartitioned $partitions times"

# The tutorial's SLURM job script, as SLURM starts it for two tasks of one thread each.
s=$work/slurm/damBreak3D
mkdir -p "$s"
cp -r "$src/tutorials/damBreak3D/system" "$src/tutorials/damBreak3D/constant" "$src/tutorials/damBreak3D/slurmJob" "$s"
sed -i -e "s/^endTime:.*/endTime: 0.005/" -e "s/^writeInterval:.*/writeInterval: 0.005/" "$s/system/controlDict"
(cd "$s" && SLURM_SUBMIT_DIR=$s SLURM_NTASKS=2 SLURM_CPUS_PER_TASK=1 SLUICE_ETC=$src/etc PATH=$bin:$PATH ./slurmJob) ||
  fail "the SLURM job script: $(tail -3 "$s/log.sluice" 2> /dev/null)"
grep -q "^Processes  : 2 " "$s/log.sluice" || fail "the SLURM job did not run on 2 processes: $(head -6 "$s/log.sluice")"
echo "the SLURM job script ran damBreak3D on 2 processes to $(latest "$s")"
