#!/usr/bin/env bash
# The crate's module graph (which top-level module uses which), checked against the layers of
# docs/ARCHITECTURE.md by tests/module_graph.rs: every arrow down the layers, no cycle.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"
cargo test --release --test module_graph -- --nocapture 2>/dev/null | grep -- ' -> \|test result'
