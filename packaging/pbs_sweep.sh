#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# One PBS Pro array subjob per point of an oceanrl study, then one merge job.
#
#   N=$(oceanrl sweep --config study.json --list | wc -l)
#   jid=$(qsub -J 0-$((N-1)) -v STUDY=$PWD/study.json,OUT=$PWD/results packaging/pbs_sweep.sh)
#   qsub -W depend=afterok:$jid -- /usr/bin/env oceanrl merge $PWD/results
#
# (qsub passes no arguments to a job script: the study and the folder come as STUDY and OUT,
# or as $1 and $2 when the script is run by hand.) Each subjob trains all seeds of point
# PBS_ARRAY_INDEX on the ncpus it was given (NCPUS) and writes results/runs/<point>_seed<k>/;
# the layout is the same as a one-machine `oceanrl sweep`. The -J on the qsub line overrides
# the placeholder range below. OCEANRL=/path/to/oceanrl selects the executable.
#PBS -N oceanrl-sweep
#PBS -J 0-1
#PBS -l select=1:ncpus=4
#PBS -l walltime=01:00:00
#PBS -j oe
set -euo pipefail
config=${STUDY:-${1:?usage: STUDY=study.json OUT=dir pbs_sweep.sh (or pbs_sweep.sh STUDY OUT)}}
out=${OUT:-${2:?usage: STUDY=study.json OUT=dir pbs_sweep.sh (or pbs_sweep.sh STUDY OUT)}}
index=${PBS_ARRAY_INDEX:?run as an array job (qsub -J 0-N)}
oceanrl=${OCEANRL:-oceanrl}
[ -z "${PBS_O_WORKDIR:-}" ] || cd "$PBS_O_WORKDIR"
threads=()
[ -z "${NCPUS:-}" ] || threads=(--threads "$NCPUS")
"$oceanrl" sweep --config "$config" --out "$out" --only "$index" "${threads[@]}" --resume --quiet
