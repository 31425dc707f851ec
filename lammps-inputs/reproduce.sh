#!/usr/bin/env bash
# The reproduction study (docs/REPRODUCTION.md): the paper's Figs. 2-4 with held loads partial
# (the released LAMMPS-LBM-PSM's, on a virtual grid of blocks about 16 d wide) and whole (the
# paper's stated model), phi = 0.4, lubrication on, nevery 100, from one start per seed; the
# colloidal gel at the same L and phi; the rheology of every gel reached; then
# `spinner-analysis report` over the tree (figures and comparison.md).
#
#   bash lammps-inputs/reproduce.sh                  # everything into out/reproduce
#   OUT=out/r L=16 SEEDS="1 2" WT_MAIN=20 bash lammps-inputs/reproduce.sh
#   bash lammps-inputs/reproduce.sh --report         # only the report over what is there
#   bash lammps-inputs/reproduce.sh --publish DIR    # the small results into DIR (docs/reproduction)
#
# Each run directory ($OUT/<mode>_Re<Re>_phi<phi>_seed<seed>, $OUT/colloid_phi<phi>_seed<seed>)
# is the run-directory contract of docs/GELATION.md plus wall_seconds.txt (one line per
# invocation) and, once finished, complete.txt. A run already complete is skipped; one that was
# interrupted resumes from its last restart file (-var resume, written every lap), and so does
# a complete one asked for a longer run; a spinner run that percolated later than omega t = its
# target - 20 is continued to percolation + 20 (whole laps, at most WT_MAX). One progress line per run; $OUT/runs.csv lists them all.
#
# Settings (environment; defaults are the study of docs/REPRODUCTION.md):
#   L (32), PHI (0.4), NEVERY (100), SEEDS ("12345 23456 34567"), RE_MAIN (0.5)
#   WT_MAIN (75): omega t of the main runs (both modes, every seed; the issue asked for 100,
#     cut to fit two hours on two cores)
#   RE_SCAN ("0.1 1.0"), WT_SCAN ("50 100"): one seed in partial at each Re, to its omega t
#     (listed first: a run's cost goes as 1/Re per omega t, so the slow ones start first; Re 0.05,
#     12 minutes a lap at L = 32, is cut, and Re 0.1 stops at omega t 50)
#   WT_MAX (140): no extension beyond this omega t
#   TB_COLLOID (20): the colloidal gel's length in t_B;  RHEOLOGY (yes): rheology.sh on gels
#   JOBS (2): runs at once, each 1 rank x 1 thread;  LMP, ANALYSIS: the binaries
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${OUT:-out/reproduce}
L=${L:-32}
PHI=${PHI:-0.4}
NEVERY=${NEVERY:-100}
SEEDS=${SEEDS:-"12345 23456 34567"}
RE_MAIN=${RE_MAIN:-0.5}
WT_MAIN=${WT_MAIN:-75}
RE_SCAN=${RE_SCAN:-"0.1 1.0"}
WT_SCAN=${WT_SCAN:-"50 100"}
WT_MAX=${WT_MAX:-140}
TB_COLLOID=${TB_COLLOID:-20}
RHEOLOGY=${RHEOLOGY:-yes}
JOBS=${JOBS:-2}
LMP=${LMP:-target/release/lmp_spinner}
ANALYSIS=${ANALYSIS:-target/release/spinner-analysis}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 RAYON_NUM_THREADS=1
export OUT L PHI NEVERY LMP ANALYSIS WT_MAX

# the virtual grid of partial: blocks about 16 d wide (2 x 2 at L = 32), at least 1 x 1
grid=$(( (L + 8) / 16 )); [ "$grid" -ge 1 ] || grid=1
PARTIAL="partial $grid $grid"

laps_for() { awk -v w="$1" 'BEGIN { n = w / (2 * 3.141592653589793); l = int(n); if (l < n) l++; print l }'; }

# percolation omega t of a spinner run (first frame with a spanning cluster), or "none"
percolation_wt() {
  local dir=$1 dt omega
  dt=$(awk '$1 == "dt" { print $2 }' "$dir/run_info.txt")
  omega=$(awk '$1 == "omega" { print $2 }' "$dir/run_info.txt")
  "$ANALYSIS" frames "$dir/particles.dump" 2>/dev/null \
    | awk -F, -v dt="$dt" -v om="$omega" 'NR > 1 && $6 == 1 { printf "%.1f\n", $1 * dt * om; found = 1; exit }
                                          END { if (!found) print "none" }'
}

