#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The build for clusters, without Qt: configures build-nogui/ with OCEANRL_GUI=OFF (and no
# benchmarks, no data install), builds the app and runs the no-GUI check (no libQt6 NEEDED,
# pictures refused with exit 1, a short train works), and installs into a temporary prefix
# to check that OCEANRL_INSTALL_DATA=OFF leaves the data out and everything else in.
set -euo pipefail
cd "$(dirname "$0")/.."
packaging/install-deps.sh
t0=$(date +%s)
jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build-nogui -DCMAKE_BUILD_TYPE=Release -DOCEANRL_GUI=OFF \
  -DOCEANRL_BUILD_BENCH=OFF -DOCEANRL_INSTALL_DATA=OFF >/dev/null
# The core tests link no Qt whatever OCEANRL_GUI says, so packaging/test.sh has run them
# already; this build checks what OCEANRL_GUI=OFF changes: the app.
targets=(oceanrl)
if grep -q '^HELP2MAN_EXECUTABLE:FILEPATH=/' build-nogui/CMakeCache.txt; then targets+=(oceanrl_manpage); fi
cmake --build build-nogui -j"$jobs" --target "${targets[@]}"
(cd build-nogui && ctest --output-on-failure --timeout 600 -R '^nogui\.')
fail() { echo "nogui.sh: FAIL: $*" >&2; exit 1; }
if readelf -d build-nogui/app/oceanrl | grep -E 'NEEDED.*libQt6'; then
  fail "build-nogui/app/oceanrl needs Qt"
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
build-nogui/app/oceanrl train --episodes 50 --out "$tmp/run" --quiet
[ -f "$tmp/run/summary.json" ] || fail "train wrote no run folder"
rm -rf "$tmp/run"
cmake --install build-nogui --prefix "$tmp" >/dev/null
[ -x "$tmp/bin/oceanrl" ] || fail "no bin/oceanrl installed"
[ -f "$tmp/share/oceanrl/sweeps/paper_fig7.json" ] || fail "no presets installed"
if [ -n "$(find "$tmp" -name '*.nc')" ]; then fail "OCEANRL_INSTALL_DATA=OFF installed data"; fi
[ ! -e "$tmp/share/applications" ] || fail "a build without the desktop app installed a menu entry"
[ -f "$tmp/share/bash-completion/completions/oceanrl" ] || fail "no bash completion installed"
echo "nogui.sh: no Qt linked, no-GUI checks pass, data left out, in $(($(date +%s) - t0)) s"
