#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The dynamic-currents table of the README: trains one policy on the default SCB mission with
# currents changing in time over the file's 25 hours (`--preset best --time-varying
# --tile-time` and the options below), then replays it greedily from every model hour as the
# start hour (`evaluate --all-hours --time-varying`) against each hour's time-dependent
# optimum, and prints per hour whether the greedy path reaches the goal, its steps, the
# optimal steps and the optimality gap, and a summary line.
#   usage: scripts/dynamic_suite.sh [OUT_DIR] [--table-only | TRAIN OPTIONS ...]
#          (default OUT_DIR results/dynamic_suite; default options --seed 1
#          --random-start-hour --time-tiles 2; any option given replaces those two; --table-only prints the
#          table of a suite already run into OUT_DIR; OCEANRL=path picks the executable)
set -euo pipefail
cd "$(dirname "$0")/.."
out=results/dynamic_suite
if [[ $# -gt 0 && $1 != --* ]]; then out=$1; shift; fi
run=1
exe=${OCEANRL:-build/app/oceanrl}
if [[ ${1:-} == --table-only ]]; then run=0; shift; fi
(($# > 0)) || set -- --seed 1 --random-start-hour --time-tiles 2
if ((run)); then
  mkdir -p "$out"
  start=$(date +%s)
  "$exe" train --preset best --time-varying --tile-time "$@" \
    --out "$out/train" --overwrite --quiet
  "$exe" evaluate --policy "$out/train/policy.nc" --all-hours --time-varying \
    --out "$out/hours" --overwrite --quiet
  echo "suite ran in $(($(date +%s) - start)) s" >&2
fi

awk -F, -v train="$(awk -F: '/"training_time_s"/ { gsub(/[ ,]/, "", $2); print $2; exit }' \
  "$out/train/summary.json")" '
  NR == 1 { for (k = 1; k <= NF; ++k) col[$k] = k
            print "| start hour (UTC) | greedy reaches goal | steps | optimal steps | gap |"
            print "| --- | --- | --- | --- | --- |"; next }
  {
    ok = $col["reached_goal"] == 1; g = $col["optimality_gap"] + 0
    printf "| %d (%s) | %s | %s | %s | %s |\n", $col["time_index"], substr($col["time"], 12, 5),
           ok ? "yes" : "no", $col["steps"], $col["optimal_steps"], ok ? sprintf("%.3f", g) : "-"
    ++n
    if (ok) { ++r; sum += g; if (g > w) w = g; if (g <= 1.10) ++within }
  }
  END {
    printf "\n%d of %d start hours reach the goal; gap mean %s, worst %s; %d of %d hours within 1.10;" \
           " training %.2f s\n", r, n, r ? sprintf("%.3f", sum / r) : "-",
           r == n ? sprintf("%.3f", w) : "fails", within, n, train
  }' "$out/hours/hours.csv"
