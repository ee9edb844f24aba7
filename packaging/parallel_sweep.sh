#!/bin/bash
# Runs the points of an oceanrl study as separate processes with GNU parallel (on this
# machine, or on several with --sshlogin), then merges them.
#
#   packaging/parallel_sweep.sh study.json results/ [JOBS]
#
# Every process writes its own results/runs/<point>_seed<k>/ folders; `oceanrl merge`
# then writes results/summary.csv, curves.csv and plots/ as one `oceanrl sweep` would.
set -euo pipefail
config=${1:?usage: parallel_sweep.sh STUDY.json OUT_DIR [JOBS]}
out=${2:?usage: parallel_sweep.sh STUDY.json OUT_DIR [JOBS]}
jobs=${3:-$(nproc)}
points=$(oceanrl sweep --config "$config" --list | wc -l)
seq 0 $((points - 1)) |
  parallel --jobs "$jobs" --halt now,fail=1 \
    oceanrl sweep --config "$config" --out "$out" --only {} --threads 1 --resume --quiet
oceanrl merge "$out"
