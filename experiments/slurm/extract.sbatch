#!/bin/bash
# One session per array task:  sbatch --array=0-$(($(ls corpus/recordings/*.mcap | wc -l)-1)) experiments/slurm/extract.sbatch corpus
#SBATCH --job-name=engage-extract
#SBATCH --cpus-per-task=4
#SBATCH --mem=8G
#SBATCH --time=01:00:00
set -euo pipefail
CORPUS=${1:-corpus}
mapfile -t SESSIONS < <(ls "$CORPUS"/recordings/*.mcap | xargs -n1 basename | sed 's/\.mcap$//' | sort)
SESSION=${SESSIONS[$SLURM_ARRAY_TASK_ID]}
export RAYON_NUM_THREADS=$SLURM_CPUS_PER_TASK
engage -q extract --corpus "$CORPUS" --session "$SESSION"
# After the array: label the whole corpus (one job), or join the frames into one table:
#   engage label --corpus "$CORPUS"
#   engage merge --out "$CORPUS"/frames.parquet "$CORPUS"/frames/*.parquet
