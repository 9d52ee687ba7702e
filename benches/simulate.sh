#!/usr/bin/env bash
# Times the paper-scale simulation without RGB and prints the wall time and the corpus size
# on disk. Usage: benches/simulate.sh [OUT_DIR]   (default: a temporary directory, removed)
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --quiet
out="${1:-}"
cleanup=""
if [ -z "$out" ]; then
    out="$(mktemp -d)"
    cleanup="$out"
fi
start=$(date +%s.%N)
./target/release/engage -q simulate --config experiments/sim/paper.toml --out "$out" --no-rgb
end=$(date +%s.%N)
secs=$(echo "$end - $start" | bc)
size=$(du -sb "$out" | cut -f1)
rec=$(du -sb "$out/recordings" | cut -f1)
printf 'paper-scale simulation (158,200 frames, no RGB): %.1f s on %s cores\n' "$secs" "$(nproc)"
printf 'corpus on disk: %.2f GB (recordings %.2f GB)\n' "$(echo "$size / 1000000000" | bc -l)" "$(echo "$rec / 1000000000" | bc -l)"
if [ -n "$cleanup" ]; then rm -rf "$cleanup"; fi
