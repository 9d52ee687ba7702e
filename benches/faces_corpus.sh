#!/usr/bin/env bash
# Faces at corpus scale: simulates the CI plan with JPEG RGB at 30 Hz (the Kinect's rate),
# then times the face stage of extraction, guided against full-frame search in the same run,
# and extrapolates to the paper's 158,200 frames (benches/faces_corpus.rs). Then scores both
# searches against the simulator's truth on the CI config with another seed
# (`engage evaluate faces`, which compares the guided search with the full-frame one).
# Usage: benches/faces_corpus.sh [MINUTES] [SEED]   (default 4 simulated minutes, seed 11)
set -euo pipefail
cd "$(dirname "$0")/.."
minutes="${1:-4}"
seed="${2:-11}"
cargo build --release --quiet
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
sed -e 's/^rgb_rate_hz = .*/rgb_rate_hz = 30.0/' experiments/sim/ci.toml > "$work/sim30.toml"
./target/release/engage -q simulate --config "$work/sim30.toml" --out "$work/c30" \
    --minutes "$minutes" --seed "$seed"
printf 'corpus: %s simulated minutes, JPEG RGB at 30 Hz, %.2f GB of recordings\n' "$minutes" \
    "$(echo "$(du -sb "$work/c30/recordings" | cut -f1) / 1000000000" | bc -l)"
/usr/bin/time -v cargo bench --quiet --bench faces_corpus -- "$work/c30" 2> "$work/time.txt"
grep -E "Maximum resident|Elapsed" "$work/time.txt"
./target/release/engage -q simulate --config experiments/sim/ci.toml --out "$work/ci" --seed "$seed"
./target/release/engage -q evaluate faces --corpus "$work/ci" | tail -n 4
