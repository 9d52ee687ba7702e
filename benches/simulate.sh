#!/usr/bin/env bash
# Times the paper-scale simulation and prints its wall time, CPU seconds (user + sys), peak
# RSS, the load average and the corpus size on disk.
# Usage: [RGB=1] [SESSIONS=N] benches/simulate.sh [OUT_DIR]
#   RGB=1       with the Kinect RGB camera as paper.toml has it (640x480 JPEG at 10 Hz);
#               default: RGB off (--no-rgb)
#   SESSIONS=N  only the first N sessions of the plan (a fraction: the frames are printed)
#   OUT_DIR     default: a temporary directory, removed afterwards
# Needs GNU time at /usr/bin/time. On 2 shared cores read the CPU seconds, not the wall.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --quiet
out="${1:-}"
cleanup=""
if [ -z "$out" ]; then
    out="$(mktemp -d)"
    cleanup="$out"
fi
args=(-q simulate --config experiments/sim/paper.toml --out "$out" --force)
label="no RGB"
if [ "${RGB:-0}" = "1" ]; then
    label="RGB 640x480 JPEG at 10 Hz"
else
    args+=(--no-rgb)
fi
if [ -n "${SESSIONS:-}" ]; then
    args+=(--sessions "$SESSIONS")
fi
log="$(mktemp)"
/usr/bin/time -v ./target/release/engage "${args[@]}" 2>"$log"
load=$(cut -d' ' -f1-3 /proc/loadavg)
wall=$(grep 'Elapsed (wall clock)' "$log" | awk '{print $NF}')
user=$(grep 'User time' "$log" | awk '{print $NF}')
sys=$(grep 'System time' "$log" | awk '{print $NF}')
rss=$(grep 'Maximum resident' "$log" | awk '{print $NF}')
frames=$(grep -o '"frames": [0-9]*' "$out/corpus.json" | tail -1 | awk '{print $2}')
size=$(du -sb "$out" | cut -f1)
rec=$(du -sb "$out/recordings" | cut -f1)
printf 'paper-scale simulation, %s: %s frames of 80 ms (of 158,200), on %s cores\n' \
    "$label" "$frames" "$(nproc)"
printf 'wall %s, CPU %.1f s (user %s + sys %s), peak RSS %.0f MB, load average after: %s\n' \
    "$wall" "$(echo "$user + $sys" | bc)" "$user" "$sys" "$(echo "$rss / 1024" | bc -l)" "$load"
printf 'corpus on disk: %.2f GB (recordings %.2f GB)\n' \
    "$(echo "$size / 1000000000" | bc -l)" "$(echo "$rec / 1000000000" | bc -l)"
rm -f "$log"
if [ -n "$cleanup" ]; then rm -rf "$cleanup"; fi
