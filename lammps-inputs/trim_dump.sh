#!/bin/sh
# trim_dump.sh DUMP STEP: keep the frames of a LAMMPS text dump whose timestep is below STEP
# (a resumed run, run_chunks.lmp, writes the frames from STEP on again). Atomic: a temporary
# file renamed over DUMP. A missing DUMP is left missing.
[ $# -eq 2 ] || { echo "usage: sh lammps-inputs/trim_dump.sh DUMP STEP" >&2; exit 2; }
[ -f "$1" ] || exit 0
awk -v s="$2" '/^ITEM: TIMESTEP/ { getline t; keep = (t + 0 < s + 0); if (keep) print "ITEM: TIMESTEP"; if (keep) print t; next } keep' "$1" >"$1.tmp" && mv -f "$1.tmp" "$1"
