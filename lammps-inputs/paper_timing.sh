#!/usr/bin/env bash
# Where the time of the paper's full-size run goes (issue "Speed"): lammps-inputs/spinner_gel.in at
# the paper's size (L = 120 d: 480 x 480 x 12 nodes, 7334 spinners at phi = 0.4, Re = 0.1,
# lubrication on, nevery 10) for a few LB updates after the push-off start, in each layout of the
# machine's cores: serial (1 rank x 1 thread), 1 rank x N threads, N ranks x 1 thread, in double
# precision; then in single precision on 1 x N and N x 1 (BEST=1xN or Nx1: only that one).
# Prints, per case, the fix's own timing table (per LB update and per DEM step) and LAMMPS's
# task breakdown, and keeps the logs.
#
#   bash lammps-inputs/paper_timing.sh [OUT]        LB=20 (LB updates timed) N=$(nproc) L=120
#                                                   MAPTOL=0 (the fix's map_tolerance, dx)
#                                                   BEST=both (single precision layouts)
#                                                   DOUBLE=1 (0: the single-precision cases only)
#                                                   NEVERY=10 (DEM steps per LB update)
#                                                   ARITHMETIC=double (single: the single-precision
#                                                   cases swept in f32, keyword arithmetic)
#
# Not a test: run it on a quiet machine. docs/RESULTS.md ("Speed") records its numbers.
set -euo pipefail
source "$(dirname "$0")/../scripts/prepare.sh"
out=${1:-out/paper_timing}
LB=${LB:-20}
L=${L:-120}   # box side in d (the paper: 120)
N=${N:-$(nproc)}
MAPTOL=${MAPTOL:-0}
NEVERY=${NEVERY:-10}
ARITHMETIC=${ARITHMETIC:-double}
mkdir -p "$out"
# laps such that $LB LB updates fill the run: 16755 LB updates per lap at Re = 0.1, whatever nevery
laps=$(/usr/bin/python3 -c "print(f'{$LB * 10 / 167552:.8f}')")
run_case() { # name ranks threads precision
  local name=$1 np=$2 threads=$3 precision=$4 dir="$out/$1"
  local arithmetic=double
  [ "$precision" = single ] && arithmetic=$ARITHMETIC
  mkdir -p "$dir"
  echo "== $name: $np rank(s) x $threads thread(s), precision $precision, arithmetic $arithmetic, map_tolerance $MAPTOL, $LB LB updates of $NEVERY DEM steps"
  # the host's bandwidth of the moment, on both cores (the sweep's share of it decides the rate)
  RAYON_NUM_THREADS=$N target/release/lb_bench --bandwidth
  RAYON_NUM_THREADS=$threads mpirun -np "$np" --bind-to none --oversubscribe target/release/lmp_spinner \
    -in lammps-inputs/spinner_gel.in -log none -screen none \
    -var outdir "$dir" -var L "$L" -var Re 0.1 -var laps "$laps" -var precision "$precision" \
    -var map_tolerance "$MAPTOL" -var arithmetic "$arithmetic" -var nevery "$NEVERY" -var thermo_laps 1 -var dump_laps 1
  # the fix's table and LAMMPS's breakdown of the timed (last) run
  /usr/bin/python3 - "$dir/log.lammps" <<'PY'
import sys
lines = open(sys.argv[1]).read().splitlines()
def last_block(first, stop):
    starts = [k for k, l in enumerate(lines) if l.startswith(first)]
    if not starts:
        return []
    block = []
    for l in lines[starts[-1]:]:
        if block and stop(l):
            break
        if not block or l != block[-1]:
            block.append(l)
    return block
table = last_block("fix lb/spinner timing", lambda l: not l.strip() or l.startswith("Loop time"))
print("\n".join(table))
print("\n".join(last_block("Loop time", lambda l: l.startswith("Nlocal"))))
# the steady state: the loop less LAMMPS's output and the full mappings (the first update's)
import re
text, log = "\n".join(table), "\n".join(lines)
loop = [float(m) for m in re.findall(r"^Loop time of ([0-9.eE+-]+)", log, re.M)]
out = [float(m) for m in re.findall(r"^Output\s*\|\s*[0-9.eE+-]+\s*\|\s*([0-9.eE+-]+)", log, re.M)]
updates = re.search(r"(\d+) LB updates", text)
full = re.search(r"\((\d+) full on rank 0: ([0-9.]+) ms", text)
if loop and out and updates:
    n, k, ms = int(updates.group(1)), int(full.group(1)) if full else 0, float(full.group(2)) if full else 0.0
    if n > k:
        per = (1e3 * (loop[-1] - out[-1]) - ms) / (n - k)
        print(f"steady state: {per:.1f} ms per LB update without LAMMPS's output and the {k} full mapping(s); "
              f"the paper's 8.4e5 updates in {per * 8.4e5 / 3.6e6:.1f} h")
PY
}
if [ "${DOUBLE:-1}" != 0 ]; then
  run_case serial 1 1 double
  run_case "1x$N" 1 "$N" double
  run_case "${N}x1" "$N" 1 double
fi
# single precision in both layouts, or in the one given as BEST
best=${BEST:-both}
case $best in
  1xN) run_case "1x$N-single" 1 "$N" single ;;
  Nx1) run_case "${N}x1-single" "$N" 1 single ;;
  both) run_case "1x$N-single" 1 "$N" single; run_case "${N}x1-single" "$N" 1 single ;;
  *) echo "paper_timing.sh: BEST must be 1xN, Nx1 or both, not $best" >&2; exit 2 ;;
esac
echo "paper_timing.sh: logs in $out/*/log.lammps"
