#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# How long and how much memory the refusal of each damaged classic NetCDF header in
# tests/fuzz-regressions/{netcdf,policy}/classic-header-* takes in a release build: `oceanrl
# info FILE` for the field files, `oceanrl evaluate --policy FILE` for the policies. Beside
# them, as the baseline of the same run, `oceanrl info` on the bundled SCB field (a valid
# file: start-up, open, describe). Prints, per file, the median (min-max) wall time in seconds
# and peak resident size in MB over REPEATS runs (default 5).
#   bench/hostile_headers.sh [OCEANRL] [REPEATS]
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
exe=${1:-$here/build/app/oceanrl}
repeats=${2:-5}
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
command -v /usr/bin/time >/dev/null || { echo "bench: needs /usr/bin/time (Debian: time)"; exit 1; }

stats() {  # stats VALUES...: median (min-max)
  printf '%s\n' "$@" | sort -g | awk '{v[NR]=$1} END {
    m = NR % 2 ? v[(NR+1)/2] : (v[NR/2] + v[NR/2+1]) / 2
    printf "%.3f (%.3f-%.3f)", m, v[1], v[NR]}'
}

measure() {  # measure LABEL COMMAND...
  local label=$1 walls=() mbs=()
  shift
  for _ in $(seq "$repeats"); do
    rm -rf "$tmp/out"
    /usr/bin/time -f '%e %M' -o "$tmp/t" "$@" >/dev/null 2>&1 || true
    read -r wall kb < <(tail -1 "$tmp/t")
    walls+=("$wall")
    mbs+=("$(awk -v k="$kb" 'BEGIN {printf "%.1f", k / 1024}')")
  done
  printf '%-60s wall %s s   peak %s MB\n' "$label" "$(stats "${walls[@]}")" "$(stats "${mbs[@]}")"
}

measure "baseline: info on the bundled SCB field" \
  "$exe" info "$here/data/caroms_scb_san_pedro_bay_surface_20220101.nc"
for f in "$here"/tests/fuzz-regressions/netcdf/classic-header-*; do
  measure "info $(basename "$f") ($(stat -c %s "$f") B)" "$exe" info "$f"
done
for f in "$here"/tests/fuzz-regressions/policy/classic-header-*; do
  measure "evaluate --policy $(basename "$f") ($(stat -c %s "$f") B)" \
    "$exe" evaluate --policy "$f" --out "$tmp/out"
done
