#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The dynamic-currents table of the README: trains policies on the default SCB mission with
# currents changing in time over the file's 25 hours (`--preset best --time-varying
# --tile-time` and the options below), one per seed, then replays each greedily from every
# model hour as the start hour (`evaluate --all-hours --time-varying`) against each hour's
# time-dependent optimum, and prints per hour how many seeds' greedy paths reach the goal,
# the optimal steps and the optimality gap over the seeds (mean and worst), and summary
# lines.
#   usage: scripts/dynamic_suite.sh [OUT_DIR] [--table-only | [--seeds LIST] TRAIN OPTIONS ...]
#          (default OUT_DIR results/dynamic_suite; --seeds as `train --seeds`, default 1-10;
#          default options --random-start-hour --time-tiles 2 --episodes 90000 --lambda 0.9;
#          any option given replaces those; --table-only prints the table of a suite already
#          run into OUT_DIR; OCEANRL=path picks the executable)
set -euo pipefail
cd "$(dirname "$0")/.."
out=results/dynamic_suite
if [[ $# -gt 0 && $1 != --* ]]; then out=$1; shift; fi
run=1
exe=${OCEANRL:-build/app/oceanrl}
seeds=1-10
if [[ ${1:-} == --table-only ]]; then run=0; shift; fi
if [[ ${1:-} == --seeds ]]; then seeds=$2; shift 2; fi
(($# > 0)) || set -- --random-start-hour --time-tiles 2 --episodes 90000 --lambda 0.9
if ((run)); then
  mkdir -p "$out"
  start=$(date +%s)
  "$exe" train --preset best --time-varying --tile-time "$@" --seeds "$seeds" \
    --out "$out/train" --overwrite --quiet >/dev/null
  mkdir -p "$out/hours"
  for dir in "$out"/train/seed-*/; do
    "$exe" evaluate --policy "$dir/policy.nc" --all-hours --time-varying \
      --out "$out/hours/$(basename "$dir")" --overwrite --quiet
  done
  echo "suite ran in $(($(date +%s) - start)) s" >&2
fi

python3 - "$out" <<'PY'
import csv, glob, json, os, sys
out = sys.argv[1]
hours = {}  # time index -> list of (reached, gap, steps, optimal steps, time)
train = []
for d in sorted(glob.glob(os.path.join(out, "hours", "seed-*"))):
    seed = os.path.basename(d)
    train.append(json.load(open(os.path.join(out, "train", seed, "summary.json")))["training_time_s"])
    for row in csv.DictReader(open(os.path.join(d, "hours.csv"))):
        ok = row["reached_goal"] == "1"
        hours.setdefault(int(row["time_index"]), []).append(
            (ok, float(row["optimality_gap"]) if ok else None, row["optimal_steps"], row["time"][11:16]))
n = len(train)
print("| start hour (UTC) | greedy reaches goal | optimal steps | gap mean | gap worst |")
print("| --- | --- | --- | --- | --- |")
all_gaps, reached, within_mean, within_worst = [], 0, 0, 0
for h in sorted(hours):
    rows = hours[h]
    gaps = [g for ok, g, _, _ in rows if ok]
    ok = len(gaps)
    reached += ok
    all_gaps += gaps
    mean = sum(gaps) / ok if ok else None
    worst = max(gaps) if ok == len(rows) else None
    within_mean += mean is not None and mean <= 1.10
    within_worst += worst is not None and worst <= 1.10
    print(f"| {h} ({rows[0][3]}) | {ok}/{len(rows)} | {rows[0][2]} | "
          f"{'-' if mean is None else f'{mean:.3f}'} | {'fails' if worst is None else f'{worst:.3f}'} |")
total = sum(len(r) for r in hours.values())
print()
worst = f"{max(all_gaps):.3f}" if reached == total else "fails"
print(f"{n} seeds x {len(hours)} start hours: {reached} of {total} greedy paths reach the goal; "
      f"gap mean {sum(all_gaps) / max(len(all_gaps), 1):.3f}, worst {worst}")
print(f"hours with the mean gap within 1.10: {within_mean} of {len(hours)}; with every seed within "
      f"1.10: {within_worst} of {len(hours)}; training {sum(train) / n:.2f} s per seed (mean)")
PY
