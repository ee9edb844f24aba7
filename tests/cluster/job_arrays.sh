#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Runs a tiny study through a job-array script of packaging/ as the scheduler would (one
# process per array index, with the index in SLURM_ARRAY_TASK_ID or PBS_ARRAY_INDEX), or
# through GNU parallel, then `oceanrl merge`, and checks that summary.csv holds every run
# and equals the summary of the same study run as one `oceanrl sweep`.
#
#   job_arrays.sh slurm|pbs|parallel OCEANRL_EXE SOURCE_DIR
#
# Exit 77 (a skip for CTest) when GNU parallel is needed and missing.
set -euo pipefail
mode=${1:?usage: job_arrays.sh slurm|pbs|parallel OCEANRL_EXE SOURCE_DIR}
export OCEANRL=${2:?}
src=${3:?}
work=$(mktemp -d "${TMPDIR:-/tmp}/oceanrl_job_arrays_${mode}_XXXXXX")
trap 'rm -rf "$work"' EXIT

cat >"$work/study.json" <<JSON
{"name": "arrays", "seeds": 2,
 "base": {"data": {"path": "$src/data/caroms_scb_san_pedro_bay_surface_20220101.nc"},
          "learner": {"episodes": 15}, "environment": {"max_steps": 120}},
 "parameters": [{"name": "lambda", "values": [0.5, 0.9]},
                {"name": "epsilon", "values": [0.1, 0.2]}]}
JSON
points=$("$OCEANRL" sweep --config "$work/study.json" --list | wc -l)
[ "$points" -eq 4 ] || { echo "expected 4 points, --list gave $points"; exit 1; }
out="$work/out"

case "$mode" in
  slurm)
    # Two points per task: tasks 0 and 1 cover points 0-3; task 2 finds none left.
    for task in 0 1 2; do
      SLURM_ARRAY_TASK_ID=$task SLURM_CPUS_PER_TASK=1 POINTS_PER_TASK=2 \
        bash "$src/packaging/slurm_sweep.sh" "$work/study.json" "$out"
    done
    ;;
  pbs)
    for index in $(seq 0 $((points - 1))); do
      (cd "$work" && PBS_ARRAY_INDEX=$index PBS_O_WORKDIR="$work" NCPUS=1 STUDY=study.json OUT=out \
        bash "$src/packaging/pbs_sweep.sh")
    done
    ;;
  parallel)
    if ! command -v parallel >/dev/null; then
      echo "GNU parallel is not installed (packaging/install-deps.sh installs it): skipped"
      exit 77
    fi
    MERGE_OPTIONS="--no-plots --quiet" bash "$src/packaging/parallel_sweep.sh" "$work/study.json" "$out" 2
    ;;
  *) echo "unknown mode $mode"; exit 2 ;;
esac

[ -f "$out/summary.csv" ] || "$OCEANRL" merge "$out" --no-plots --quiet

# Every run of the study, once.
expected=$("$OCEANRL" sweep --config "$work/study.json" --list | awk '{print $2 "_seed1"; print $2 "_seed2"}' | sort)
got=$(tail -n +2 "$out/summary.csv" | cut -d, -f1 | sort)
if [ "$expected" != "$got" ]; then
  echo "summary.csv runs differ from the study's:"
  diff <(echo "$expected") <(echo "$got") || true
  exit 1
fi
[ "$(echo "$got" | wc -l)" -eq 8 ] || { echo "expected 8 runs"; exit 1; }
head -1 "$out/summary.csv" | grep -q '^run,point,condition,depth_m,parameter,value,seed,episodes,' ||
  { echo "summary.csv header changed: $(head -1 "$out/summary.csv")"; exit 1; }

# The same numbers as one process running the whole study.
"$OCEANRL" sweep --config "$work/study.json" --out "$work/whole" --no-plots --quiet
cmp "$work/whole/summary.csv" "$out/summary.csv" || { echo "summary.csv differs from one sweep"; exit 1; }
echo "$mode: all $(echo "$got" | wc -l) runs in summary.csv"
