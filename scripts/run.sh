#!/usr/bin/env bash
# The main job: set-up, build, then a short spinner run at the default small size on 2 ranks.
# Output goes to out/spinner_small/ (log, particle dump, fluid slice, snapshot.png).
set -euo pipefail
source "$(dirname "$0")/prepare.sh"
out=out/spinner_small
mkdir -p "$out"
NP=${NP:-2}
# rayon threads per rank: share the cores among the ranks
export RAYON_NUM_THREADS=${RAYON_NUM_THREADS:-$(( $(nproc) / NP > 0 ? $(nproc) / NP : 1 ))}
mpirun -np "$NP" --oversubscribe target/release/lmp_spinner \
  -in lammps-inputs/spinner_small.in -log "$out/log.lammps" -var outdir "$out" "$@"
${PY:-/usr/bin/python3} lammps-inputs/analysis/snapshot.py "$out"
echo "run.sh: finished; log, particle dump, fluid slice and snapshot.png in $out/"
