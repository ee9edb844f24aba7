#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Installs the Debian 12 packages oceanrl needs to build, test and run, skipping those
# already present. Uses sudo when not run as root.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  qt6-base-dev qt6-svg-dev libqcustomplot-dev   # desktop app, plots, SVG export
  libnetcdf-c++4-dev netcdf-bin                 # NetCDF reading and writing (ncdump for checks)
  libhdf5-dev                                   # HDF5 under netCDF-4 (its error printing is silenced)
  nlohmann-json3-dev                            # JSON run files
  libgdal-dev                                   # no-go polygons and paths read by GDAL/OGR
  libssl-dev                                    # SHA-256 of data files (libcrypto EVP)
  libgtest-dev libbenchmark-dev                 # tests and benchmarks
  gdal-bin python3-gdal                         # tests: GIS outputs read by GDAL/OGR
  python3-xarray python3-netcdf4                # tests: policy.nc read by xarray
  parallel                                      # packaging/parallel_sweep.sh (GNU parallel)
  xvfb xauth                                    # the app on machines without a display
  help2man dpkg-dev binutils man-db             # man page, .deb (dpkg-shlibdeps), checks
  desktop-file-utils appstream shared-mime-info # validators of the desktop files
  clang-format                                  # tests: every C++ file follows .clang-format
  gmt-gshhg-low                                 # the app's View > GSHHG shoreline (and its tests)
  gmt-gshhg-high gmt-gshhg-full                 # the real coast as an obstacle (--coast gshhg)
  gmt                                           # tests: paths checked against GSHHG by gmt select
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "oceanrl: all build dependencies are installed"
  exit 0
fi

sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
echo "oceanrl: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