# one run: --one NAME KIND ARGS... (KIND spinner: MODE RE SEED WT; colloid: SEED)
one() {
  local name=$1 kind=$2
  shift 2
  local dir=$OUT/$name start
  mkdir -p "$dir"
  # complete: skipped, unless a spinner run is now asked to go further than it was (then resumed)
  if [ -f "$dir/complete.txt" ]; then
    if [ "$kind" != spinner ] || [ "$(awk '{ for (i = 1; i < NF; i++) if ($i == "target_omega_t") print $(i + 1) }' "$dir/complete.txt")" = "$4" ]; then
      echo "reproduce: $name: complete ($(cat "$dir/complete.txt"))"
      return 0
    fi
    rm -f "$dir/complete.txt"
  fi
  local t0 t1 resume=none
  case $kind in
    spinner)
      local mode=$1 re=$2 seed=$3 wt=$4 laps pwt
      start=$OUT/starts/seed_$seed/start.data
      laps=$(laps_for "$wt")
      # never fewer laps than an earlier invocation ran (an extension past percolation)
      [ -f "$dir/wall_seconds.txt" ] \
        && laps=$(awk -v l="$laps" '$2 == "laps" && $3 > l { l = $3 } END { print l }' "$dir/wall_seconds.txt")
      while :; do
        resume=none
        [ -f "$dir/last.restart" ] && resume=$dir/last.restart
        t0=$(date +%s)
        "$LMP" -in lammps-inputs/spinner_gel.in -log none -screen none -var L "$L" -var phi "$PHI" \
          -var Re "$re" -var nevery "$NEVERY" -var lubrication on -var held_loads "$mode" \
          -var seed "$seed" -var laps "$laps" -var start_file "$start" -var resume "$resume" \
          -var outdir "$dir" >"$dir/screen.txt" 2>&1 \
          || { echo "reproduce: $name: FAILED (see $dir/log.lammps)"; return 1; }
        t1=$(date +%s)
        echo "$((t1 - t0)) laps $laps resume $resume" >>"$dir/wall_seconds.txt"
        pwt=$(percolation_wt "$dir")
        # continue to percolation + 20 when that is later than the target, whole laps, <= WT_MAX
        if [ "$pwt" != none ]; then
          local want more
          want=$(awk -v p="$pwt" -v m="$WT_MAX" 'BEGIN { w = p + 20; if (w > m) w = m; print w }')
          more=$(laps_for "$want")
          if [ "$more" -gt "$laps" ]; then laps=$more; continue; fi
        fi
        break
      done
      local wall
      wall=$(awk '{ s += $1 } END { print s }' "$dir/wall_seconds.txt")
      echo "omega_t $(awk -v l="$laps" 'BEGIN { printf "%.1f", l * 2 * 3.141592653589793 }') percolation_omega_t $pwt wall_s $wall target_omega_t $wt" >"$dir/complete.txt"
      ;;
    colloid)
      local seed=$1
      start=$OUT/starts/seed_$seed/start.data
      [ -f "$dir/last.restart" ] && resume=$dir/last.restart
      t0=$(date +%s)
      "$LMP" -in lammps-inputs/colloid_gel.in -log none -screen none -var L "$L" -var phi "$PHI" \
        -var seed "$seed" -var tb_run "$TB_COLLOID" -var start_file "$start" -var resume "$resume" \
        -var outdir "$dir" >"$dir/screen.txt" 2>&1 \
        || { echo "reproduce: $name: FAILED (see $dir/log.lammps)"; return 1; }
      t1=$(date +%s)
      echo "$((t1 - t0)) tb_run $TB_COLLOID resume $resume" >>"$dir/wall_seconds.txt"
      echo "t_B $TB_COLLOID wall_s $(awk '{ s += $1 } END { print s }' "$dir/wall_seconds.txt")" >"$dir/complete.txt"
      ;;
  esac
  echo "reproduce: $name: $(cat "$dir/complete.txt")"
}

if [ "${1:-}" = --one ]; then
  shift
  one "$@"
  exit
fi

report() {
  "$ANALYSIS" report "$OUT" --out "$OUT/report"
  echo "reproduce: report in $OUT/report (comparison.md, index.md)"
}
if [ "${1:-}" = --report ]; then
  report
  exit
