#!/bin/sh
# What the outputs cost an explicit run (issue 16, point 2; docs/performance.md, "Output cost").
# usage: drivers/bench/output_cost.sh [N] [STEPS] [REPETITIONS]   (from the source tree, after a
#        Release build; defaults 100000 2000 5)
# 1. Whole processes, interleaved: `grainbridge` on input/dem_axial_pulse.xml with N particles,
#    STEPS steps of 5e-8 s (Time Step given, not checked), Output -> Interval = 1000, no plots;
#    against the bare run, bench_output_cost with mode 0 (the same scene, model and solver, no
#    observer). CPU = user + system seconds of the process (/usr/bin/time).
# 2. In one process, interleaved: the solve alone, bare and with the chain observer at
#    Interval = 1000 (bench_output_cost).
# With OLD_BIN=<dir of another build's grainbridge> (e.g. main's), each repetition also runs that
# grainbridge the same way (the cost before issue 16). The machine is shared: uptime is printed
# before and after.
set -e
N=${1:-100000}
STEPS=${2:-2000}
REPS=${3:-5}
DT=5e-8
BIN=${BIN:-build/bin}
SCENE=input/dem_axial_pulse.xml
OUT=${TMPDIR:-/tmp}/grainbridge_output_cost
FINAL=$(python3 -c "print($STEPS * $DT)")
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2)"
echo "load before: $(uptime)"
echo "N = $N, $STEPS steps of $DT s, $REPS repetitions"
echo "rep run cpu_s wall_s"
r=0
while [ $r -lt "$REPS" ]; do
  /usr/bin/time -f "$r grainbridge_interval_1000 %U %S %e" -o "$OUT.time" "$BIN/grainbridge" "$SCENE" --output "$OUT" --quiet \
    --set "Discrete Elements/Number of Particles=$N" --set "Piro/Central Difference/Time Step=$DT" \
    --set "Piro/Central Difference/Final Time=$FINAL" --set "Piro/Central Difference/Check Time Step=false" \
    --set Output/Interval=1000 --set "Output/Energy Plot=false" --set Output/Plot=false
  awk '{printf "%s %s %.2f %.2f\n", $1, $2, $3 + $4, $5}' "$OUT.time"
  if [ -n "$OLD_BIN" ]; then
    /usr/bin/time -f "$r old_grainbridge_interval_1000 %U %S %e" -o "$OUT.time" "$OLD_BIN/grainbridge" "$SCENE" --output "$OUT" \
      --quiet --set "Discrete Elements/Number of Particles=$N" --set "Piro/Central Difference/Time Step=$DT" \
      --set "Piro/Central Difference/Final Time=$FINAL" --set "Piro/Central Difference/Check Time Step=false" \
      --set Output/Interval=1000 --set "Output/Energy Plot=false" --set Output/Plot=false
    awk '{printf "%s %s %.2f %.2f\n", $1, $2, $3 + $4, $5}' "$OUT.time"
  fi
  /usr/bin/time -f "$r bare_process %U %S %e" -o "$OUT.time" "$BIN/bench_output_cost" "$SCENE" "$N" "$STEPS" "$DT" 1 0 > /dev/null
  awk '{printf "%s %s %.2f %.2f\n", $1, $2, $3 + $4, $5}' "$OUT.time"
  r=$((r + 1))
done
echo "in one process (solve only):"
"$BIN/bench_output_cost" "$SCENE" "$N" "$STEPS" "$DT" "$REPS" 0 1000
echo "load after: $(uptime)"
