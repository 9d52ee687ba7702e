#!/usr/bin/env bash
# Extraction at the real corpus's scale: simulates one session of raw 640x480 RGB at 30 Hz
# (plus audio, skeletons, laser) for each plan length given (simulated minutes of the tiny plan,
# whose first session is measured; default 0.6, 11 and 38: a first session of 47 s, 2 min
# and 7 min, about 1, 3 and 10 GB or more of recording), extracts it under /usr/bin/time -v and prints the
# recording's size, the peak resident memory and the throughput. Each corpus is deleted
# after it is measured.
#
#   benches/extract_scale.sh [MINUTES...]
#   WORK=/big/disk benches/extract_scale.sh 0.6 11 38
#
# Targets (issue 14): peak RSS <= 2 GB, flat within 20 % across sizes, >= 150 MB/s on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --quiet
BIN=target/release/engage
WORK=${WORK:-$(mktemp -d "${TMPDIR:-/tmp}/engage-scale.XXXXXX")}
mkdir -p "$WORK"
trap 'rm -rf "$WORK"' EXIT
SIZES=("$@")
[ ${#SIZES[@]} -eq 0 ] && SIZES=(0.6 11 38)
CFG="$WORK/scale.toml"
# the tiny corpus's single session, with the Kinect's RGB raw at 30 Hz
sed -e 's/^rgb = false/rgb = true\nrgb_width = 640\nrgb_height = 480\nrgb_rate_hz = 30.0\nrgb_format = "raw"/' \
  experiments/sim/tiny.toml > "$CFG"
printf '%-8s %10s %10s %12s %10s %9s\n' minutes rec_MB sim_s extract_s peak_MB MB/s
for m in "${SIZES[@]}"; do
  dir="$WORK/c$m"
  t0=$(date +%s.%N)
  "$BIN" -q simulate --config "$CFG" --minutes "$m" --sessions 1 --out "$dir" >/dev/null
  t1=$(date +%s.%N)
  rec=$(ls "$dir"/recordings/*.mcap | head -1)
  bytes=$(stat -c %s "$rec")
  /usr/bin/time -v "$BIN" -q extract --recording "$rec" --out "$dir/frames" \
    >/dev/null 2>"$dir/time.txt" || { cat "$dir/time.txt"; exit 1; }
  peak_kb=$(awk -F': ' '/Maximum resident set size/ {print $2}' "$dir/time.txt")
  wall=$(awk -F': ' '/Elapsed \(wall clock\)/ {print $2}' "$dir/time.txt" |
    awk -F: '{ if (NF == 3) print $1*3600 + $2*60 + $3; else print $1*60 + $2 }')
  awk -v m="$m" -v b="$bytes" -v s="$(echo "$t1 - $t0" | bc)" -v w="$wall" -v k="$peak_kb" \
    'BEGIN { printf "%-8s %10.0f %10.1f %12.1f %10.0f %9.1f\n", m, b/1e6, s, w, k/1024, b/1e6/w }'
  rm -rf "$dir"
done
