#!/usr/bin/env bash
# A/B timing of the working tree against a base commit, for a host whose speed drifts within
# minutes: both builds run in turn, ROUNDS times, so that each pair of runs shares the hour.
# Prints every run's figure and, per build, the best and the median.
#
#   bash scripts/ab.sh BASE BENCH [ROUNDS]        THREADS=1 (RAYON_NUM_THREADS of every run)
#
# BASE: a commit (built once in target/ab/<commit>, a git worktree with its own target dir).
# BENCH, and the figure it compares (lower is faster):
#   map       map_bench 480 480 12 0.4 15, the exact mapping, us per moved sphere
#   sorted    the same in LAMMPS's spatial order (SORTED=1)
#   spheres   sweep_time spheres: ns per covered node over the plain sweep, double and single
#   sweep     sweep_time 2: ns per node of the plain sweep at 480 x 480 x 12, double and single
# Not a test: docs/RESULTS.md records its numbers with the command that gave them.
set -euo pipefail
cd "$(dirname "$0")/.."
base=${1:?usage: bash scripts/ab.sh BASE map|sorted|spheres|sweep [ROUNDS]}
bench=${2:?usage: bash scripts/ab.sh BASE map|sorted|spheres|sweep [ROUNDS]}
rounds=${3:-4}
case "$bench" in
  map | sorted) example=map_bench ;;
  spheres | sweep) example=sweep_time ;;
  *) echo "ab.sh: unknown bench '$bench' (map, sorted, spheres or sweep)" >&2; exit 2 ;;
esac
export PATH="$HOME/.cargo/bin:$PATH"
commit=$(git rev-parse --short "$base")
tree=target/ab/$commit
if [ ! -d "$tree" ]; then
  git worktree add -q --detach "$tree" "$commit"
fi
echo "== building $commit (A) and the working tree (B)"
(cd "$tree" && CARGO_TARGET_DIR="$PWD-target" cargo build -q --release --example "$example")
cargo build -q --release --example "$example"
run() { # BIN: one line per figure, "label value"
  case "$bench" in
    map | sorted)
      SORTED=$([ "$bench" = sorted ] && echo 1 || echo 0) REFERENCE=0 "$1" 480 480 12 0.4 15 |
        sed -n 's/^ *map_spheres:.*= \([0-9.]*\) us per sphere/us_per_sphere \1/p' ;;
    spheres) REPS=8 "$1" spheres | sed -n 's/.*\] \([A-Za-z]*\) spheres:.*: \([0-9.]*\) ns per covered node.*/\1_ns_per_covered_node \2/p' ;;
    sweep) REPS=8 "$1" 2 | sed -n 's/.*\] \([A-Za-z]*\) streaming true prefetch true: \([0-9.]*\) ns per node.*/\1_ns_per_node \2/p' ;;
  esac
}
results=$(mktemp)
trap 'rm -f "$results"' EXIT
for r in $(seq "$rounds"); do
  for build in A B; do
    bin=target/release/examples/$example
    [ "$build" = A ] && bin=$tree-target/release/examples/$example
    RAYON_NUM_THREADS=${THREADS:-1} run "$bin" | while read -r label value; do
      echo "round $r $build $label $value"
      echo "$build $label $value" >>"$results"
    done
  done
done
echo "== best and median of $rounds rounds, ${THREADS:-1} thread(s) (A = $commit, B = the working tree)"
sort -k2,2 -k1,1 -k3,3g "$results" | awk '
  { key = $2 " " $1; v[key, ++n[key]] = $3; if (!(key in order)) { order[key] = ++keys; name[keys] = key } }
  END { for (k = 1; k <= keys; k++) { key = name[k]; m = n[key]; mid = (m % 2) ? v[key, (m + 1) / 2] : (v[key, m / 2] + v[key, m / 2 + 1]) / 2;
        printf "%-32s best %8.3f  median %8.3f\n", key, v[key, 1], mid } }'
