#!/usr/bin/env bash
# Is there a systematic accuracy difference between engage's MLP and Weka 3.6's
# MultilayerPerceptron (defaults: -L 0.3 -M 0.2 -N 500 -V 0 -S 0 -E 20 -H a)?
# For each data seed: the data of benches/bench_data.py (N x 32, 5 classes) and its 10
# folds; Weka with -S 0 on every fold (one JVM per fold, the same ARFF rows); engage with
# initial-weight/shuffle seeds 0..S-1 on the same folds. Prints, per data seed, pooled
# accuracies, then the mean paired difference engage(seed 0) - Weka over all folds with its
# standard error, next to the spread of engage's own accuracy over its seeds (a systematic
# difference is one that stands out of that spread), and the CPU seconds per fold of each.
# Usage: benches/compare_weka_seeds.sh [N=4000] [DATA_SEEDS="0 1 2 3"] [ENGAGE_SEEDS=5] [EPOCHS=500]
set -euo pipefail
N=${1:-4000}
DATA_SEEDS=${2:-"0 1 2 3"}
ESEEDS=${3:-5}
EPOCHS=${4:-500}
HERE=$(cd "$(dirname "$0")" && pwd)
ENGAGE=${ENGAGE:-$HERE/../target/release/engage}
WEKA=${WEKA_JAR:-/usr/share/java/weka.jar}
if [ ! -f "$WEKA" ]; then echo "Weka not installed ($WEKA): apt-get install weka"; exit 0; fi
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
echo "data: $N x 32, 5 classes, 10 folds, MLP with Weka's defaults, $EPOCHS epochs"
for DS in $DATA_SEEDS; do
  D="$TMP/d$DS"; mkdir -p "$D"
  python3 -c "
import sys; sys.path.insert(0, '$HERE')
import bench_data
x, y, fold, names = bench_data.make($N, seed=$DS, path='$D/bench.csv')
classes = sorted(set(y))
def arff(path, rows):
    with open(path, 'w') as fh:
        fh.write('@relation bench\n')
        for nm in names: fh.write(f'@attribute {nm} numeric\n')
        fh.write('@attribute label {' + ','.join(classes) + '}\n@data\n')
        for i in rows: fh.write(','.join(f'{v:.6g}' for v in x[i]) + ',' + y[i] + '\n')
for f in range(10):
    arff(f'$D/train{f}.arff', [i for i in range(len(y)) if fold[i] != f])
    arff(f'$D/test{f}.arff', [i for i in range(len(y)) if fold[i] == f])
"
  FEATURES=$(head -1 "$D/bench.csv" | cut -d, -f1-32)
  for S in $(seq 0 $((ESEEDS - 1))); do
    /usr/bin/time -o "$D/engage$S.cpu" -f "%U %S" \
      "$ENGAGE" -q cv --input "$D/bench.csv" --class label --model mlp --features "$FEATURES" \
      --fold-kind logo --group fold --epochs "$EPOCHS" --seed "$S" --json > "$D/engage$S.json"
  done
  for f in $(seq 0 9); do
    /usr/bin/time -o "$D/weka$f.cpu" -f "%U %S" java -Xmx2g -cp "$WEKA" weka.classifiers.functions.MultilayerPerceptron -L 0.3 -M 0.2 \
      -N "$EPOCHS" -V 0 -S 0 -E 20 -H a -t "$D/train$f.arff" -T "$D/test$f.arff" -o > "$D/weka$f.txt"
  done
done
python3 - "$TMP" "$DATA_SEEDS" "$ESEEDS" <<'EOF'
import json, re, statistics as st, sys
tmp, seeds, es = sys.argv[1], sys.argv[2].split(), int(sys.argv[3])
def weka(path):
    t = open(path).read()
    t = t[t.index("Error on test data"):]
    n = int(re.search(r"Total Number of Instances\s+(\d+)", t).group(1))
    ok = int(re.search(r"Correctly Classified Instances\s+(\d+)", t).group(1))
    return ok, n
def cpu(path):
    return sum(map(float, open(path).read().split()[-2:]))
diffs, spread, t_e, t_w = [], [], 0.0, 0.0
for ds in seeds:
    d = f"{tmp}/d{ds}"
    w = [weka(f"{d}/weka{f}.txt") for f in range(10)]
    e = []
    for s in range(es):
        r = json.load(open(f"{d}/engage{s}.json"))
        by = {int(x["test_groups"][0]): x["metrics"]["accuracy"] for x in r["folds"]}
        e.append(([by[f] for f in range(10)], r["accuracy"]))
    wa = sum(o for o, _ in w) / sum(n for _, n in w)
    t_w += sum(cpu(f"{d}/weka{f}.cpu") for f in range(10))
    t_e += sum(cpu(f"{d}/engage{s}.cpu") for s in range(es)) / es
    ea = [acc for _, acc in e]
    for f in range(10):
        diffs.append(100 * (e[0][0][f] - w[f][0] / w[f][1]))
    spread.append(st.stdev(ea) * 100 if len(ea) > 1 else float("nan"))
    print(f"data seed {ds}: Weka {wa:.4f}; engage seed 0 {ea[0]:.4f} ({100*(ea[0]-wa):+.2f} points); "
          f"engage seeds 0..{es-1}: {min(ea):.4f}..{max(ea):.4f}, mean {st.mean(ea):.4f} ({100*(st.mean(ea)-wa):+.2f} points)")
m = st.mean(diffs); se = st.stdev(diffs) / len(diffs) ** 0.5
print(f"per fold, engage(seed 0) - Weka(-S 0): mean {m:+.2f} points, standard error {se:.2f}, over {len(diffs)} folds")
folds = 10 * len(seeds)
print(f"CPU seconds per fold (user + sys): engage {t_e / folds:.2f} (whole run incl. reading the CSV), "
      f"Weka {t_w / folds:.2f} (JVM start included); engage/Weka = {t_e / t_w:.3f}")
print(f"engage's own sd of pooled accuracy over its {es} seeds: {', '.join(f'{s:.2f}' for s in spread)} points")
EOF
