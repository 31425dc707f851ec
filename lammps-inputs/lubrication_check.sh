#!/usr/bin/env bash
# Runs the lubrication check (paper Fig. 1f) with and without the corrections and its analysis.
# Results in out/lubrication_check/ (CSV, fig1f.png, summary.txt).
set -euo pipefail
cd "$(dirname "$0")/.."
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
LMP=${LMP:-target/release/lmp_spinner}
out=out/lubrication_check
mkdir -p "$out"
run() { # name, then -var pairs
  local name=$1; shift
  "$LMP" -in lammps-inputs/lubrication_check.in -screen none -log "$out/$name.log" "$@"
}
for lub in 0 1; do
  run "normal_lub$lub" -var mode normal -var lub $lub -var gap 1.0 -var U 0.02 -var steps 133000 -var every 100
  for gap in 0.003 0.01 0.03 0.1 0.3 1.0; do
    run "sliding_lub${lub}_gap$gap" -var mode sliding -var lub $lub -var gap $gap -var U 0.005 -var steps 8000 -var every 8000
    run "rotation_lub${lub}_gap$gap" -var mode rotation -var lub $lub -var gap $gap -var W 0.04 -var steps 8000 -var every 8000
  done
done
${PY:-/usr/bin/python3} lammps-inputs/analysis/lubrication_check.py "$out" | tee "$out/summary.txt"