fi
# the results that matter, small enough to commit: comparison.md, the overlaid figures with their
# CSVs, runs.csv and each run's timeline (its frames.csv from the report)
if [ "${1:-}" = --publish ]; then
  dest=${2:?usage: reproduce.sh --publish DIR}
  [ -f "$OUT/report/comparison.md" ] || { echo "reproduce.sh: no $OUT/report/comparison.md: run the study (or --report) first" >&2; exit 1; }
  mkdir -p "$dest"
  cp "$OUT/report/comparison.md" "$OUT/runs.csv" "$dest/"
  for f in "$OUT"/report/*.png; do
    stem=$(basename "$f" .png)
    case $stem in sweep_*) continue ;; esac
    cp "$f" "$OUT/report/$stem.csv" "$dest/"
  done
  for d in "$OUT"/report/*_phi*/; do
    [ -f "$d/frames.csv" ] && cp "$d/frames.csv" "$dest/frames_$(basename "$d").csv"
  done
  echo "reproduce.sh: $(ls "$dest" | wc -l) files in $dest"
  exit
fi

[ -x "$LMP" ] || { echo "reproduce.sh: no $LMP: build first (cargo build --release --bins)" >&2; exit 1; }
[ -x "$ANALYSIS" ] || { echo "reproduce.sh: no $ANALYSIS: build first (cargo build --release --bins)" >&2; exit 1; }
mkdir -p "$OUT/starts"
first=${SEEDS%% *}

# one start per seed (the push-off only), shared by both modes, every Re and the colloidal gel
for seed in $SEEDS; do
  dir=$OUT/starts/seed_$seed
  [ -f "$dir/start.data" ] && continue
  "$LMP" -in lammps-inputs/spinner_gel.in -log none -screen none -var L "$L" -var phi "$PHI" \
    -var seed "$seed" -var laps 0 -var restart_laps 0 -var outdir "$dir" >/dev/null
done

# the jobs, the scan first (it holds the longest run), then both modes, then the colloidal gel
jobs_file=$OUT/jobs.txt
: >"$jobs_file"
set -- $WT_SCAN
for re in $RE_SCAN; do
  wt=${1:-$WT_MAIN}
  shift || true
  echo "partial_Re${re}_phi${PHI}_seed$first spinner '$PARTIAL' $re $first $wt" >>"$jobs_file"
done
for mode in partial whole; do
  for seed in $SEEDS; do
    held=whole
    [ $mode = partial ] && held=$PARTIAL
    echo "${mode}_Re${RE_MAIN}_phi${PHI}_seed$seed spinner '$held' $RE_MAIN $seed $WT_MAIN" >>"$jobs_file"
  done
done
echo "colloid_phi${PHI}_seed$first colloid $first" >>"$jobs_file"
echo "reproduce: $(wc -l <"$jobs_file") runs, $JOBS at a time, into $OUT (L = $L, phi = $PHI, nevery $NEVERY, partial = $PARTIAL)"
rc=0
xargs -P "$JOBS" -L 1 bash lammps-inputs/reproduce.sh --one <"$jobs_file" || rc=1

# rheology of every gel reached (a spinner run that percolated, and the colloidal gel)
if [ "$RHEOLOGY" = yes ]; then
  for dir in "$OUT"/*_phi*; do
    [ -f "$dir/complete.txt" ] || continue
    case $(cat "$dir/complete.txt") in *"percolation_omega_t none"*) continue ;; esac
    [ -f "$dir/rheology/stress.csv" ] && continue
    t0=$(date +%s)
    sh lammps-inputs/rheology.sh "$dir" >"$dir/rheology.screen.txt" 2>&1 \
      || { echo "reproduce: rheology of $dir FAILED (see $dir/rheology.screen.txt)"; rc=1; continue; }
    echo "reproduce: rheology of $dir: $(( $(date +%s) - t0 )) s"
  done
fi

# runs.csv: one row per run
{
  echo "run,omega_t,percolation_omega_t,wall_s"
  for dir in "$OUT"/*_phi*; do
    [ -f "$dir/complete.txt" ] || continue
    awk -v n="$(basename "$dir")" '{ v["omega_t"] = "-"; v["percolation_omega_t"] = "-"
      for (i = 1; i < NF; i += 2) v[$i] = $(i + 1); print n "," v["omega_t"] "," v["percolation_omega_t"] "," v["wall_s"] }' "$dir/complete.txt"
  done
} >"$OUT/runs.csv"
report || rc=1
exit $rc
