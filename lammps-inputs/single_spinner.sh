#!/usr/bin/env bash
# Runs the single-spinner calibration (paper Fig. 1d-e) and its analysis:
#   omega for several Ta at h = 3 d (fit of alpha), and the equatorial speed profile for
#   h = 3, 6, 12 d. Results in out/single_spinner/ (CSV, PNG, summary.txt).
set -euo pipefail
cd "$(dirname "$0")/.."
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
LMP=${LMP:-target/release/lmp_spinner}
NP=${NP:-2}
STEPS=${STEPS:-30000}
out=out/single_spinner
mkdir -p "$out"
run() { # name Ta h
  mkdir -p "$out/$1"
  mpirun -np "$NP" --oversubscribe "$LMP" -in lammps-inputs/single_spinner.in -screen none \
    -log "$out/$1/log.lammps" -var Ta "$2" -var h "$3" -var steps "$STEPS" -var outdir "$out/$1"
  grep "^RESULT" "$out/$1/log.lammps"
}
for Ta in 0.1 0.2 0.41 0.8; do run "Ta${Ta}_h3" "$Ta" 3; done
for h in 6 12; do run "Ta0.41_h${h}" 0.41 "$h"; done
${PY:-/usr/bin/python3} lammps-inputs/analysis/single_spinner.py "$out" | tee "$out/summary.txt"
