#!/bin/bash
# One Slurm array task per point of an oceanrl study, then one merge job.
#
#   N=$(oceanrl sweep --config study.json --list | wc -l)
#   jid=$(sbatch --parsable --array=0-$((N-1)) packaging/slurm_sweep.sh study.json results/)
#   sbatch --dependency=afterok:$jid --wrap "oceanrl merge results/"
#
# Each task trains all seeds of its point on the cores Slurm gives it and writes
# results/runs/<point>_seed<k>/; the layout is the same as a one-machine `oceanrl sweep`.
#SBATCH --job-name=oceanrl-sweep
#SBATCH --cpus-per-task=4
#SBATCH --time=01:00:00
#SBATCH --output=oceanrl-sweep-%A_%a.log
set -euo pipefail
config=${1:?usage: slurm_sweep.sh STUDY.json OUT_DIR}
out=${2:?usage: slurm_sweep.sh STUDY.json OUT_DIR}
oceanrl sweep --config "$config" --out "$out" --only "${SLURM_ARRAY_TASK_ID:?run as an array job}" \
  --threads "${SLURM_CPUS_PER_TASK:-1}" --resume --quiet
