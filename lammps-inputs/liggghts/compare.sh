#!/usr/bin/env bash
# LIGGGHTS 3.8 baseline: the DEM side of lbspinner (lmp_spinner, no fluid) side by side with
# LIGGGHTS (docs/LIGGGHTS.md). Runs from anywhere; results in out/liggghts/ (or $OUT):
#   1. two-sphere contact curves (two_sphere.in): normal force and pull-off, sliding to the
#      Coulomb limit at three loads, rolling to its limit at two loads -> two_sphere.{csv,md,png}
#   2. dry aggregation at phi = 0.4 from one shared start (aggregate.in), 1 and 2 ranks of each
#      code -> clusters.{csv,md,png}, timing in the same table
#   3. quasi-static shear of a bonded triangular network (shear.in), mu = 0 and 1 -> shear.{csv,md,png}
# Environment: LMP (lmp_spinner), LIGGGHTS (/usr/bin/liggghts), PY (/usr/bin/python3),
# AGG_N (spheres, 1600), AGG_STEPS (steps, 10000), SKIP_AGG=1 to run part 1 only, SKIP_SHEAR=1 to skip part 3.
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
if [ "${SKIP_AGG:-0}" != 1 ]; then

# ---------------------------------------------------------------- 2. dry aggregation, timing
N=${AGG_N:-1600}; steps=${AGG_STEPS:-10000}; dt=3.6e-4
"$PY" lammps-inputs/liggghts/start.py "$out/start.data" "$N" 0.4 12345 1.0 0.05
"$PY" lammps-inputs/liggghts/start.py "$out/start_seed2.data" "$N" 0.4 2 1.0 0.05
agg() {  # tag, ranks, code, model, start, extra -var pairs (first -var of a name wins: before the defaults)
  local tag=$1 np=$2 code=$3 model=$4 start=$5; shift 5
  local exe=$LMP; [ "$code" = liggghts ] && exe=$LIGGGHTS
  local launch=(); [ "$np" -gt 1 ] && launch=(mpirun -np "$np" --oversubscribe)
  "${launch[@]}" "$exe" -in lammps-inputs/liggghts/aggregate.in "$@" -var code "$code" -var model "$model" \
    -var start "$start" -var outdir "$out" -var tag "$tag" -var dt $dt -var steps "$steps" \
    -var k $k -var zeta_a $za -var mu $mu -var mu_roll $mur -screen none -log "$out/$tag.log" \
    || { echo "ERROR: compare.sh: aggregation run $tag failed, see $out/$tag.log" >&2; exit 1; }
}
echo "compare.sh: dry aggregation, N = $N, $steps steps, 1 and 2 ranks (load before: $(cut -d' ' -f1-3 /proc/loadavg))"
tags=()
for np in 1 2; do
  agg liggghts_soft_np$np $np liggghts soft "$out/start.data"; tags+=(liggghts_soft_np$np)
  agg lmp_spinner_soft_np$np $np lammps soft "$out/start.data"; tags+=(lmp_spinner_soft_np$np)
  agg lmp_spinner_adhesion_np$np $np lammps adhesion "$out/start.data"; tags+=(lmp_spinner_adhesion_np$np)
done
# a second start (seed 2): the spread between starts, against which the codes' difference is judged
agg liggghts_soft_seed2 1 liggghts soft "$out/start_seed2.data"; tags+=(liggghts_soft_seed2)
agg lmp_spinner_soft_seed2 1 lammps soft "$out/start_seed2.data"; tags+=(lmp_spinner_soft_seed2)
echo "compare.sh: load after: $(cut -d' ' -f1-3 /proc/loadavg)" | tee "$out/load.txt"
# frictionless (mu = mu_roll = 0): the same many-body model in both codes, step for step
agg frictionless_liggghts 1 liggghts soft "$out/start.data" -var steps 2000 -var dump_every 200 -var mu 0 -var mu_roll 0
agg frictionless_lmp_spinner 1 lammps soft "$out/start.data" -var steps 2000 -var dump_every 200 -var mu 0 -var mu_roll 0
"$PY" lammps-inputs/liggghts/clusters.py "$out" $dt frictionless_liggghts frictionless_lmp_spinner \
  > "$out/frictionless.md"
mv "$out/clusters.csv" "$out/frictionless.csv"
"$PY" lammps-inputs/liggghts/clusters.py "$out" $dt "${tags[@]}" > /dev/null
{ echo; echo "frictionless (mu = mu_roll = 0), LIGGGHTS vs lmp_spinner granular+soft, relative kinetic-energy"
  echo "difference at steps 0, 200, ..., 1000: $(tail -n 1 "$out/frictionless.md" | cut -d: -f2)"; } >> "$out/clusters.md"
cat "$out/clusters.md"
fi

# ---------------------------------------------------------------- 3. quasi-static shear, modulus
[ "${SKIP_SHEAR:-0}" = 1 ] && exit 0
"$PY" lammps-inputs/liggghts/lattice.py "$out/lattice.data" 20 20 0.99
stags=()
for m in 0 1; do
  for run in liggghts_soft lmp_spinner_soft lmp_spinner_adhesion; do
    case $run in
      liggghts_soft) cmd=("$LIGGGHTS" -var code liggghts -var model soft) ;;
      lmp_spinner_soft) cmd=("$LMP" -var code lammps -var model soft) ;;
      lmp_spinner_adhesion) cmd=("$LMP" -var code lammps -var model adhesion) ;;
    esac
    tag=shear_${run}_mu$m
    "${cmd[@]}" -in lammps-inputs/liggghts/shear.in -var mu $m -var mu_roll $m -var k $k -var zeta_a $za \
      -var start "$out/lattice.data" -var outdir "$out" -screen none -log "$out/$tag.log" \
      || { echo "ERROR: compare.sh: shear run $tag failed, see $out/$tag.log" >&2; exit 1; }
    stags+=("$tag")
  done
done
"$PY" lammps-inputs/liggghts/shear.py "$out" $k "${stags[@]}"
echo "compare.sh: done: $out/two_sphere.md, $out/clusters.md, $out/shear.md, plots $out/*.png"
