#!/bin/sh
# Rheology of the gel in a run directory (spinner_gel, counter_spinners or colloid_gel):
#   sh lammps-inputs/rheology.sh RUNDIR [NP] [-var name value ...]
# uses RUNDIR/gel.data, else makes it from the last frame of RUNDIR/particles.dump
# (lammps-inputs/analysis/dump_to_data.py), and writes RUNDIR/rheology/ (stress.csv, bonds.*.dump).
# Run from the repository root. NP ranks (default 1) under mpirun.
set -e
[ $# -ge 1 ] || { echo "usage: sh lammps-inputs/rheology.sh RUNDIR [NP] [-var name value ...]" >&2; exit 2; }
dir=$1; shift
np=1
case "${1:-}" in [0-9]*) np=$1; shift ;; esac
LMP=${LMP:-target/release/lmp_spinner}
PY=${PY:-/usr/bin/python3}
[ -d "$dir" ] || { echo "rheology.sh: no run directory $dir" >&2; exit 1; }
[ -f "$dir/gel.data" ] || "$PY" lammps-inputs/analysis/dump_to_data.py "$dir"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
if [ "$np" -gt 1 ]; then
  RAYON_NUM_THREADS=1 mpirun -np "$np" --oversubscribe "$LMP" -in lammps-inputs/rheology.in \
    -var gel "$dir/gel.data" -var outdir "$dir/rheology" -screen none "$@"
else
  "$LMP" -in lammps-inputs/rheology.in -var gel "$dir/gel.data" -var outdir "$dir/rheology" -screen none "$@"
fi
echo "rheology.sh: $dir/rheology/stress.csv"
