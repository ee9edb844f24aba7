#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The main job: install what is missing, build, and open the desktop app on the bundled
# Southern California Bight field. Without a display, train headless instead, with the
# preset the app opens on (best: near the time-optimal path in about a second; the
# paper's settings are `oceanrl train` without --preset), and draw the map and learning
# curves into runs/scb/.
set -euo pipefail
cd "$(dirname "$0")/.."
packaging/install-deps.sh
packaging/build.sh
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  exec build/app/oceanrl
fi
echo "oceanrl: no display; training headless (--preset best) on the bundled SCB field into runs/scb"
mkdir -p runs
build/app/oceanrl train --preset best --out runs/scb --overwrite --plots
build/app/oceanrl render --data data/caroms_scb_san_pedro_bay_surface_20220101.nc \
  --run runs/scb --out runs/scb/map.png
echo "oceanrl: wrote runs/scb (episodes.csv, greedy_path.*, summary.json, steps.png, return.png, map.png)"
