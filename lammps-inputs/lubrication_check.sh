#!/usr/bin/env bash
# Runs the lubrication check (paper Fig. 1f) and its analysis: the single sphere alone in the
# same box and motion (the reference's box excess), then the pair without corrections, with the
# paper's corrections (one outer cutoff dx: runs *_lub1) and with per-mode cutoffs
# (lubrication/tangential 0.075 0.05: runs *_tangential). About 3 min on one core; runs
# already done (a RESULT line in their log) are skipped.
# Results in out/lubrication_check/ (logs, fig1f.csv, fig1f.png, summary.txt).
#   VARIANTS: the corrected variants, words "name" (lub1: the paper's model) or
#             "name=keywords" (added after `lubrication 0.001 0.25`, _ for spaces)
set -euo pipefail
cd "$(dirname "$0")/.."
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 RAYON_NUM_THREADS=${RAYON_NUM_THREADS:-1}
LMP=${LMP:-target/release/lmp_spinner}
VARIANTS=${VARIANTS:-"lub1 tangential=lubrication/tangential_0.075_0.05"}
out=out/lubrication_check
mkdir -p "$out"
run() { # name, then -var pairs
  local name=$1; shift
  [ -s "$out/$name.log" ] && grep -q "^RESULT" "$out/$name.log" && return 0   # done before
  "$LMP" -in lammps-inputs/lubrication_check.in -screen none -log "$out/$name.log" "$@"
}
GAPS="0.001 0.003 0.01 0.03 0.1 0.2 0.3 1.0"
SLIDE="-var U 0.005 -var steps 8000 -var every 8000"
SPIN="-var W 0.04 -var steps 8000 -var every 8000"
NORMAL="-var U 0.02 -var gap 1.0 -var steps 133000 -var every 100"
# the single sphere: same motion, same box, same time
run single_sliding -var mode sliding -var lub 0 -var single 1 -var gap 1.0 $SLIDE
run single_rotation -var mode rotation -var lub 0 -var single 1 -var gap 1.0 $SPIN
run single_normal -var mode normal -var lub 0 -var single 1 $NORMAL
for variant in lub0 $VARIANTS; do
  name=${variant%%=*}
  case $variant in
    lub0) opt=(-var lub 0) ;;
    *=*) opt=(-var lub 2 -var lubopt "$(echo "${variant#*=}" | tr _ ' ')") ;;
    *) opt=(-var lub 1) ;;
  esac
  run "normal_$name" -var mode normal "${opt[@]}" $NORMAL
  for gap in $GAPS; do
    run "sliding_${name}_gap$gap" -var mode sliding -var gap $gap "${opt[@]}" $SLIDE
    run "rotation_${name}_gap$gap" -var mode rotation -var gap $gap "${opt[@]}" $SPIN
  done
done
${PY:-/usr/bin/python3} lammps-inputs/analysis/lubrication_check.py "$out" | tee "$out/summary.txt"
