#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The learner suite of the README: runs resources/sweeps/learner_suite.json (the `best`
# learner on nine missions over five bundled fields, tiles over the field and over the
# mission, 10 seeds each) and the same missions with the paper's settings (the defaults),
# then prints per mission and setting how many greedy paths reach the goal, their
# optimality gap (greedy steps / time-optimal steps; mean and worst) and the training time
# per run, and overall rows.
#   usage: scripts/learner_suite.sh [OUT_DIR] [--table-only | --seeds N --threads N ...]
#          (default OUT_DIR results/learner_suite; other options go to `oceanrl sweep`;
#          --table-only prints the table of a suite already run into OUT_DIR; OCEANRL=path
#          picks the executable)
set -euo pipefail
cd "$(dirname "$0")/.."
out=results/learner_suite
if [[ $# -gt 0 && $1 != --* ]]; then out=$1; shift; fi
study=resources/sweeps/learner_suite.json
run=1
exe=${OCEANRL:-build/app/oceanrl}
if [[ ${1:-} == --table-only ]]; then run=0; shift; fi
mkdir -p "$out"
# The paper's settings on the same missions: the study with the defaults as its base.
python3 - "$study" "$out/learner_suite_paper.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
s["name"] = "learner_suite_paper"
s["base"] = {}
s.pop("parameters", None)
json.dump(s, open(sys.argv[2], "w"), indent=1)
PY
if ((run)); then
  start=$(date +%s)
  "$exe" sweep --config "$study" --out "$out/best" --overwrite --quiet --no-plots "$@"
  "$exe" sweep --config "$out/learner_suite_paper.json" --out "$out/paper" \
    --overwrite --quiet --no-plots "$@"
  echo "suite ran in $(($(date +%s) - start)) s" >&2
fi

# One table row per point of a study folder, and the overall rows (tagged "all").
rows() {  # rows DIR TAG
  local dir=$1 tag=$2
  for run in "$dir"/runs/*/; do
    t=$(awk -F: '/"training_time_s"/ { gsub(/[ ,]/, "", $2); print $2; exit }' "$run/summary.json")
    echo "$(basename "$run"),$t"
  done >"$dir/times.csv"
  awk -F, -v tag="$tag" '
    NR == FNR { time[$1] = $2; next }
    FNR == 1 { for (k = 1; k <= NF; ++k) col[$k] = k; next }
    {
      p = $col["condition"]; v = ("value" in col) ? $col["value"] : ""
      key = v == "" ? p : p " (tiles over the " v ")"
      group = v == "" ? tag : tag ", tiles over the " v
      if (!(key in n)) order[++m] = key
      if (!(group in gn)) gorder[++gm] = group
      n[key]++; gn[group]++
      s = time[$col["run"]]; sec[key] += s; gsec[group] += s
      if ($col["greedy_reached_goal"] == 1) {
        g = $col["optimality_gap"] + 0
        r[key]++; sum[key] += g; if (g > w[key]) w[key] = g
        gr[group]++; gsum[group] += g; if (g > gw[group]) gw[group] = g
      }
    }
    function line(label, n, r, sum, w, sec) {
      printf "| %s | %d/%d | %s | %s | %.2f s |\n", label, r, n,
             r ? sprintf("%.3f", sum / r) : "-", r == n ? sprintf("%.3f", w) : "fails", sec / n
    }
    END {
      for (k = 1; k <= m; ++k) { x = order[k]; line(tag ": " x, n[x], r[x], sum[x], w[x], sec[x]) }
      for (k = 1; k <= gm; ++k) { x = gorder[k]; line("**all missions, " x "**", gn[x], gr[x], gsum[x], gw[x], gsec[x]) }
    }' "$dir/times.csv" "$dir/summary.csv"
}
printf '| mission (settings) | greedy reaches goal | gap mean | gap worst | training time per run |\n'
printf '| --- | --- | --- | --- | --- |\n'
rows "$out/best" best
[[ -f $out/paper/summary.csv ]] && rows "$out/paper" paper
