#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# One Slurm array task per point of an oceanrl study, then one merge job.
#
#   N=$(oceanrl sweep --config study.json --list | wc -l)
#   jid=$(sbatch --parsable --array=0-$((N-1)) packaging/slurm_sweep.sh study.json results/)
#   sbatch --dependency=afterok:$jid --wrap "oceanrl merge results/"
#
# Each task trains all seeds of its point on the CPUs Slurm gives it (oceanrl sweep follows
# the task's CPU affinity and SLURM_CPUS_PER_TASK) and writes results/runs/<point>_seed<k>/;
# the layout is the same as a one-machine `oceanrl sweep`. A task can also take several
# points: --array=0-4 with POINTS_PER_TASK=4 runs points 4k to 4k+3 in task k.
# OCEANRL=/path/to/oceanrl selects the executable (default: oceanrl on PATH).
#SBATCH --job-name=oceanrl-sweep
#SBATCH --cpus-per-task=4
#SBATCH --time=01:00:00
#SBATCH --output=oceanrl-sweep-%A_%a.log
set -euo pipefail
config=${1:?usage: slurm_sweep.sh STUDY.json OUT_DIR}
out=${2:?usage: slurm_sweep.sh STUDY.json OUT_DIR}
task=${SLURM_ARRAY_TASK_ID:?run as an array job (sbatch --array=0-N)}
per=${POINTS_PER_TASK:-1}
oceanrl=${OCEANRL:-oceanrl}
points=$("$oceanrl" sweep --config "$config" --list | wc -l)
first=$((task * per))
last=$((first + per - 1))
[ "$last" -lt "$points" ] || last=$((points - 1))
[ "$first" -le "$last" ] || { echo "task $task: no points left (the study has $points)"; exit 0; }
"$oceanrl" sweep --config "$config" --out "$out" --only "$first-$last" --resume --quiet
