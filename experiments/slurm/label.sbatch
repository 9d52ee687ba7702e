#!/bin/bash
# Labels of a corpus, one session per Slurm array task (engage label --corpus DIR --session S
# writes DIR/labels/S.parquet); after the array, join them into DIR/corpus.parquet, the table
# `engage label --corpus DIR` writes:
#   engage merge --out DIR/corpus.parquet DIR/labels/*.parquet
#
#   experiments/slurm/label.sbatch CORPUS        submits itself as an array of one task per
#                                               recording and prints the job id
#   sbatch experiments/slurm/label.sbatch CORPUS     (no --array) labels the corpus in one job
#
# Label contradictions left for review are a warning (exit 0 here, so that dependent jobs
# run); they are listed in the job's output. Extra `engage label` options go in LABEL_ARGS
# (for example "--overrides overrides.csv --params experiments/paper.toml").
# Resources: CPUS (1), MEM (2G), TIME (00:30:00), PARTITION, ACCOUNT, DEPEND as in
# extract.sbatch; ENGAGE is the engage binary (default: engage on PATH).
#SBATCH --job-name=engage-label
#SBATCH --cpus-per-task=1
#SBATCH --mem=2G
#SBATCH --time=00:30:00
#SBATCH --output=slurm-%x-%A_%a.out
set -euo pipefail
CORPUS=${1:?usage: label.sbatch CORPUS_DIR}
ENGAGE=${ENGAGE:-engage}
if ! command -v "$ENGAGE" >/dev/null 2>&1; then
    echo "label.sbatch: engage not found (ENGAGE=$ENGAGE). Build it (cargo build --release) and set ENGAGE=\$PWD/target/release/engage, or put engage on PATH." >&2
    exit 127
fi

sessions() {
    local dir=$CORPUS/recordings
    [ -d "$dir" ] || dir=$CORPUS
    find "$dir" -maxdepth 1 -type f \( -name '*.mcap' -o -name '*.bag' \) -printf '%f\n' |
        sed -E 's/\.(mcap|bag)$//' | LC_ALL=C sort -u
}
mapfile -t SESSIONS < <(sessions)
if [ "${#SESSIONS[@]}" -eq 0 ]; then
    echo "label.sbatch: no .mcap or .bag recordings in $CORPUS/recordings" >&2
    exit 1
fi

if [ -z "${SLURM_JOB_ID:-}" ]; then
    # The jobs get the binary by its absolute path: a compute node's PATH may differ.
    ENGAGE=$(realpath "$(command -v "$ENGAGE")")
    export ENGAGE LABEL_ARGS="${LABEL_ARGS:-}"
    exec sbatch --parsable --array=0-$((${#SESSIONS[@]} - 1)) \
        --cpus-per-task="${CPUS:-1}" --mem="${MEM:-2G}" --time="${TIME:-00:30:00}" \
        ${PARTITION:+--partition="$PARTITION"} ${ACCOUNT:+--account="$ACCOUNT"} \
        ${DEPEND:+--dependency="$DEPEND"} "$0" "$CORPUS"
fi

export RAYON_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}
# shellcheck disable=SC2206 # LABEL_ARGS is a list of words
EXTRA=(${LABEL_ARGS:-})
if [ -n "${SLURM_ARRAY_TASK_ID:-}" ]; then
    SESSION=${SESSIONS[$SLURM_ARRAY_TASK_ID]:?array task $SLURM_ARRAY_TASK_ID: the corpus has ${#SESSIONS[@]} sessions}
    EXTRA+=(--session "$SESSION")
fi
rc=0
"$ENGAGE" -q label --corpus "$CORPUS" "${EXTRA[@]}" || rc=$?
if [ "$rc" -eq 3 ]; then
    echo "label.sbatch: contradictions left for review (see above and $CORPUS/review/)" >&2
    rc=0
fi
exit "$rc"
