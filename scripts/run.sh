#!/usr/bin/env bash
# The main job: set-up, build, then the spinner-gel protocol (lammps-inputs/spinner_gel.in) at a
# size and Re that finish in a few minutes on 2 cores, twice from one start: with whole held
# loads (the physics, progress line every 1/20 lap: laps done, omega t, bonds, N_lc/N, seconds
# left) and, side by side, with `held_loads partial` (LAMMPS-LBM-PSM's held loads as released;
# docs/GELATION.md, "Held loads"). Then the figures, all by spinner-analysis:
#   out/spinner_gel/report/             the report of the whole-load run: every figure the run
#                                       allows (snapshots, network, MSD, S(k), spectrum...), each
#                                       PNG with its CSV, listed in index.md
#   out/spinner_gel/report/timelines/   N_lc/N and bonds per sphere against omega t, both modes
#                                       (largest_fraction.png, bonds_per_sphere.png, timelines.md)
#   out/spinner_gel/partial/            the partial-load run directory (its report in report/)
#   out/spinner_gel/start/start.data    the start both began from
# Extra arguments are passed to LAMMPS and win over the defaults here (including
# -var outdir, which moves all of the above), e.g.
#   bash scripts/run.sh -var laps 4 -var Re 0.1        NP=2 bash scripts/run.sh
set -euo pipefail
source "$(dirname "$0")/prepare.sh"
out=${OUTDIR:-out/spinner_gel}
# the user's -var outdir names the run directory; the other arguments go to both runs
user=()
while (($#)); do
  if [ "$1" = -var ] && [ "${2:-}" = outdir ] && (($# >= 3)); then
    out=$3
    shift 3
  else
    user+=("$1")
    shift
  fi
done
mkdir -p "$out"
NP=${NP:-1}
# defaults of the main job (docs/GELATION.md, "Main job"): 16 d box (130 spinners), Re = 0.5, 12 laps (omega t = 75),
# one chunk without restart files (a three-minute run)
defaults=(-var L 16 -var Re 0.5 -var laps 12 -var restart_laps 0)
lmp() { mpirun -np "$NP" --bind-to none --oversubscribe target/release/lmp_spinner -in lammps-inputs/spinner_gel.in -log none "$@"; }
# the start (the push-off alone: laps 0, before the user's arguments so that it wins)
lmp -screen none -var laps 0 "${user[@]}" "${defaults[@]}" -var outdir "$out/start"
start=(-var start_file "$out/start/start.data")
# both modes at once, each on half the cores
cores=$(nproc)
export RAYON_NUM_THREADS=${RAYON_NUM_THREADS:-$((cores / (2 * NP) > 0 ? cores / (2 * NP) : 1))}
echo "run.sh: whole held loads into $out (progress below); partial held loads into $out/partial (log there)"
lmp -screen none -var held_loads partial "${user[@]}" "${defaults[@]}" "${start[@]}" -var outdir "$out/partial" &
partial=$!
lmp "${user[@]}" "${defaults[@]}" "${start[@]}" -var outdir "$out"
wait "$partial" || { echo "run.sh: the partial-load run failed: see $out/partial/log.lammps" >&2; exit 1; }
target/release/spinner-analysis report "$out"
target/release/spinner-analysis report "$out/partial"
target/release/spinner-analysis timelines "$out" "$out/partial" --out "$out/report/timelines"
echo "run.sh: finished; log.lammps, particles.dump, slices, run_info.txt, report/ (index.md, timelines/) and partial/ in $out/"
