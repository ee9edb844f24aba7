#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The learner-quality study of the README: runs resources/sweeps/learner_quality.json (the
# paper's settings, two intermediate steps and the `best` preset, 10 seeds each, on the
# bundled SCB mission) and prints, per setting, how many greedy paths reach the goal, their
# optimality gap (greedy steps / time-optimal steps; mean and worst) and the training time.
#   usage: packaging/learner_quality.sh [OUT_DIR]   (default results/learner_quality)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-results/learner_quality}
build/app/oceanrl sweep --config resources/sweeps/learner_quality.json --out "$out" --overwrite --quiet
printf '| settings | greedy reaches goal | gap mean | gap worst | training time per run |\n'
printf '| --- | --- | --- | --- | --- |\n'
# summary.csv: run,point,condition,...,greedy_reached_goal(11),...,optimality_gap(15)
conditions=$(tail -n +2 "$out/summary.csv" | cut -d, -f2 | uniq)
for point in $conditions; do
  label=$(grep -m1 ",$point," "$out/summary.csv" | awk -F, '{print $3}')
  stats=$(awk -F, -v p="$point" 'NR > 1 && $2 == p {
      n++; if ($11 == 1) { r++; g = $15 + 0; s += g; if (g > w) w = g } }
      END { printf "%d/%d|%s|%s", r, n, r ? sprintf("%.3f", s / r) : "-",
                   r == n ? sprintf("%.3f", w) : "fails" }' "$out/summary.csv")
  seconds=$(cat "$out"/runs/"${point}"_seed*/summary.json | grep '"training_time_s"' |
            awk -F: '{ gsub(/[ ,]/, "", $2); t += $2; n++ } END { printf "%.2f s", t / n }')
  IFS='|' read -r reach mean worst <<<"$stats"
  printf '| %s | %s | %s | %s | %s |\n' "$label" "$reach" "$mean" "$worst" "$seconds"
done
