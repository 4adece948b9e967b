#!/usr/bin/env bash
# The peer in the benchmarks (issue 16, point 8; docs/performance.md, section 9): the same explicit
# 1D Hertz-Mindlin chain run by grainbridge and by LAMMPS (Debian's `lammps`, pair style
# gran/hertz/history), whole processes, one rank each, interleaved (grainbridge, LAMMPS,
# grainbridge, LAMMPS, ...), CPU seconds (user + sys) and max RSS from /usr/bin/time, and the
# ratio of particle-steps per CPU-second.
#
# usage: drivers/bench/lammps_peer.sh [SIZES] [REPETITIONS] [STEPS]
#        (from the source tree, after a Release build; defaults "10000 100000 1000000" 3 2000)
#   SIZES       particle counts N, e.g. "10000" for a smoke run
#   REPETITIONS runs of each code per size (interleaved)
#   STEPS       time steps of 1e-7 s (the pulse lasts 2e-5 s = 200 steps)
# Environment: BIN (default build/bin), OUT (default ${TMPDIR:-/tmp}/grainbridge_lammps_peer: the
#   runs' outputs, results.csv and table.md), BREAKDOWN=0 skips the one-step run of each code per
#   size (setup and outputs without the stepping).
# Scenes: drivers/bench/peer_chain.xml (grainbridge) and drivers/bench/lammps_chain.in (LAMMPS);
#   every number below is passed to both. Installs lammps and time with apt-get if `lmp` or
#   /usr/bin/time is missing (Debian's registry only; sudo when not root).
# Exit: 0 when every run finished and both codes agree (u0 and kinetic energy within TOLERANCE),
#   1 when they disagree or a run failed, 2 on bad usage or a missing build.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
SIZES=${1:-"10000 100000 1000000"}
REPS=${2:-3}
STEPS=${3:-2000}
BIN=${BIN:-build/bin}
OUT=${OUT:-${TMPDIR:-/tmp}/grainbridge_lammps_peer}
BREAKDOWN=${BREAKDOWN:-1}
PY=/usr/bin/python3
[ -x "$PY" ] || PY=python3

for n in $SIZES; do
  case "$n" in ''|*[!0-9]*) echo "lammps_peer.sh: SIZES: '$n' is not a particle count (an integer >= 3)" >&2; exit 2 ;; esac
  [ "$n" -ge 3 ] || { echo "lammps_peer.sh: SIZES: $n particles; allowed: >= 3" >&2; exit 2; }
done
case "$REPS" in ''|*[!0-9]*|0) echo "lammps_peer.sh: REPETITIONS: '$REPS'; allowed: an integer >= 1" >&2; exit 2 ;; esac
case "$STEPS" in ''|*[!0-9]*|0|1) echo "lammps_peer.sh: STEPS: '$STEPS'; allowed: an integer >= 2" >&2; exit 2 ;; esac
if [ ! -x "$BIN/grainbridge" ]; then
  echo "lammps_peer.sh: $BIN/grainbridge is missing (BIN=$BIN): build grainbridge first (Release:" \
       "./tools/dev build), then run this script from the source tree" >&2
  exit 2
fi

