#!/bin/bash
# Frames of a corpus, one session per Slurm array task (engage extract --corpus DIR --session S).
#
#   experiments/slurm/extract.sbatch CORPUS      submits itself as an array of one task per
#                                               recording (.mcap or .bag) and prints the job id
#   sbatch experiments/slurm/extract.sbatch CORPUS   (no --array) extracts the whole corpus in one job
#
# Resources come from variables with defaults that fit a small node; set them to scale up:
#   CPUS (1), MEM (2G), TIME (01:00:00), PARTITION, ACCOUNT (cluster defaults), DEPEND (a
#   --dependency such as afterok:123). ENGAGE is the engage binary (default: engage on PATH).
# Paths are relative to the directory the job is submitted from. Exit code 3 of engage
# (finished with warnings) ends the job successfully, the warnings in its output.
#SBATCH --job-name=engage-extract
#SBATCH --cpus-per-task=1
#SBATCH --mem=2G
#SBATCH --time=01:00:00
#SBATCH --output=slurm-%x-%A_%a.out
set -euo pipefail
CORPUS=${1:?usage: extract.sbatch CORPUS_DIR}
ENGAGE=${ENGAGE:-engage}
if ! command -v "$ENGAGE" >/dev/null 2>&1; then
    echo "extract.sbatch: engage not found (ENGAGE=$ENGAGE). Build it (cargo build --release) and set ENGAGE=\$PWD/target/release/engage, or put engage on PATH." >&2
    exit 127
fi

# Session ids: the stems of the corpus's recordings, in byte order (as engage sorts them).
sessions() {
    local dir=$CORPUS/recordings
    [ -d "$dir" ] || dir=$CORPUS
    find "$dir" -maxdepth 1 -type f \( -name '*.mcap' -o -name '*.bag' \) -printf '%f\n' |
        sed -E 's/\.(mcap|bag)$//' | LC_ALL=C sort -u
}
mapfile -t SESSIONS < <(sessions)
if [ "${#SESSIONS[@]}" -eq 0 ]; then
    echo "extract.sbatch: no .mcap or .bag recordings in $CORPUS/recordings" >&2
    exit 1
fi

if [ -z "${SLURM_JOB_ID:-}" ]; then
    # The jobs get the binary by its absolute path: a compute node's PATH may differ.
    ENGAGE=$(realpath "$(command -v "$ENGAGE")")
    export ENGAGE
    exec sbatch --parsable --array=0-$((${#SESSIONS[@]} - 1)) \
        --cpus-per-task="${CPUS:-1}" --mem="${MEM:-2G}" --time="${TIME:-01:00:00}" \
        ${PARTITION:+--partition="$PARTITION"} ${ACCOUNT:+--account="$ACCOUNT"} \
        ${DEPEND:+--dependency="$DEPEND"} "$0" "$CORPUS"
fi

export RAYON_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}
ONLY=()
if [ -n "${SLURM_ARRAY_TASK_ID:-}" ]; then
    SESSION=${SESSIONS[$SLURM_ARRAY_TASK_ID]:?array task $SLURM_ARRAY_TASK_ID: the corpus has ${#SESSIONS[@]} sessions}
    ONLY=(--session "$SESSION")
fi
# Exit code 3 (messages skipped in a damaged recording) is a warning: the frames are
# written and the next stages run; the job's output lists the skips.
rc=0
"$ENGAGE" -q extract --corpus "$CORPUS" "${ONLY[@]}" || rc=$?
if [ "$rc" -eq 3 ]; then
    echo "extract.sbatch: messages skipped (see above)" >&2
    rc=0
fi
exit "$rc"
