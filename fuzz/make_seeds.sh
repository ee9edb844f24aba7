#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Seed inputs for the fuzz targets that are generated rather than committed, into OUT/<target>/:
# the bundled data/*.nc up to 256 KiB, each also converted to the other NetCDF format
# (netCDF-3 classic <-> netCDF-4, uncompressed), cut-down copies (the first 4 KiB, the first
# half), the committed policy in classic format, and the bundled study files.
#   fuzz/make_seeds.sh OUT
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:?usage: fuzz/make_seeds.sh OUT}
limit=262144
mkdir -p "$out/netcdf" "$out/policy" "$out/config" "$out/study"
small() { [ "$(stat -c %s "$1")" -le "$limit" ]; }
for f in data/*.nc; do
  name=$(basename "$f" .nc)
  if small "$f"; then
    cp "$f" "$out/netcdf/$name.nc"
    head -c 4096 "$f" >"$out/netcdf/$name.first4k.nc"
    head -c $(($(stat -c %s "$f") / 2)) "$f" >"$out/netcdf/$name.half.nc"
  fi
  for kind in classic nc4; do
    if command -v nccopy >/dev/null &&
      nccopy -k "$kind" -d 0 "$f" "$out/netcdf/$name.$kind.nc" 2>/dev/null &&
      small "$out/netcdf/$name.$kind.nc"; then :; else rm -f "$out/netcdf/$name.$kind.nc"; fi
  done
done
for f in fuzz/corpus/policy/*.nc; do
  [ -f "$f" ] || continue
  command -v nccopy >/dev/null &&
    nccopy -k classic "$f" "$out/policy/$(basename "$f" .nc).classic.nc" 2>/dev/null || true
done
cp resources/sweeps/*.json "$out/study/"
