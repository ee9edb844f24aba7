#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Checks of the installable files and of the build without Qt, one mode per CTest test:
#   check.sh desktop FILE.desktop        desktop-file-validate: no error or warning
#   check.sh metainfo FILE.metainfo.xml  appstreamcli validate --no-net passes
#   check.sh mime FILE.xml               update-mime-database maps policy files to the type
#   check.sh completion EXE FILE.bash    commands and options equal what EXE has
#   check.sh nogui EXE                   links no Qt; pictures refused with exit 1, rest works
#   check.sh format SOURCE_DIR           every C++ file follows .clang-format
# Exit 77 (CTest: skipped) when the tool a check needs is not installed.
set -euo pipefail
mode=$1
shift
fail() { echo "FAIL: $*" >&2; exit 1; }
need() { command -v "$1" >/dev/null || { echo "skipped: $1 not installed ($2)"; exit 77; }; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

case $mode in
desktop)
  need desktop-file-validate desktop-file-utils
  out=$(desktop-file-validate "$1" 2>&1) || fail "desktop-file-validate: $out"
  if grep -Eq 'error|warning' <<<"$out"; then fail "desktop-file-validate: $out"; fi
  grep -qx 'Icon=io.github.oceanrl.OceanRL' "$1" || fail "Icon is not the reverse-DNS id"
  echo "$out"; echo "desktop entry valid"
  ;;
metainfo)
  need appstreamcli appstream
  appstreamcli validate --no-net "$1" || fail "appstreamcli validate $1"
  grep -q '<image>https://' "$1" || fail "no screenshot image URL"
  ;;
mime)
  need update-mime-database shared-mime-info
  mkdir -p "$tmp/mime/packages"
  cp "$1" "$tmp/mime/packages/"
  [ -f /usr/share/mime/packages/freedesktop.org.xml ] &&
    cp /usr/share/mime/packages/freedesktop.org.xml "$tmp/mime/packages/"
  update-mime-database "$tmp/mime" >/dev/null 2>&1 || fail "update-mime-database rejects $1"
  grep -qx '60:application/x-oceanrl-policy:\*\.policy\.nc' "$tmp/mime/globs2" ||
    fail "*.policy.nc is not application/x-oceanrl-policy"
  grep -qx '60:application/x-oceanrl-policy:policy\.nc' "$tmp/mime/globs2" ||
    fail "policy.nc is not application/x-oceanrl-policy"
  grep -qx 'application/x-oceanrl-policy application/x-netcdf' "$tmp/mime/subclasses" ||
    fail "not a sub-class of application/x-netcdf"
  echo "MIME type valid"
  ;;
completion)
  exe=$1
  # shellcheck source=/dev/null
  source "$2"
  complete_words() {  # the completions of the command line "$@" (last word being typed)
    COMP_WORDS=("$@")
    COMP_CWORD=$((${#COMP_WORDS[@]} - 1))
    COMPREPLY=()
    _oceanrl
    printf '%s\n' "${COMPREPLY[@]}" | sort -u
  }
  commands=$("$exe" --help | sed -n '/^commands:/,/^$/p' | awk 'NF > 1 { print $1 }' | sort -u)
  [ -n "$commands" ] || fail "no commands in \`oceanrl --help\`"
  offered=$(complete_words oceanrl '' | grep -v '^--' || true)
  [ "$commands" = "$offered" ] ||
    fail "commands: oceanrl has [$(echo $commands)], completion offers [$(echo $offered)]"
  for cmd in $commands; do
    flags=$(complete_words oceanrl "$cmd" --)
    # Every option the command documents (its usage lines and option lines, not the prose)
    # is offered ...
    help=$("$exe" "$cmd" --help)
    documented=$({
      sed -n '/^usage:/,/^$/p' <<<"$help"
      grep -E '^ +--' <<<"$help" | sed -E 's/^ +//; s/ {2,}.*//' || true
    } | grep -oE -- '--[a-z][a-z-]*[a-z]' | sort -u)
    for f in $documented; do
      grep -qx -- "$f" <<<"$flags" || fail "$cmd: documented $f is not completed"
    done
    # ... and every option offered is one the parser accepts (an unknown one is reported by
    # name before anything runs; the trailing bogus option stops a known one there too).
    for f in $flags; do
      msg=$("$exe" "$cmd" "$f=1" --zz-not-an-option 2>&1 || true)
      if grep -q -- "unknown option $f\$" <<<"$msg"; then fail "$cmd: completed $f is unknown"; fi
    done
    echo "$cmd: $(wc -w <<<"$flags") options"
  done
  # Values and files by kind.
  [ "$(complete_words oceanrl train --past-last-time '' | xargs)" = "hold loop" ] ||
    fail "--past-last-time values"
  [ "$(complete_words oceanrl sweep --preset '' | xargs)" = "fig7" ] || fail "sweep --preset"
  mkdir -p "$tmp/files/sub" && touch "$tmp/files/a.nc" "$tmp/files/b.json" "$tmp/files/c.txt"
  cd "$tmp/files"
  [ "$(complete_words oceanrl info '' | xargs)" = "a.nc sub" ] || fail "info: .nc files"
  [ "$(complete_words oceanrl train --config '' | xargs)" = "b.json sub" ] || fail "--config"
  echo "completion matches the program"
  ;;
format)
  need clang-format clang-format
  cd "$1"
  files=$(find app core ui tests bench fuzz -name '*.cpp' -o -name '*.h' | sort)
  # shellcheck disable=SC2086
  if ! out=$(clang-format --dry-run --Werror $files 2>&1); then
    fail "not formatted (run clang-format -i on them): $(grep -o '^[^:]*:[0-9]*:[0-9]*: error' <<<"$out" | cut -d: -f1 | sort -u | tr '\n' ' ')"
  fi
  echo "$(wc -w <<<"$files") files follow .clang-format"
  ;;
nogui)
  exe=$1
  need readelf binutils
  if readelf -d "$exe" | grep -E 'NEEDED.*lib(Qt|qcustomplot)'; then fail "$exe links Qt"; fi
  expect_refused() {  # "$@" must exit 1 with the no-GUI message
    local rc=0 msg
    msg=$("$exe" "$@" 2>&1) || rc=$?
    [ "$rc" -eq 1 ] || fail "oceanrl $*: exit $rc, expected 1 ($msg)"
    grep -q 'built without the desktop app (OCEANRL_GUI=OFF)' <<<"$msg" ||
      fail "oceanrl $*: no OCEANRL_GUI=OFF message: $msg"
  }
  cd "$tmp"
  expect_refused
  expect_refused render --out map.png
  expect_refused train --episodes 5 --plots --out run
  [ ! -e run ] || fail "train --plots left a run folder"
  expect_refused sweep --preset fig7 --out study
  expect_refused merge study
  "$exe" train --episodes 50 --out run --quiet || fail "train without --plots"
  [ -f run/summary.json ] && [ -f run/policy.nc ] || fail "train wrote no run folder"
  "$exe" sweep --preset fig7 --list >/dev/null || fail "sweep --list"
  echo "no Qt linked; pictures refused with exit 1; training works"
  ;;
*) fail "unknown mode $mode" ;;
esac
