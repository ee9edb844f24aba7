#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# How close a whole study comes to the ideal wall time of its runs on N cores.
#   ideal = (sum of the runs' training times, summary.json training_time_s) / N
#   ratio = wall / ideal       (1.00 = nothing but training, perfectly spread over the cores)
# Wall is the whole `oceanrl sweep` command: loading the fields, planning the missions,
# training, writing the run folders, the tables and the figure.
#
# usage: bench/study_efficiency.sh [OCEANRL] [--repeats N] [--threads N] [SWEEP OPTIONS...]
#   default: build/app/oceanrl, 3 repeats, 2 threads, --preset fig7
# Prints one line per repeat and the median (min-max) of the ratio.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
exe="$here/build/app/oceanrl"
if [[ $# -gt 0 && "$1" != --* ]]; then exe="$1"; shift; fi
repeats=3
threads=2
study=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --repeats) repeats="$2"; shift 2 ;;
    --threads) threads="$2"; shift 2 ;;
    *) study+=("$1"); shift ;;
  esac
done
[[ ${#study[@]} -gt 0 ]] || study=(--preset fig7)
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

ratios=()
for ((k = 1; k <= repeats; ++k)); do
  out="$tmp/study$k"
  t0=$(date +%s.%N)
  "$exe" sweep "${study[@]}" --threads "$threads" --out "$out" --quiet
  t1=$(date +%s.%N)
  line=$(python3 - "$out" "$t0" "$t1" "$threads" <<'PY'
import glob, json, sys
out, t0, t1, cores = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), int(sys.argv[4])
runs = [json.load(open(f))["training_time_s"] for f in glob.glob(out + "/runs/*/summary.json")]
wall = t1 - t0
ideal = sum(runs) / cores
print(f"{wall:.3f} {sum(runs):.3f} {ideal:.3f} {wall / ideal:.3f} {len(runs)}")
PY
)
  read -r wall sum ideal ratio n <<<"$line"
  printf 'repeat %d: %d runs  wall %6.2f s  sum of run times %6.2f s  ideal (/%d cores) %6.2f s  ratio %.3f\n' \
    "$k" "$n" "$wall" "$sum" "$threads" "$ideal" "$ratio"
  ratios+=("$ratio")
  rm -rf "$out"
done
printf '%s\n' "${ratios[@]}" | sort -g | awk '{r[NR]=$1} END {
  m = (NR % 2) ? r[(NR+1)/2] : (r[NR/2] + r[NR/2+1]) / 2
  printf "ratio wall / ideal: median %.3f (min %.3f, max %.3f, %d repeats)\n", m, r[1], r[NR], NR }'
