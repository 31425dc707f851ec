#!/usr/bin/env bash
# The held-loads study (docs/GELATION.md, "Held loads"): the spinner-gel start of the main job
# (L = 16 d, N = 130, phi = 0.4, Re = 0.5) on several seeds, each start written once and then
# run by lbspinner with whole and partial held loads and, when scripts/peer-check.sh has built
# it, by LAMMPS-LBM-PSM as released and with whole held loads; then the timelines of each set
# side by side (spinner-analysis timelines). Runs already complete are skipped, so the study
# can be resumed by running it again.
#
#   bash lammps-inputs/held_loads.sh                 # everything into out/held_loads
#   OUT=out/h SEEDS="1 2" LAPS10=2 SETS=n10 bash lammps-inputs/held_loads.sh
#
# Sets (SETS, default all of them, in this order):
#   n10    lubrication off, nevery 10: lbspinner whole and partial (the ranks' sub-domains: on
#          one rank, only the periodic boundaries cut) for LAPS10 laps (default 6), both peers for
#          PEER_LAPS10 (default 4; a peer lap costs about 100 s, 5x lbspinner's)
#   lub    lbspinner with lubrication on, nevery 10: whole and partial, LAPS10 laps
#   grids  lbspinner partial on virtual grids 2x2 and 4x4 (lubrication off, nevery 10; 1x1, the
#          same set-up as partial on one rank, for the first seed only), LAPS10 laps
#   n100   n10 at the paper's nevery 100: LAPS100 (12) and PEER_LAPS100 (6) laps
#   registration  lbspinner whole as n10 from the start shifted by (dx/2, dx/2): the spheres
#          placed on the peer's lattice (nodes at i dx there, (i + 1/2) dx here), into
#          $OUT/registration/
# Each run is one rank x 1 thread; JOBS (default 2) run at once.
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${OUT:-out/held_loads}
SEEDS=${SEEDS:-"12345 23456 34567"}
LAPS10=${LAPS10:-6}
LAPS100=${LAPS100:-12}
PEER_LAPS10=${PEER_LAPS10:-4}
PEER_LAPS100=${PEER_LAPS100:-6}
SETS=${SETS:-"n10 lub grids n100 registration"}
JOBS=${JOBS:-2}
LMP=${LMP:-target/release/lmp_spinner}
PEER=${PEER_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/lbspinner/peer}
COMMON=(-var L 16 -var phi 0.4 -var Re 0.5)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 RAYON_NUM_THREADS=1
[ -x "$LMP" ] || { echo "held_loads.sh: no $LMP: build first (cargo build --release --bins)" >&2; exit 1; }
mkdir -p "$OUT/starts"

# one start per seed: the push-off only (laps 0)
for seed in $SEEDS; do
  dir=$OUT/starts/seed_$seed
  [ -f "$dir/start.data" ] && continue
  "$LMP" -in lammps-inputs/spinner_gel.in -log none -screen none "${COMMON[@]}" -var seed "$seed" \
    -var laps 0 -var outdir "$dir" >/dev/null
done

