#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The training loop's speed with the obstacle sets a user can give, measured in turn in one
# run (rounds alternate, so a noisy machine weighs on each the same): the model's land alone
# (--coast none --clearance 0: the step chords take the field's own land test, as before
# the real coast was an obstacle), the default (GSHHG + a 200 m clearance), and the default
# with a no-go polygon and a bathymetry grid. `oceanrl bench` counts the thread's CPU time.
# Prints each set's median of the rounds' medians (M steps/s) and its ratio to the first.
# Usage: bench/obstacle_step_loop.sh [OCEANRL] [ROUNDS] [PRESET]
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
exe="${1:-$here/build/app/oceanrl}"
rounds="${2:-3}"
preset="${3:-paper}"
lane="$(mktemp --suffix=.geojson)"
trap 'rm -f "$lane"' EXIT
cp "$here/tests/support/lane-south-of-catalina.geojson" "$lane"
declare -A options=(
  [model-land-only]="--coast none --clearance 0"
  [default]=""
  [default+no-go+bathymetry]="--no-go $lane --bathymetry $here/tests/support/bathymetry-scb-bank.nc"
)
order=(model-land-only default default+no-go+bathymetry)
declare -A rates=()
for ((r = 1; r <= rounds; r++)); do
  for name in "${order[@]}"; do
    # shellcheck disable=SC2086
    line=$("$exe" bench --preset "$preset" --repeat 3 ${options[$name]} 2>/dev/null | grep -i median | head -1)
    rate=$(echo "$line" | sed -nE 's/.*median ([0-9.]+) M.*/\1/p')
    rates[$name]+="$rate "
    echo "round $r $name: $rate M steps/s"
  done
done
median() { tr ' ' '\n' | grep -v '^$' | sort -g | awk '{a[NR]=$1} END {print (NR%2) ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2}'; }
base=$(echo "${rates[model-land-only]}" | median)
for name in "${order[@]}"; do
  m=$(echo "${rates[$name]}" | median)
  lo=$(echo "${rates[$name]}" | tr ' ' '\n' | grep -v '^$' | sort -g | head -1)
  hi=$(echo "${rates[$name]}" | tr ' ' '\n' | grep -v '^$' | sort -g | tail -1)
  printf '%-28s %6s M steps/s (%s-%s)  ratio %.3f\n' "$name" "$m" "$lo" "$hi" "$(echo "$m / $base" | bc -l)"
done
