#!/usr/bin/env bash
# lbspinner against LAMMPS-LBM-PSM (the peer, `fix lbm-psm` as released, built by
# scripts/peer-check.sh) on the paper's problem: spinner_gel.in's protocol at L = 120 d (480 x 480 x
# 12 nodes, 7334 spinners at phi 0.4, Re 0.1) with the LB every DEM step (nevery 1) and lubrication
# off (the peer's lubrication does not build on this LAMMPS), from one push-off start, on NP ranks x
# 1 thread each: the peer (spinner_gel_peer.in); lbspinner in double with the exact mapping (the
# defaults); lbspinner in single with map_tolerance 0.05, in f64 and in f32 arithmetic. Prints each one's ms per LB step (LAMMPS's
# loop time less its output, over the STEPS steps; every step is an LB step) and lbspinner's
# speed-up over the peer. Keeps the logs in OUT/<case>/log.lammps.
#
#   bash lammps-inputs/peer/side_by_side.sh [OUT]       STEPS=40 NP=2 L=120 LB_THREADS=1
#
# LB_THREADS: lbspinner's threads per rank on the same NP cores (NP / LB_THREADS ranks; the
# peer, MPI only, runs NP ranks either way): LB_THREADS=2 runs lbspinner as 1 rank x 2 threads.
#
# Not a test: run it on a quiet machine. docs/RESULTS.md ("Against the peer") records its numbers.
set -euo pipefail
source "$(dirname "$0")/../../scripts/prepare.sh"
out=${1:-out/side_by_side}
STEPS=${STEPS:-40}
NP=${NP:-2}
L=${L:-120}
LB_THREADS=${LB_THREADS:-1}
if ! [[ "$LB_THREADS" =~ ^[1-9][0-9]*$ ]] || (( NP % LB_THREADS != 0 )); then
  echo "side_by_side.sh: LB_THREADS=$LB_THREADS must be a whole number >= 1 that divides NP=$NP" >&2
  exit 2
fi
lb_ranks=$((NP / LB_THREADS))
PEER=${PEER_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/lbspinner/peer}/released/lmp
[ -x "$PEER" ] || { echo "side_by_side.sh: no peer build at $PEER: PEER_SRC=<LAMMPS-LBM-PSM checkout> bash scripts/peer-check.sh first" >&2; exit 1; }
export RAYON_NUM_THREADS=1
mkdir -p "$out"
# steps per lap at Re 0.1 and nevery 1: 2 pi / (omega dt_LB), dt_LB = (tau - 1/2) dx^2 / 3
laps=$(/usr/bin/python3 -c "import math; print(f'{$STEPS / round(2 * math.pi / (0.1 * 0.18 * 0.0625 / 3)):.10f}')")
common=(-log none -screen none -var L "$L" -var Re 0.1 -var dump_laps 100 -var thermo_laps 100)
if [ ! -f "$out/start/start_peer.data" ]; then
  echo "== the push-off start (L = $L d)"
  target/release/lmp_spinner -in lammps-inputs/spinner_gel.in "${common[@]}" -var laps 0 -var outdir "$out/start" >/dev/null
  /usr/bin/python3 lammps-inputs/peer/start_to_peer.py "$out/start/start.data" "$out/start/start_peer.data"
fi
per_step() { # LOG: ms per step, LAMMPS's last loop time less its output
  /usr/bin/python3 - "$1" "$STEPS" <<'PY'
import re, sys
log, steps = open(sys.argv[1]).read(), int(sys.argv[2])
loop = float(re.findall(r"^Loop time of ([0-9.eE+-]+)", log, re.M)[-1])
out = float(re.findall(r"^Output\s*\|\s*[0-9.eE+-]+\s*\|\s*([0-9.eE+-]+)", log, re.M)[-1])
print(f"{1e3 * (loop - out) / steps:.1f}")
PY
}
lbspinner() { # NAME PRECISION MAP_TOLERANCE ARITHMETIC
  echo "== lbspinner, $lb_ranks rank(s) x $LB_THREADS thread(s), precision $2, arithmetic $4, map_tolerance $3, $STEPS LB steps"
  RAYON_NUM_THREADS=$NP target/release/lb_bench --bandwidth
  RAYON_NUM_THREADS=$LB_THREADS mpirun -np "$lb_ranks" --bind-to none target/release/lmp_spinner -in lammps-inputs/spinner_gel.in "${common[@]}" \
    -var laps "$laps" -var nevery 1 -var lubrication off -var restart_laps 0 -var precision "$2" \
    -var map_tolerance "$3" -var arithmetic "$4" -var start_file "$out/start/start.data" -var outdir "$out/$1"
  grep -A8 "^fix lb/spinner timing" "$out/$1/log.lammps" | tail -n +2 | head -n 4
}
echo "== the peer (LAMMPS-LBM-PSM as released), $NP rank(s), $STEPS LB steps"
RAYON_NUM_THREADS=$NP target/release/lb_bench --bandwidth
mpirun -np "$NP" --bind-to none "$PEER" -in lammps-inputs/peer/spinner_gel_peer.in "${common[@]}" \
  -var laps "$laps" -var nevery 1 -var held_loads released -var start_file "$out/start/start_peer.data" \
  -var outdir "$out/peer"
lbspinner double_exact double 0 double
lbspinner single_tolerance single 0.05 double
lbspinner single_f32 single 0.05 single
peer=$(per_step "$out/peer/log.lammps")
for name in double_exact single_tolerance single_f32; do
  ms=$(per_step "$out/$name/log.lammps")
  /usr/bin/python3 -c "print(f'side_by_side: {\"$name\":16s} {$ms:8.1f} ms per LB step, the peer {$peer:.1f}: {$peer / $ms:.1f}x')"
done
