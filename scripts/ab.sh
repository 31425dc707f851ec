#!/usr/bin/env bash
# A/B timing of the working tree against a base commit, for a host whose speed drifts within
# minutes: both builds run in turn, ROUNDS times, so that each pair of runs shares the hour.
# Prints every run's figure and, per build, the best and the median.
#
#   bash scripts/ab.sh BASE BENCH [ROUNDS]        THREADS=1 (RAYON_NUM_THREADS of every run)
#                                                 PAIRED=1 (A and B at once, one core each)
#
# PAIRED=1 (one thread): each round runs A and B at the same time, each on a core of its own
# (taskset), the cores swapped every round, so both share the host's hour to the second; prints
# each round's B / A, their median, and the median over each two rounds (one with the cores
# swapped) of their geometric mean. On this project's host the figures of runs taken in turn
# move by 20-50% within minutes; a pair's B / A resolves about 5% (docs/RESULTS.md, "Speed").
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
    sweep) FAST=1 REPS=8 "$1" 2 | sed -n 's/.*\] \([A-Za-z]*\) streaming true prefetch true: \([0-9.]*\) ns per node.*/\1_ns_per_node \2/p' ;;
  esac
}
results=$(mktemp)
trap 'rm -f "$results"' EXIT
bin_of() { if [ "$1" = A ]; then echo "$tree-target/release/examples/$example"; else echo "target/release/examples/$example"; fi; }
if [ "${PAIRED:-0}" = 1 ]; then
  [ "${THREADS:-1}" = 1 ] || { echo "ab.sh: PAIRED=1 runs one thread per build (THREADS=${THREADS})" >&2; exit 2; }
  [ "$(nproc)" -ge 2 ] || { echo "ab.sh: PAIRED=1 needs two cores, this machine has $(nproc)" >&2; exit 2; }
  a_out=$(mktemp) b_out=$(mktemp)
  trap 'rm -f "$results" "$a_out" "$b_out"' EXIT
  for r in $(seq "$rounds"); do
    core_a=$((r % 2)) core_b=$(((r + 1) % 2))
    (taskset -p -c "$core_a" $BASHPID >/dev/null && RAYON_NUM_THREADS=1 run "$(bin_of A)" >"$a_out") &
    (taskset -p -c "$core_b" $BASHPID >/dev/null && RAYON_NUM_THREADS=1 run "$(bin_of B)" >"$b_out")
    wait
    join <(sort "$a_out") <(sort "$b_out") | while read -r label a b; do
      ratio=$(awk -v a="$a" -v b="$b" 'BEGIN { printf "%.3f", b / a }')
      echo "round $r (A on core $core_a, B on $core_b) $label A $a B $b B/A $ratio"
      echo "$label $ratio" >>"$results"
    done
  done
  # each two rounds swap the cores: the geometric mean of their ratios cancels a core that is
  # slower than the other through both rounds
  echo "== B / A over $rounds paired rounds (A = $commit, B = the working tree; below 1: B is faster)"
  awk '
    { if (!($1 in seen)) { seen[$1] = 1; name[++k] = $1 }
      r[$1, ++n[$1]] = $2; if (n[$1] % 2 == 0) g[$1, n[$1] / 2] = sqrt(r[$1, n[$1] - 1] * $2) }
    function median(a, l, m,   i, j, t, v) {
      for (i = 1; i <= m; i++) v[i] = a[l, i]
      for (i = 1; i <= m; i++) for (j = i + 1; j <= m; j++) if (v[j] < v[i]) { t = v[i]; v[i] = v[j]; v[j] = t }
      return (m % 2) ? v[(m + 1) / 2] : (v[m / 2] + v[m / 2 + 1]) / 2 }
    END { for (i = 1; i <= k; i++) { l = name[i]; m = n[l]
          printf "%-32s median of the rounds %.3f", l, median(r, l, m)
          if (m >= 2) printf ", of the %d core-swapped pairs (geometric mean of each) %.3f", int(m / 2), median(g, l, int(m / 2))
          printf "\n" } }' "$results"
  exit 0
fi
for r in $(seq "$rounds"); do
  for build in A B; do
    RAYON_NUM_THREADS=${THREADS:-1} run "$(bin_of "$build")" | while read -r label value; do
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
