#!/usr/bin/env bash
# The test command: set-up (Debian packages, crates), then the whole test suite (and the unit
# tests again in a debug build), then the list of checks that did not run here and why (each says
# the command that runs it).
set -euo pipefail
source "$(dirname "$0")/prepare.sh"
skipped=target/tmp/skipped-checks.txt
rm -f "$skipped"
cargo test --release --all-targets
# the libraries' unit tests once more in a debug build, where overflow checks and debug assertions
# are on (about 1.5 min from scratch on this machine type)
cargo test --lib
# the benchmark-only build whose sweeps leave parts out (`sweep_time` LEAVE_OUT), so that it
# keeps compiling
cargo build --release --features leave-out --example sweep_time
if [ -s "$skipped" ]; then
  echo "test.sh: $(wc -l <"$skipped") check(s) skipped on this machine:"
  sed 's/^/  /' "$skipped"
else
  echo "test.sh: every check ran"
fi
