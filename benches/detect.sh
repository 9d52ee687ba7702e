#!/usr/bin/env bash
# Times `engage detect` on simulated sessions that were not in training: per-frame decision
# latency (median, p99), replay speed (recording time / wall time, extraction included) and
# peak RSS. Usage:
#   benches/detect.sh                              # CI config without RGB, in a temporary
#                                                  # directory: train on all sessions but the
#                                                  # last, detect on the last
#   RGB=1 benches/detect.sh                        # the same with the camera (faces run)
#   benches/detect.sh DIR TRAIN_SESSIONS DETECT_SESSIONS   # an extracted and labelled corpus,
#                                                  # comma-separated session ids
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --quiet
bin=./target/release/engage
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
if [ $# -ge 3 ]; then
    corpus="$1"; train="$2"; detect="$3"
else
    corpus="$tmp/corpus"
    rgb=--no-rgb
    [ "${RGB:-0}" = 1 ] && rgb=
    $bin -q simulate --config experiments/sim/ci.toml --out "$corpus" $rgb
    $bin -q extract --corpus "$corpus"
    $bin -q label --corpus "$corpus" || [ $? -eq 3 ]
    sessions=$(ls "$corpus/recordings" | sed 's/\.mcap$//' | sort)
    detect=$(echo "$sessions" | tail -1)
    train=$(echo "$sessions" | head -n -1 | paste -sd,)
fi
$bin -q train --input "$corpus/corpus.parquet" --model svm --features multimodal32 \
    --sessions "$train" --out "$tmp/m.engage-model"
recs=$(echo "$detect" | tr ',' '\n' | sed "s|^|$corpus/recordings/|; s|$|.mcap|" | paste -sd,)
/usr/bin/time -v $bin -q detect --model "$tmp/m.engage-model" --recording "$recs" --json \
    > "$tmp/report.json" 2> "$tmp/time.txt"
python3 - "$tmp/report.json" "$tmp/time.txt" "$(nproc)" <<'PY'
import json, re, sys
reports = json.load(open(sys.argv[1]))
rss = re.search(r"Maximum resident set size \(kbytes\): (\d+)", open(sys.argv[2]).read())
for r in reports:
    print(f"{r['session']}: {r['frames']} frames ({r['duration_s']:.0f} s), "
          f"latency from final frame to decision median {r['latency']['median_ms']:.3f} ms, "
          f"p99 {r['latency']['p99_ms']:.3f} ms, max {r['latency']['max_ms']:.3f} ms "
          f"(decision alone median {r['compute']['median_ms']:.3f} ms); "
          f"replay {r['realtime_factor']:.0f}x real time "
          f"(wall {r['wall_seconds']:.2f} s, in the decisions {r['decide_seconds']:.2f} s)")
dur = sum(r["duration_s"] for r in reports)
wall = sum(r["wall_seconds"] for r in reports)
print(f"all: {dur:.0f} s of recording in {wall:.2f} s: {dur / wall:.0f}x real time on {sys.argv[3]} cores; "
      f"peak RSS {int(rss.group(1)) / 1024:.0f} MB" if rss else "")
PY
