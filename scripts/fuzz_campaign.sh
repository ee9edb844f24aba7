#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# A random fuzz campaign of the NetCDF targets, beside CI's fixed-seed gate: each target runs
# for MINUTES (default 10) with a fresh random seed (libFuzzer picks and prints it), from the
# committed and generated seeds plus what earlier campaigns learned (build-fuzz/corpus/).
# It prints, and appends to build-fuzz/campaigns.log, each target's seed, executions,
# executions per second and findings. Exits non-zero when any target finds a failure; its
# input is in build-fuzz/findings/<target>/ and belongs, once fixed, in
# tests/fuzz-regressions/<target>/.
#   scripts/fuzz_campaign.sh [MINUTES] [TARGET...]   (default targets: netcdf netcdf_header policy)
# netcdf_header is the netcdf target stopping after the header and variable checks
# (OCEANRL_FUZZ_NETCDF_MODE=header), which explores headers far faster than the full target.
set -euo pipefail
cd "$(dirname "$0")/.."
minutes=${1:-10}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(netcdf netcdf_header policy)
unset FUZZ_SEED FUZZ_RUNS_TEXT FUZZ_RUNS_NETCDF
mkdir -p build-fuzz
marker=build-fuzz/.campaign-start
touch "$marker"
status=0
FUZZ_TARGETS="${targets[*]}" bash packaging/fuzz.sh "$((minutes * 60))" || status=$?
stamp=$(date -u +%Y-%m-%dT%H:%MZ)
{
  echo "# campaign $stamp: ${minutes} min per target, exit $status"
  for t in "${targets[@]}"; do
    log=build-fuzz/fuzz_$t.log
    [ -f "$log" ] || continue
    seed=$(grep -m1 -oE 'Seed: [0-9]+' "$log" | awk '{print $2}')
    runs=$(grep -E 'stat::number_of_executed_units' "$log" | awk '{print $2}')
    rate=$(grep -E 'stat::average_exec_per_sec' "$log" | awk '{print $2}')
    found=$(find "build-fuzz/findings/$t" -type f -newer "$marker" 2>/dev/null | wc -l)
    echo "$t seed=${seed:-?} executions=${runs:-?} per_second=${rate:-?} new_findings=$found" \
      "result=$(grep -qE 'ERROR|unexpected exception|Test unit written' "$log" && echo FAILED || echo clean)"
  done
} | tee -a build-fuzz/campaigns.log
exit "$status"
