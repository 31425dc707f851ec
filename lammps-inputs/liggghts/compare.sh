#!/usr/bin/env bash
# LIGGGHTS 3.8 baseline: the DEM side of lbspinner (lmp_spinner, no fluid) side by side with
# LIGGGHTS (docs/LIGGGHTS.md). Runs from anywhere; results in out/liggghts/ (or $OUT):
#   1. two-sphere contact curves (two_sphere.in): normal force and pull-off, sliding to the
#      Coulomb limit at three loads, rolling to its limit at two loads -> two_sphere.{csv,md,png}
#   2. dry aggregation at phi = 0.4 from one shared start (aggregate.in), 1 and 2 ranks of each
#      code -> clusters.{csv,md} (bonds and clusters counted by spinner-analysis frames and
#      cluster-sizes), timing in the same table
#   3. quasi-static shear of a bonded triangular network (shear.in), mu = 0 and 1 -> shear.{csv,md}
#      (modulus by spinner-analysis shear-log)
# Environment: LMP (lmp_spinner), LIGGGHTS (/usr/bin/liggghts), PY (/usr/bin/python3: start files
# and part 1), SA (target/release/spinner-analysis), AGG_N (spheres, 1600), AGG_STEPS (steps,
# 10000), SHEAR_STEPS (80000), SKIP_AGG=1 to skip part 2, SKIP_SHEAR=1 to skip part 3.
set -euo pipefail
cd "$(dirname "$0")/../.."
LMP=${LMP:-target/release/lmp_spinner}
LIGGGHTS=${LIGGGHTS:-/usr/bin/liggghts}
PY=${PY:-/usr/bin/python3}
SA=${SA:-target/release/spinner-analysis}
out=${OUT:-out/liggghts}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 RAYON_NUM_THREADS=1
for exe in "$LMP" "$LIGGGHTS" "$PY" "$SA"; do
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

# PREFIX.csv (every frame) and PREFIX.md (last frame, timing) of the aggregation runs TAG...:
# bonds and clusters by spinner-analysis (a bond: surface gap < 0.01 d, minimum image in x and y),
# the weight-mean cluster size sum s^2 / N from the size distribution, the time from dt.
summarise() {
  local prefix=$1; shift
  echo "run,step,time,bonds_per_sphere,clusters,largest_fraction,weight_mean_size,monomer_fraction" > "$prefix.csv"
  { echo "| run | ranks | bonds per sphere | clusters | largest cluster / N | weight-mean size | monomers / N | loop time (s) | wall time per atom-step (us) |"
    echo "|---|---|---|---|---|---|---|---|---|"; } > "$prefix.md"
  local tag last loop
  for tag; do
    "$SA" frames "$out/$tag.dump" --out "$out/$tag.frames.csv"
    "$SA" cluster-sizes "$out/$tag.dump" --out "$out/$tag.sizes.csv"
    # frames.csv: step,n_atoms,n_bonds,n_clusters,largest_fraction,percolates,mean_z,monomer_fraction,...
    awk -F, -v tag="$tag" -v dt=$dt 'FNR == 1 { next } FILENAME ~ /sizes/ { w[$1] += $2 * $2 * $3; next }
      { printf "%s,%s,%.6g,%.6g,%s,%.6g,%.6g,%.6g\n", tag, $1, $1 * dt, $7, $4, $5, w[$1] / $2, $8 }' \
      "$out/$tag.sizes.csv" "$out/$tag.frames.csv" >> "$prefix.csv"
    last=$(tail -n 1 "$prefix.csv")
    loop=$(sed -n 's/^Loop time of \([^ ]*\) on \([0-9]*\) procs for \([0-9]*\) steps with \([0-9]*\) atoms.*/\1 \2 \3 \4/p' "$out/$tag.log" | tail -n 1)
    [ -n "$loop" ] || { echo "ERROR: compare.sh: no Loop time line in $out/$tag.log" >&2; exit 1; }
    echo "$last $loop" | awk -F'[, ]' '{ printf "| %s | %d | %.3f | %d | %.3f | %.2f | %.3f | %.2f | %.3f |\n",
      $1, $10, $4, $5, $6, $7, $8, $9, 1e6 * $9 / ($11 * $12) }' >> "$prefix.md"
  done
}
# relative difference of the kinetic energy (thermo: step atoms ke) of two logs at their first six thermo rows
ke_difference() {
  awk 'FNR == 1 { f++; t = 0 } $1 == "Step" { t = 1; next } /^Loop time/ { t = 0 }
    t && NF == 3 && $1 + 0 == $1 { k[f, $1] = $3; if (f == 1) s[++n] = $1 }
    END { for (i = 1; i <= n && i <= 6; i++) { a = k[1, s[i]]; b = k[2, s[i]]; d = a > b ? a - b : b - a
      printf "%.1e ", d / a } }' "$1" "$2"
}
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
summarise "$out/clusters" "${tags[@]}"
{ echo; echo "relative kinetic-energy difference between runs (thermo steps 0, 500, ...):"; echo
  for pair in liggghts_soft_np1:lmp_spinner_soft_np1 liggghts_soft_np2:lmp_spinner_soft_np2 \
      lmp_spinner_soft_np1:lmp_spinner_adhesion_np1 liggghts_soft_np1:liggghts_soft_np2 \
      lmp_spinner_soft_np1:lmp_spinner_soft_np2 lmp_spinner_adhesion_np1:lmp_spinner_adhesion_np2 \
      liggghts_soft_seed2:lmp_spinner_soft_seed2; do
    echo "- ${pair%%:*} vs ${pair##*:}: $(ke_difference "$out/${pair%%:*}.log" "$out/${pair##*:}.log")"
  done
  echo; echo "frictionless (mu = mu_roll = 0), LIGGGHTS vs lmp_spinner granular+soft, relative kinetic-energy"
  echo "difference at steps 0, 200, ..., 1000: $(ke_difference "$out/frictionless_liggghts.log" "$out/frictionless_lmp_spinner.log")"
} >> "$out/clusters.md"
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
      -var start "$out/lattice.data" -var outdir "$out" -var steps "${SHEAR_STEPS:-80000}" -var every $(( ${SHEAR_STEPS:-80000} / 100 )) -screen none -log "$out/$tag.log" \
      || { echo "ERROR: compare.sh: shear run $tag failed, see $out/$tag.log" >&2; exit 1; }
    stags+=("$tag")
  done
done
logs=(); for tag in "${stags[@]}"; do logs+=("$out/$tag.log"); done
"$SA" shear-log "${logs[@]}" --out "$out/shear.csv"
# central springs k on the triangular lattice: G = sqrt(3) k / 4
awk -F, -v k=$k 'NR == 1 { g = sqrt(3) * k / 4; printf "central-spring theory G = sqrt(3) k / 4 = %.6g (k = %g)\n\n", g, k
    print "| run | G (fit 0.002-0.012) | G / theory | viscous intercept | peak stress | strain at peak |"
    print "|---|---|---|---|---|---|"; next }
  { printf "| %s | %.6g | %.4f | %.4g | %.4g | %.4f |\n", $1, $2, $2 / g, $3, $5, $6 }' "$out/shear.csv" | tee "$out/shear.md"
echo "compare.sh: done: $out/two_sphere.md, $out/clusters.md, $out/shear.md"