peer_lmp() { echo "$PEER/$1/lmp"; }
jobs_file=$OUT/jobs.txt
: >"$jobs_file"
# a run: NAME, then the command's words (one job line; skipped when its log says it finished)
add() {
  local name=$1
  shift
  if grep -qs "done, .* laps" "$OUT/$name/log.lammps"; then return; fi
  printf '%q ' "$@" >>"$jobs_file"
  printf '\n' >>"$jobs_file"
}
lbspinner() { # NAME SEED LAPS NEVERY LUB HELD
  add "$1" "$LMP" -in lammps-inputs/spinner_gel.in -log none -screen none "${COMMON[@]}" -var seed "$2" \
    -var laps "$3" -var nevery "$4" -var lubrication "$5" -var held_loads "$6" \
    -var start_file "$OUT/starts/seed_$2/start.data" -var outdir "$OUT/$1"
}
peer() { # NAME SEED LAPS NEVERY BUILD
  local lmp start=$OUT/starts/seed_$2
  lmp=$(peer_lmp "$5")
  [ -x "$lmp" ] || return 0
  [ -f "$start/start_peer.data" ] \
    || /usr/bin/python3 lammps-inputs/peer/start_to_peer.py "$start/start.data" "$start/start_peer.data"
  add "$1" "$lmp" -in lammps-inputs/peer/spinner_gel_peer.in -log none -screen none -var L 16 -var Re 0.5 \
    -var seed "$2" -var laps "$3" -var nevery "$4" -var held_loads "$5" \
    -var start_file "$start/start_peer.data" -var outdir "$OUT/$1"
}
first=${SEEDS%% *}
for set in $SETS; do
  for seed in $SEEDS; do
    case $set in
      n10 | n100)
        n=${set#n}
        laps=$LAPS10 peer_laps=$PEER_LAPS10
        [ "$n" = 100 ] && laps=$LAPS100 peer_laps=$PEER_LAPS100
        lbspinner "whole_n${n}_s$seed" "$seed" "$laps" "$n" off whole
        lbspinner "partial_n${n}_s$seed" "$seed" "$laps" "$n" off partial
        peer "peer_released_n${n}_s$seed" "$seed" "$peer_laps" "$n" released
        peer "peer_whole_n${n}_s$seed" "$seed" "$peer_laps" "$n" whole
        ;;
      lub)
        lbspinner "whole_lub_s$seed" "$seed" "$LAPS10" 10 on whole
        lbspinner "partial_lub_s$seed" "$seed" "$LAPS10" 10 on partial
        ;;
      registration)
        shifted=$OUT/starts/seed_$seed/start_shifted.data
        [ -f "$shifted" ] || printf '%s\n' "units lj" "atom_style sphere" "boundary p p f" \
          "read_data $OUT/starts/seed_$seed/start.data" "displace_atoms all move 0.125 0.125 0 units box" \
          "write_data $shifted nocoeff" | "$LMP" -log none -screen none >/dev/null
        add "registration/whole_s$seed" "$LMP" -in lammps-inputs/spinner_gel.in -log none -screen none \
          "${COMMON[@]}" -var seed "$seed" -var laps "$LAPS10" -var nevery 10 -var lubrication off \
          -var held_loads whole -var start_file "$shifted" -var outdir "$OUT/registration/whole_s$seed"
        ;;
      grids)
        [ "$seed" = "$first" ] && lbspinner "grid1x1_s$seed" "$seed" "$LAPS10" 10 off "partial 1 1"
        for p in 2 4; do lbspinner "grid${p}x${p}_s$seed" "$seed" "$LAPS10" 10 off "partial $p $p"; done
        ;;
      *) echo "held_loads.sh: unknown set $set (n10, lub, grids, n100, registration)" >&2; exit 1 ;;
    esac
  done
done
[ -x "$(peer_lmp released)" ] || echo "held_loads.sh: no peer build in $PEER (scripts/peer-check.sh): lbspinner runs only"
total=$(wc -l <"$jobs_file")
echo "held_loads.sh: $total runs to do, $JOBS at a time, into $OUT"
# each job: its wall time and outcome on one line
xargs -d '\n' -P "$JOBS" -n 1 bash -c 'start=$(date +%s); if eval "$1" >/dev/null 2>&1; then s=ok; else s=FAILED; fi
  echo "held_loads.sh: $s in $(($(date +%s) - start)) s: ${1##*outdir }"' _ <"$jobs_file"

# the timelines of each set
analysis=target/release/spinner-analysis
compare() { # NAME PATTERN...
  local name=$1 dirs=()
  shift
  for p in "$@"; do for d in "$OUT"/$p; do [ -f "$d/run_info.txt" ] && dirs+=("$d"); done; done
  ((${#dirs[@]})) && "$analysis" timelines "${dirs[@]}" --out "$OUT/timelines_$name"
  return 0
}
for set in $SETS; do
  case $set in
    n10 | n100) compare "$set" "*_${set}_s*" ;;
    lub) compare lub "*_lub_s*" ;;
    grids) compare grids "grid*_s*" "partial_n10_s*" "whole_n10_s*" ;;
    registration) compare registration "registration/whole_s*" ;;
  esac
done
echo "held_loads.sh: finished; tables in $OUT/timelines_*/timelines.md"
