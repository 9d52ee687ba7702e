#!/bin/bash
# One fold per array task:  sbatch --array=0-9 experiments/slurm/cv.sbatch experiments/first_svm_multimodal.toml
#SBATCH --job-name=engage-cv
#SBATCH --cpus-per-task=8
#SBATCH --mem=16G
#SBATCH --time=04:00:00
set -euo pipefail
CONFIG=${1:?experiment config}
NAME=$(basename "$CONFIG" .toml)
export RAYON_NUM_THREADS=$SLURM_CPUS_PER_TASK
engage -q cv --config "$CONFIG" --fold "$SLURM_ARRAY_TASK_ID" --out "results/$NAME.fold$SLURM_ARRAY_TASK_ID.json"
# After the array:  engage cv merge results/$NAME.fold*.json --out results/$NAME.json
