#!/usr/bin/env bash
# Instructions per propagation of a preset, counted by valgrind's callgrind: a measure of the
# core's cost that does not move with the machine's load (criterion's medians on a shared
# 2-core VM vary by ±25 % from one run to the next). The one-time costs (table builds, the
# preset's parsing) cancel: the count is (I(N) − I(1)) / (N − 1).
# Usage: [RTOL=x] scripts/instructions.sh [PRESET] [N]   (default fire-ii 21, the preset's
# tolerance; needs valgrind)
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-fire-ii}"
n="${2:-21}"
command -v valgrind >/dev/null || { echo "valgrind is not installed (apt-get install valgrind)" >&2; exit 1; }
cargo build -q --release -p edla-core --example propagate_loop
bin="${CARGO_TARGET_DIR:-target}/release/examples/propagate_loop"
count() {
  valgrind --tool=callgrind --callgrind-out-file=/dev/null "$bin" "$preset" "$1" 2>&1 \
    | sed -n 's/.*refs: *\([0-9,]*\).*/\1/p' | tr -d ,
}
one=$(count 1)
many=$(count "$n")
echo "$preset: $(( (many - one) / (n - 1) )) instructions per propagation (callgrind, $n runs less 1)"
