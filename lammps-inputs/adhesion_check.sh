#!/usr/bin/env bash
# Coulomb limit vs normal load for three ways of building the paper's adhesion (docs/ADHESION.md).
# Results in out/adhesion_check/ (logs, summary.md).
set -euo pipefail
cd "$(dirname "$0")/.."
LMP=${LMP:-target/release/lmp_spinner}
out=out/adhesion_check
mkdir -p "$out"
for design in shifted hooke dmt; do
  for load in -0.5 0.0 0.5 1.0; do
    "$LMP" -in lammps-inputs/adhesion_check.in -screen none -log "$out/${design}_load$load.log" \
      -var design $design -var load $load -var outdir "$out"
  done
done
${PY:-/usr/bin/python3} lammps-inputs/analysis/adhesion_check.py "$out" | tee "$out/summary.md"
