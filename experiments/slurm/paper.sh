#!/bin/bash
# The paper's classifications on a Slurm cluster, in one command:
#
#   experiments/slurm/paper.sh CORPUS
#
# submits, each stage waiting for the one before (--dependency=afterok):
#   1. extract: one array task per recording      (extract.sbatch)  -> CORPUS/frames/
#   2. label: one array task per session          (label.sbatch)    -> CORPUS/labels/
#   3. join the labels                            (engage merge)    -> CORPUS/corpus.parquet
#   4. cross-validate: one array per cv config of experiments/cv/, one task per fold
#                                                 (cv.sbatch)       -> RESULTS/<name>.foldI.json
#   5. join each config's folds                   (engage cv merge) -> RESULTS/<name>.json
#   6. the tables of every classification         (engage cv table) -> RESULTS/tables/
# and prints the job ids. Settings (environment): ENGAGE (default: engage on PATH);
# RESULTS (results); CONFIGS (default: every experiments/cv/*.toml); PARTITION, ACCOUNT;
# per-stage resources EXTRACT_CPUS/EXTRACT_MEM, LABEL_CPUS/LABEL_MEM, CV_CPUS/CV_MEM
# (defaults fit a small node: 1 CPU, 2G, 2G, 4G) and the TIME of each stage as in the
# .sbatch files. LABEL_ARGS passes options to engage label (e.g. --overrides FILE).
set -euo pipefail
CORPUS=${1:?usage: paper.sh CORPUS_DIR}
HERE=$(dirname "$0")
ROOT=$(cd "$HERE/../.." && pwd)
ENGAGE=${ENGAGE:-engage}
if ! command -v "$ENGAGE" >/dev/null 2>&1; then
    echo "paper.sh: engage not found (ENGAGE=$ENGAGE). Build it (cargo build --release) and set ENGAGE=\$PWD/target/release/engage, or put engage on PATH." >&2
    exit 127
fi
ENGAGE=$(realpath "$(command -v "$ENGAGE")")
export ENGAGE PARTITION="${PARTITION:-}" ACCOUNT="${ACCOUNT:-}"
RESULTS=${RESULTS:-results}
export RESULTS
if [ -n "${CONFIGS:-}" ]; then
    read -r -a CFGS <<<"$CONFIGS"
else
    CFGS=("$ROOT"/experiments/cv/*.toml)
fi
sb_opts=(--parsable ${PARTITION:+--partition="$PARTITION"} ${ACCOUNT:+--account="$ACCOUNT"})

ext=$(CPUS=${EXTRACT_CPUS:-1} MEM=${EXTRACT_MEM:-2G} TIME=${EXTRACT_TIME:-01:00:00} \
    "$HERE/extract.sbatch" "$CORPUS")
echo "extract   $ext"
lab=$(CPUS=${LABEL_CPUS:-1} MEM=${LABEL_MEM:-2G} TIME=${LABEL_TIME:-00:30:00} DEPEND=afterok:$ext \
    "$HERE/label.sbatch" "$CORPUS")
echo "label     $lab"
join=$(sbatch "${sb_opts[@]}" --job-name=engage-label-merge --mem="${LABEL_MEM:-2G}" \
    --output="slurm-%x-%j.out" --dependency="afterok:$lab" \
    --wrap "\"$ENGAGE\" -q merge --out \"$CORPUS/corpus.parquet\" \"$CORPUS\"/labels/*.parquet")
echo "labels    $join"
merges=()
for cfg in "${CFGS[@]}"; do
    name=$(basename "$cfg" .toml)
    cv=$(CPUS=${CV_CPUS:-1} MEM=${CV_MEM:-4G} TIME=${CV_TIME:-04:00:00} DEPEND=afterok:$join \
        "$HERE/cv.sbatch" "$cfg" "$CORPUS/corpus.parquet")
    m=$(sbatch "${sb_opts[@]}" --job-name="engage-cv-merge-$name" --mem=1G \
        --output="slurm-%x-%j.out" --dependency="afterok:$cv" \
        --wrap "\"$ENGAGE\" -q cv merge \"$RESULTS/$name\".fold*.json --out \"$RESULTS/$name.json\"")
    echo "cv        $cv ($name), merge $m"
    merges+=("$m")
done
deps=$(IFS=:; echo "${merges[*]}")
names=()
for cfg in "${CFGS[@]}"; do names+=("\"$RESULTS/$(basename "$cfg" .toml).json\""); done
tables=$(sbatch "${sb_opts[@]}" --job-name=engage-tables --mem=1G \
    --output="slurm-%x-%j.out" --dependency="afterok:$deps" \
    --wrap "\"$ENGAGE\" -q cv table ${names[*]} --out \"$RESULTS/tables\"")
echo "tables    $tables"
