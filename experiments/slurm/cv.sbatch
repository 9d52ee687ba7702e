#!/bin/bash
# Cross-validation of one cv config, one fold per Slurm array task
# (engage cv --config CONFIG --fold i), each writing RESULTS/<config name>.fold<i>.json.
#
#   experiments/slurm/cv.sbatch CONFIG [INPUT]   submits itself as an array of one task per
#                                               fold (the count from the config) and prints
#                                               the job id; INPUT replaces the config's input
# After the array, join the folds (exit 3 and a warning when some are missing):
#   engage cv merge RESULTS/<name>.fold*.json --out RESULTS/<name>.json
#
# The cv configs are in experiments/cv/. Resources: CPUS (1), MEM (4G), TIME (04:00:00),
# PARTITION, ACCOUNT, DEPEND as in extract.sbatch; RESULTS (results); ENGAGE is the engage
# binary (default: engage on PATH). An SVM fold of the full paper corpus wants more memory
# (MEM=16G) for its kernel cache and training set; an MLP fold uses CPUS threads.
#SBATCH --job-name=engage-cv
#SBATCH --cpus-per-task=1
#SBATCH --mem=4G
#SBATCH --time=04:00:00
#SBATCH --output=slurm-%x-%A_%a.out
set -euo pipefail
CONFIG=${1:?usage: cv.sbatch CONFIG [INPUT]}
INPUT=${2:-}
RESULTS=${RESULTS:-results}
ENGAGE=${ENGAGE:-engage}
if ! command -v "$ENGAGE" >/dev/null 2>&1; then
    echo "cv.sbatch: engage not found (ENGAGE=$ENGAGE). Build it (cargo build --release) and set ENGAGE=\$PWD/target/release/engage, or put engage on PATH." >&2
    exit 127
fi
NAME=$(basename "$CONFIG" .toml)
ARGS=(--config "$CONFIG")
[ -z "$INPUT" ] || ARGS+=(--input "$INPUT")

if [ -z "${SLURM_JOB_ID:-}" ]; then
    # The jobs get the binary by its absolute path: a compute node's PATH may differ.
    ENGAGE=$(realpath "$(command -v "$ENGAGE")")
    FOLDS=$("$ENGAGE" -q cv "${ARGS[@]}" --count-folds)
    export ENGAGE RESULTS
    exec sbatch --parsable --array=0-$((FOLDS - 1)) --job-name="engage-cv-$NAME" \
        --cpus-per-task="${CPUS:-1}" --mem="${MEM:-4G}" --time="${TIME:-04:00:00}" \
        ${PARTITION:+--partition="$PARTITION"} ${ACCOUNT:+--account="$ACCOUNT"} \
        ${DEPEND:+--dependency="$DEPEND"} "$0" "$@"
fi

export RAYON_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}
FOLD=${SLURM_ARRAY_TASK_ID:?submit cv.sbatch as an array (run it with bash to have it submit itself)}
mkdir -p "$RESULTS"
exec "$ENGAGE" -q cv "${ARGS[@]}" --fold "$FOLD" --out "$RESULTS/$NAME.fold$FOLD.json"