# The peer and the timer come from Debian's registry, here and nowhere else (not in the build,
# the tests or tools/dev).
install_missing() {
  local sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  echo "installing Debian packages: $*"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "$@" >/dev/null
}
missing=()
command -v lmp >/dev/null 2>&1 || missing+=(lammps)
[ -x /usr/bin/time ] || missing+=(time)
[ ${#missing[@]} -eq 0 ] || install_missing "${missing[@]}"
command -v lmp >/dev/null 2>&1 || { echo "lammps_peer.sh: lmp still not on PATH after installing lammps" >&2; exit 1; }

# The chain: quartz grains of input/dem_axial_pulse.xml, glued overlap delta0, struck at particle 0
# by a compressive half-sine pulse (peak P, duration T), the last particle held.
R=5e-4 RHO=2650 E=2.9e10 NU=0.25 DELTA0=5e-7 P=0.05 T=2e-5 DT=1e-7
# Both codes integrate the same equations with the same scheme (velocity Verlet) and the same
# force samples; what differs is round-off: LAMMPS forms each overlap from absolute coordinates
# (an error of ulp(x) / delta0, about 3e-11 relative where the pulse is), grainbridge from
# displacement differences with the preload subtracted in closed form. Over STEPS steps of a
# stable linear-like wave that stays far below 1e-6, so a larger difference is a modelling
# difference (law, preload, load timing, masses), not round-off. LAMMPS's kinetic energy is taken
# over the wave region (lammps_chain.in): beyond it its chain moves with the round-off of its
# coordinates (7.8e-14 J at N = 1e6 without any pulse, 3e-6 of the pulse's energy), grainbridge's
# not at all.
TOLERANCE=1e-6
read -r KN KT F0 <<<"$("$PY" "$here/lammps_peer.py" constants "$E" "$NU" "$R" "$DELTA0")"
FINAL=$("$PY" -c "print(repr($STEPS * $DT))")

export OMP_NUM_THREADS=1 OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mkdir -p "$OUT"
RESULTS="$OUT/results.csv"
echo "n,code,rep,steps,user_s,sys_s,wall_s,maxrss_kib,u0,ke,ke_rest" > "$RESULTS"

echo "machine: $(nproc --all) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'), $(grep MemTotal /proc/meminfo | tr -s ' ')"
echo "grainbridge: $BIN/grainbridge; LAMMPS: $(lmp -h | grep -m1 -E '^Large-scale|LAMMPS \(' | sed 's/^ *//')"
echo "load before: $(uptime)"
echo "chain: R = $R m, rho = $RHO kg/m^3, E = $E Pa, nu = $NU, delta0 = $DELTA0 m; pulse $P N for $T s;" \
     "dt = $DT s; kn = $KN Pa, kt = $KT Pa, F0 = $F0 N"

# run_grainbridge N STEPS REP: one whole process; appends its row to results.csv.
run_grainbridge() {
  local n=$1 steps=$2 rep=$3 dir="$OUT/grainbridge_$1"
  local final
  final=$("$PY" -c "print(repr($steps * $DT))")
  /usr/bin/time -f "%U %S %e %M" -o "$OUT/time.txt" "$BIN/grainbridge" "$here/peer_chain.xml" --output "$dir" --quiet \
    --set "Discrete Elements/Number of Particles=$n" --set "Discrete Elements/Radius=$R" \
    --set "Discrete Elements/Density=$RHO" --set "Discrete Elements/Young's Modulus=$E" \
    --set "Discrete Elements/Poisson's Ratio=$NU" --set "Discrete Elements/Bond/Initial Overlap=$DELTA0" \
    --set "Discrete Elements/Boundary Conditions/Strike particle 0/Function/Value=$P" \
    --set "Discrete Elements/Boundary Conditions/Strike particle 0/Function/Duration=$T" \
    --set "Piro/Central Difference/Time Step=$DT" --set "Piro/Central Difference/Final Time=$final" \
    > "$OUT/grainbridge.log" 2>&1 || { echo "grainbridge failed (N = $n, $steps steps):" >&2; tail -5 "$OUT/grainbridge.log" >&2; return 1; }
  # u0 and the kinetic energy after the last step: particles.csv (particle 0, last step) and
  # summary.json; the steps taken must be the steps asked for.
  local u0ke
  u0ke=$("$PY" - "$dir" "$steps" <<'EOF'
import csv, json, sys
d, steps = sys.argv[1], int(sys.argv[2])
s = json.load(open(d + "/summary.json"))
if s["steps"] != steps:
    sys.exit(f"grainbridge took {s['steps']} steps, not {steps}")
u0 = None
with open(d + "/particles.csv") as f:
    for row in csv.DictReader(f):
        if row["id"] == "0" and int(row["step"]) == steps:
            u0 = row["qx"]
if u0 is None:
    sys.exit("particles.csv has no row of particle 0 at the last step")
print(u0, repr(s["kinetic_energy"]))
EOF
) || { echo "grainbridge's outputs (N = $n, $steps steps) lack the result" >&2; return 1; }
  read -r u t e m < "$OUT/time.txt"
  echo "$n,grainbridge,$rep,$steps,$u,$t,$e,$m,${u0ke% *},${u0ke#* }," >> "$RESULTS"
  echo "  N = $n rep $rep grainbridge: $steps steps, CPU $u + $t s, wall $e s, max RSS $m KiB"
}

# run_lammps N STEPS REP: one whole process; appends its row to results.csv.
run_lammps() {
  local n=$1 steps=$2 rep=$3 nwave
  nwave=$("$PY" "$here/lammps_peer.py" wave "$E" "$NU" "$R" "$DELTA0" "$RHO" "$("$PY" -c "print(repr($steps * $DT))")" "$n")
  /usr/bin/time -f "%U %S %e %M" -o "$OUT/time.txt" lmp -in "$here/lammps_chain.in" -log none -echo none \
    -var N "$n" -var R "$R" -var rho "$RHO" -var delta0 "$DELTA0" -var kn "$KN" -var kt "$KT" \
    -var F0 "$F0" -var P "$P" -var T "$T" -var dt "$DT" -var steps "$steps" -var nwave "$nwave" \
    > "$OUT/lammps_${n}_$steps.log" 2>&1 || { echo "lmp failed (N = $n, $steps steps):" >&2; tail -5 "$OUT/lammps_${n}_$steps.log" >&2; return 1; }
  local line
  line=$(grep '^PEER_RESULT' "$OUT/lammps_${n}_$steps.log") || { echo "lmp wrote no PEER_RESULT line (N = $n)" >&2; return 1; }
  # PEER_RESULT atoms A held 1 struck 1 wave W u0 U ke K ke_rest K2
  set -- $line
  [ "$3" = "$n" ] && [ "$5" = 1 ] && [ "$7" = 1 ] && [ "$9" = "$nwave" ] ||
    { echo "LAMMPS made $3 atoms ($5 held, $7 struck, $9 in the wave region), not $n (1, 1, $nwave)" >&2; return 1; }
  grep -q "^Neighbor list builds = 0" "$OUT/lammps_${n}_$steps.log" || echo "  note: LAMMPS rebuilt its neighbour list: $(grep '^Neighbor list builds' "$OUT/lammps_${n}_$steps.log")"
  read -r u t e m < "$OUT/time.txt"
  echo "$n,lammps,$rep,$steps,$u,$t,$e,$m,${11},${13},${15}" >> "$RESULTS"
  echo "  N = $n rep $rep LAMMPS:      $steps steps, CPU $u + $t s, wall $e s, max RSS $m KiB" \
       "(loop $(grep -m1 '^Loop time' "$OUT/lammps_${n}_$steps.log" | awk '{print $4}') s, pair $(awk '/^Pair /{print $5}' "$OUT/lammps_${n}_$steps.log") s)"
}

status=0
for n in $SIZES; do
  echo "N = $n, $STEPS steps, $REPS repetitions, load $(cut -d' ' -f1-3 /proc/loadavg)"
  for rep in $(seq 1 "$REPS"); do
    run_grainbridge "$n" "$STEPS" "$rep" || status=1
    run_lammps "$n" "$STEPS" "$rep" || status=1
  done
  if [ "$BREAKDOWN" = 1 ]; then
    # Setup and outputs without the stepping: the same process with one step.
    run_grainbridge "$n" 1 0 || status=1
    run_lammps "$n" 1 0 || status=1
  fi
done
echo "load after: $(uptime)"
echo
"$PY" "$here/lammps_peer.py" table "$RESULTS" "$STEPS" "$TOLERANCE" | tee "$OUT/table.md" || status=1
echo "rows: $RESULTS; table: $OUT/table.md"
exit "$status"
