#!/usr/bin/env bash
# LIGGGHTS 3.8 baseline: the DEM side of lbspinner (lmp_spinner, no fluid) side by side with
# LIGGGHTS (docs/LIGGGHTS.md). Runs from anywhere; results in out/liggghts/ (or $OUT):
#   1. two-sphere contact curves (two_sphere.in): normal force and pull-off, sliding to the
#      Coulomb limit at three loads, rolling to its limit at two loads -> two_sphere.{csv,md,png}
#   2. dry aggregation at phi = 0.4 from one shared start (aggregate.in), 1 and 2 ranks of each
#      code -> clusters.{csv,md,png}, timing in the same table
# Environment: LMP (lmp_spinner), LIGGGHTS (/usr/bin/liggghts), PY (/usr/bin/python3),
# AGG_N (spheres, 400), AGG_STEPS (steps, 20000), SKIP_AGG=1 to run part 1 only.
set -euo pipefail
cd "$(dirname "$0")/../.."
LMP=${LMP:-target/release/lmp_spinner}
LIGGGHTS=${LIGGGHTS:-/usr/bin/liggghts}
PY=${PY:-/usr/bin/python3}
out=${OUT:-out/liggghts}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 RAYON_NUM_THREADS=1
for exe in "$LMP" "$LIGGGHTS" "$PY"; do
  [ -x "$exe" ] || { echo "ERROR: compare.sh: $exe not found or not executable" >&2; exit 1; }
done
mkdir -p "$out"
k=1e5; za=0.01; mu=1.0; mur=1.0
common=(-var k $k -var zeta_a $za -var mu $mu -var mu_roll $mur -var outdir "$out" -screen none)
run_case() {  # run name, case, load
  local run=$1 case=$2 load=$3 log
  log="$out/${run}_${case}"; [ "$case" = normal ] || log="${log}_${load}"
  local cmd
  case $run in
    liggghts)    cmd=("$LIGGGHTS" -var code liggghts -var model soft) ;;
    lammps_soft) cmd=("$LMP" -var code lammps -var model soft) ;;
    adhesion)    cmd=("$LMP" -var code lammps -var model adhesion) ;;
  esac
  "${cmd[@]}" -in lammps-inputs/liggghts/two_sphere.in -var case "$case" -var load "$load" "${common[@]}" -log "$log.log" \
    || { echo "ERROR: compare.sh: $run $case load $load failed, see $log.log" >&2; exit 1; }
}
echo "compare.sh: two-sphere contact tests -> $out/two_sphere.md"
for run in liggghts lammps_soft adhesion; do
  run_case $run normal 0
  for load in 0 0.5 -0.5; do run_case $run slide $load; done
  for load in 0 0.5; do run_case $run roll $load; done
done
"$PY" lammps-inputs/liggghts/two_sphere.py "$out" $k $za $mu $mur > "$out/two_sphere.out" || status=$?
cat "$out/two_sphere.out"
[ "${status:-0}" = 0 ] || { echo "ERROR: compare.sh: two-sphere comparison outside its tolerances" >&2; exit 1; }
[ "${SKIP_AGG:-0}" = 1 ] && exit 0
