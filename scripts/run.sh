#!/usr/bin/env bash
# The main job: set-up, build, then the spinner-gel protocol (lammps-inputs/spinner_gel.in) at a
# size and Re that finish in about 3 minutes on 2 cores, with a progress line every 1/20 lap
# (laps done, omega t, bonds, N_lc/N, seconds left), then the figures:
#   out/spinner_gel/snapshot.png        last frame over the fluid speed at z = 0.5 d
#   out/spinner_gel/gel_timeline.png    N_lc/N and bonds per sphere against omega t
#   out/spinner_gel/gel_timeline.csv    the numbers behind it (bonds formed/broken, percolation)
#   out/spinner_gel/report/             spinner-analysis report: every figure the run allows,
#                                       each PNG with its CSV, listed in report/index.md
# Extra arguments are passed to LAMMPS and win over the defaults here, e.g.
#   bash scripts/run.sh -var laps 4 -var Re 0.1        NP=2 bash scripts/run.sh
set -euo pipefail
source "$(dirname "$0")/prepare.sh"
out=${OUTDIR:-out/spinner_gel}
mkdir -p "$out"
NP=${NP:-1}
# rayon threads per rank: share the cores among the ranks
export RAYON_NUM_THREADS=${RAYON_NUM_THREADS:-$(( $(nproc) / NP > 0 ? $(nproc) / NP : 1 ))}
# defaults of the main job (docs/GELATION.md, "Main job"): 16 d box (130 spinners), Re = 0.5, 12 laps (omega t = 75)
mpirun -np "$NP" --bind-to none --oversubscribe target/release/lmp_spinner \
  -in lammps-inputs/spinner_gel.in -log none "$@" \
  -var outdir "$out" -var L 16 -var Re 0.5 -var laps 12
PY=${PY:-/usr/bin/python3}
$PY lammps-inputs/analysis/snapshot.py "$out"
$PY lammps-inputs/analysis/gel_timeline.py "$out" --plot "$out/gel_timeline.png"
target/release/spinner-analysis report "$out"
echo "run.sh: finished; log.lammps, particles.dump, slices, run_info.txt, snapshot.png, gel_timeline.png and report/ in $out/"
