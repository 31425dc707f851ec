#!/usr/bin/env bash
# The test command: set-up (Debian packages, crates), then the whole test suite.
set -euo pipefail
source "$(dirname "$0")/prepare.sh"
cargo test --release --all-targets
