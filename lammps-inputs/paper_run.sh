#!/usr/bin/env bash
# The paper's run on a cluster (docs/REPRODUCTION.md, "The paper-size run"): L = 120 d, N = 7334
# spinners at phi = 0.4, Re 0.1, 50 laps (omega t = 314), nevery 100, lubrication on, from the
# push-off start, with a restart file every lap; run again, it resumes from the last one.
#
#   NP=64 bash lammps-inputs/paper_run.sh                  # whole held loads, mpirun -np 64
#   NP=64 MODE=partial bash lammps-inputs/paper_run.sh     # the released LAMMPS-LBM-PSM's loads
#   NP=64 DRY=1 bash lammps-inputs/paper_run.sh            # the command and the projected cost only
#
# Settings (environment): NP (ranks, 2), THREADS (rayon threads per rank, 1), MODE (whole or
# partial: the ranks' own sub-domains cut the spheres, as the peer's run on NP ranks would),
# RE (0.1), LAPS (50), SEED (12345), OUT (out/paper/<mode>), MPIRUN (mpirun), LMP, and any
# further -var pairs as arguments, which win over the ones here (e.g. -var dump_laps 0.1).
#
# Cost (docs/REPRODUCTION.md, "The paper-size run"): 0.108 s per LB step of this input on this
# machine's 2 cores (1 rank x 2 threads, double, exact mapping, the 100 DEM steps included;
# 0.058 s on 2 ranks with -var precision single -var map_tolerance 0.05), 16,755 LB steps per
# lap at Re 0.1.
# The LB sweep is bound by memory bandwidth and the DEM by the cores, so the projection below
# scales that by 2 / (NP x THREADS) cores of the same bandwidth each; measure the real figure on
# the cluster with LAPS=0.0012 first (20 LB steps; its log.lammps prints the fix's timing table).
set -euo pipefail
cd "$(dirname "$0")/.."
NP=${NP:-2}
THREADS=${THREADS:-1}
MODE=${MODE:-whole}
RE=${RE:-0.1}
LAPS=${LAPS:-50}
SEED=${SEED:-12345}
OUT=${OUT:-out/paper/$MODE}
MPIRUN=${MPIRUN:-mpirun}
LMP=${LMP:-target/release/lmp_spinner}
case $MODE in whole | partial) ;; *) echo "paper_run.sh: MODE must be whole or partial, not $MODE" >&2; exit 2 ;; esac
for v in NP THREADS; do
  case ${!v} in '' | *[!0-9]* | 0) echo "paper_run.sh: $v must be a whole number >= 1, not ${!v}" >&2; exit 2 ;; esac
done

# the projected cost: LB steps = laps x 2 pi / (omega dt_LB), omega = Re, dt_LB = 0.00375
awk -v re="$RE" -v laps="$LAPS" -v cores=$((NP * THREADS)) 'BEGIN {
  per_lap = 2 * 3.141592653589793 / (re * 0.00375); step = 0.108 * 2 / cores
  printf "paper_run.sh: %d LB steps per lap; measured 0.108 s per LB step on 2 cores here (%.2f h a lap);\n", per_lap, per_lap * 0.108 / 3600
  printf "  on %d cores of the same bandwidth: about %.3g s per LB step, %.2g h a lap, %.3g h for %g laps\n", cores, step, per_lap * step / 3600, laps * per_lap * step / 3600, laps }'

resume=none
[ -f "$OUT/last.restart" ] && resume=$OUT/last.restart
# the user's -var pairs first: LAMMPS keeps the first definition of a name
cmd=(env RAYON_NUM_THREADS="$THREADS" "$MPIRUN" -np "$NP" "$LMP" -in lammps-inputs/spinner_gel.in -screen none "$@"
  -var L 120 -var phi 0.4 -var Re "$RE" -var laps "$LAPS" -var nevery 100 -var lubrication on
  -var held_loads "$MODE" -var seed "$SEED" -var restart_laps 1 -var resume "$resume" -var outdir "$OUT")
echo "paper_run.sh: ${cmd[*]}"
[ -n "${DRY:-}" ] && exit 0
[ -x "$LMP" ] || { echo "paper_run.sh: no $LMP: build first (bash scripts/setup.sh; cargo build --release --bins)" >&2; exit 1; }
mkdir -p "$OUT"
"${cmd[@]}"
echo "paper_run.sh: done; outputs in $OUT (spinner-analysis report $OUT)"
