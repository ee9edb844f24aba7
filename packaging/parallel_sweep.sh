#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Runs the points of an oceanrl study as separate processes with GNU parallel (on this
# machine, or on several with --sshlogin), then merges them.
#
#   packaging/parallel_sweep.sh study.json results/ [JOBS]
#
# Every process writes its own results/runs/<point>_seed<k>/ folders; `oceanrl merge`
# then writes results/summary.csv, curves.csv and plots/ as one `oceanrl sweep` would.
# OCEANRL=/path/to/oceanrl selects the executable (default: oceanrl on PATH); extra merge
# options (e.g. --no-plots) go in MERGE_OPTIONS.
set -euo pipefail
config=${1:?usage: parallel_sweep.sh STUDY.json OUT_DIR [JOBS]}
out=${2:?usage: parallel_sweep.sh STUDY.json OUT_DIR [JOBS]}
jobs=${3:-$(nproc)}
oceanrl=${OCEANRL:-oceanrl}
command -v parallel >/dev/null || { echo "parallel_sweep.sh: GNU parallel is not installed (apt-get install parallel)" >&2; exit 1; }
points=$("$oceanrl" sweep --config "$config" --list | wc -l)
seq 0 $((points - 1)) |
  parallel --will-cite --jobs "$jobs" --halt now,fail=1 \
    "$oceanrl" sweep --config "$config" --out "$out" --only {} --threads 1 --resume --quiet
# shellcheck disable=SC2086
"$oceanrl" merge "$out" ${MERGE_OPTIONS:-}
