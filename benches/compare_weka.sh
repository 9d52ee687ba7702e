#!/usr/bin/env bash
# Side-by-side MLP: Weka's MultilayerPerceptron (defaults: -L 0.3 -M 0.2 -N 500 -V 0 -S 0
# -E 20 -H a) vs `engage cv --model mlp` on the same data and the same fold(s): the CSV of
# benches/bench_data.py, exported to ARFF per fold. Prints accuracies, times and the ratio.
# Usage: benches/compare_weka.sh [N=10000] [FOLD=0] [EPOCHS=500]
set -euo pipefail
N=${1:-10000}
FOLD=${2:-0}
EPOCHS=${3:-500}
HERE=$(cd "$(dirname "$0")" && pwd)
ENGAGE=${ENGAGE:-$HERE/../target/release/engage}
WEKA=${WEKA_JAR:-/usr/share/java/weka.jar}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
python3 -c "
import sys; sys.path.insert(0, '$HERE')
import bench_data
n, f, tmp = $N, $FOLD, '$TMP'
x, y, fold, names = bench_data.make(n, path=tmp + '/bench.csv')
classes = sorted(set(y))
def arff(path, rows):
    with open(path, 'w') as fh:
        fh.write('@relation bench\n')
        for nm in names: fh.write(f'@attribute {nm} numeric\n')
        fh.write('@attribute label {' + ','.join(classes) + '}\n@data\n')
        for i in rows: fh.write(','.join(f'{v:.6g}' for v in x[i]) + ',' + y[i] + '\n')
arff(tmp + '/train.arff', [i for i in range(n) if fold[i] != f])
arff(tmp + '/test.arff', [i for i in range(n) if fold[i] == f])
"
echo "data: $N x 32, 5 classes, fold $FOLD of 10, MLP (Weka defaults), $EPOCHS epochs"
FEATURES=$(head -1 "$TMP/bench.csv" | cut -d, -f1-32)
t0=$(date +%s.%N)
ENG=$("$ENGAGE" -q cv --input "$TMP/bench.csv" --class label --model mlp --features "$FEATURES" \
  --fold-kind logo --group fold --fold "$FOLD" --epochs "$EPOCHS" --json)
t1=$(date +%s.%N)
ACC_E=$(printf '%s' "$ENG" | python3 -c "import json,sys; print(json.load(sys.stdin)['accuracy'])")
T_E=$(echo "$t1 - $t0" | bc -l)
echo "engage: accuracy $ACC_E, $T_E s"
if [ ! -f "$WEKA" ]; then echo "Weka not installed ($WEKA)"; exit 0; fi
t0=$(date +%s.%N)
java -Xmx4g -cp "$WEKA" weka.classifiers.functions.MultilayerPerceptron -L 0.3 -M 0.2 -N "$EPOCHS" -V 0 -S 0 -E 20 -H a \
  -t "$TMP/train.arff" -T "$TMP/test.arff" -o > "$TMP/weka.txt"
t1=$(date +%s.%N)
T_W=$(echo "$t1 - $t0" | bc -l)
ACC_W=$(awk '/Error on test data/{t=1} t && /Correctly Classified Instances/{print $(NF-1)/100; exit}' "$TMP/weka.txt")
echo "weka:   accuracy $ACC_W, $T_W s"
python3 -c "print(f'accuracy difference {100*($ACC_E-$ACC_W):+.2f} points; speed-up x{$T_W/$T_E:.2f}')"
