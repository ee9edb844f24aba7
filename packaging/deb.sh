#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds the Debian package build/oceanrl_VERSION_ARCH.deb (CPack DEB, installing to /usr)
# and checks it: control fields and library dependencies, the files it ships (and that the
# data without stated redistributable terms is not among them), the desktop entry, the
# AppStream metadata and the man page; then unpacks it and runs `info` and a short `train`
# from the unpacked tree, which must find its bundled data beside itself.
#   usage: packaging/deb.sh        (after packaging/test.sh, or on its own)
set -euo pipefail
cd "$(dirname "$0")/.."
packaging/install-deps.sh
t0=$(date +%s)
jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX=/usr >/dev/null
# Only what the package ships: a new prefix recompiles one file and relinks the app; the
# tests and benchmarks are not relinked for it.
targets=(oceanrl)
if grep -q '^HELP2MAN_EXECUTABLE:FILEPATH=/' build/CMakeCache.txt; then targets+=(oceanrl_manpage); fi
cmake --build build -j"$jobs" --target "${targets[@]}"
version=$(sed -n 's/^CMAKE_PROJECT_VERSION:STATIC=//p' build/CMakeCache.txt)
arch=$(dpkg --print-architecture)
deb=build/oceanrl_${version}_${arch}.deb
rm -f "$deb"
(cd build && cpack -G DEB >/dev/null)
[ -f "$deb" ] || { echo "deb.sh: cpack wrote no $deb" >&2; exit 1; }

fail() { echo "deb.sh: FAIL: $*" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# Control fields; dpkg-shlibdeps must have found the libraries.
info=$(dpkg-deb -f "$deb")
for field in 'Package: oceanrl' 'Section: science' "Architecture: $arch" 'Maintainer: .+<.+@.+>' \
  'Depends: .*libnetcdf-c\+\+4' 'Depends: .*libqt6widgets6' 'Depends: .*libqcustomplot' \
  'Description: learn to navigate an AUV'; do
  grep -Eq "^$field" <<<"$info" || fail "control field '$field' missing:\n$info"
done

# The files it ships.
dpkg-deb -x "$deb" "$tmp/root"
root=$tmp/root
for f in usr/bin/oceanrl \
  usr/share/applications/io.github.oceanrl.OceanRL.desktop \
  usr/share/icons/hicolor/scalable/apps/io.github.oceanrl.OceanRL.svg \
  usr/share/metainfo/io.github.oceanrl.OceanRL.metainfo.xml \
  usr/share/mime/packages/io.github.oceanrl.OceanRL.xml \
  usr/share/bash-completion/completions/oceanrl \
  usr/share/man/man1/oceanrl.1.gz \
  usr/share/oceanrl/sweeps/paper_fig7.json \
  usr/share/oceanrl/scripts/slurm_sweep.sh usr/share/oceanrl/scripts/parallel_sweep.sh \
  usr/share/doc/oceanrl/copyright usr/share/doc/oceanrl/README.md \
  usr/share/doc/oceanrl/data-README.md; do
  [ -e "$root/$f" ] || fail "$f is not in the package"
done
[ -x "$root/usr/share/oceanrl/scripts/slurm_sweep.sh" ] || fail "scripts are not executable"
shipped=$(cd "$root/usr/share/oceanrl/data" && ls)
for f in $shipped; do
  grep -q "^Files:.*data/$f\|^ data/$f" packaging/copyright || fail "data/$f has no Files: entry"
done
if grep -q glorys <<<"$shipped"; then fail "the GLORYS file (no licence) is in the package"; fi
[ "$(wc -w <<<"$shipped")" -eq 9 ] || fail "expected 9 data files, got: $shipped"

# Validators on the installed files.
desktop-file-validate "$root/usr/share/applications/io.github.oceanrl.OceanRL.desktop"
appstreamcli validate --no-net "$root/usr/share/metainfo/io.github.oceanrl.OceanRL.metainfo.xml"
man_warnings=$(LC_ALL=C.UTF-8 MANWIDTH=80 man --warnings -l "$root/usr/share/man/man1/oceanrl.1.gz" 2>&1 >"$tmp/man.txt")
[ -z "$man_warnings" ] || fail "man page warnings: $man_warnings"
grep -q 'oceanrl train' "$tmp/man.txt" || fail "the man page has no train section"

# Run from the unpacked tree, in a folder without data: the bundled file is found beside it.
mkdir "$tmp/work"
cd "$tmp/work"
exe=$root/usr/bin/oceanrl
"$exe" --version
for f in $shipped; do
  "$exe" info "$root/usr/share/oceanrl/data/$f" >/dev/null || fail "info on the bundled $f failed"
done
"$exe" train --episodes 50 --out run --quiet || fail "train --episodes 50 failed"
[ -f run/summary.json ] && [ -f run/policy.nc ] || fail "train wrote no run folder"
grep -q "$root/usr/share/oceanrl/data/caroms_scb" run/config.json ||
  fail "train did not use the unpacked tree's data: $(grep -m1 '"path"' run/config.json)"
"$exe" sweep --preset fig7 --list >/dev/null || fail "the bundled fig7 preset is not found"
cd - >/dev/null

size=$(stat -c %s "$deb")
echo "deb.sh: $deb ($((size / 1024)) KiB) checked in $(($(date +%s) - t0)) s"
