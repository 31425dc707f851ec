#!/bin/sh
# trim_dump.sh DUMP STEP: keep the frames of a LAMMPS text dump up to timestep STEP (a run
# resumed from its restart at STEP, run_chunks.lmp, writes the frames after STEP again; the
# frame at STEP is the interrupted run's, written before the restart file, as in a run left alone). Atomic: a temporary
# file renamed over DUMP. A missing DUMP is left missing.
[ $# -eq 2 ] || { echo "usage: sh lammps-inputs/trim_dump.sh DUMP STEP" >&2; exit 2; }
[ -f "$1" ] || exit 0
awk -v s="$2" '/^ITEM: TIMESTEP/ { getline t; keep = (t + 0 <= s + 0); if (keep) print "ITEM: TIMESTEP"; if (keep) print t; next } keep' "$1" >"$1.tmp" && mv -f "$1.tmp" "$1"
