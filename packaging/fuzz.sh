#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds the libFuzzer targets of fuzz/ (clang, ASan + UBSan) into build-fuzz/ and runs each
# for SECONDS. Exits non-zero when any target finds a crash, a sanitizer report, an
# unexpected exception, a leak, a timeout or an out-of-memory input.
#
#   packaging/fuzz.sh SECONDS [EXTRA_CORPUS_DIR]
#
# Seeds: fuzz/corpus/<target>/ (committed), the bundled data/*.nc in both NetCDF formats
# (fuzz/make_seeds.sh), resources/sweeps/*.json, and EXTRA_CORPUS_DIR/<target>/ if given.
# What a target learns is kept in build-fuzz/corpus/<target>/ for the next run. Inputs that
# fail are saved in build-fuzz/findings/<target>/; each one belongs, once fixed, in
# tests/fuzz-regressions/<target>/ (the regression test feeds every file there).
# FUZZ_JOBS=N runs N targets at once (default: the number of cores).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:?usage: packaging/fuzz.sh SECONDS [EXTRA_CORPUS_DIR]}
extra=${2:-}
# netcdf and policy take netCDF-3 inputs; netcdf_hdf5 and policy_hdf5 (FUZZ_TARGETS="...")
# take netCDF-4/HDF5 ones and soon find crashes inside Debian's HDF5 1.10.8, which this
# project cannot fix, so they are not run by default.
read -r -a targets <<<"${FUZZ_TARGETS:-netcdf netcdf_header policy config study cli}"
jobs=${FUZZ_JOBS:-$(nproc 2>/dev/null || echo 2)}

# Optional dependencies: clang and libFuzzer (Debian 12).
for p in clang libfuzzer-14-dev; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    sudo=""
    [ "$(id -u)" -eq 0 ] || sudo="sudo"
    echo "fuzz: installing $p"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "$p"
  fi
done

launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS="-O1 -g1" \
  -DOCEANRL_FUZZ=ON -DOCEANRL_BUILD_TESTS=OFF -DOCEANRL_BUILD_BENCH=OFF "${launcher[@]}" >/dev/null
# netcdf_header is the netcdf target in its header-only mode (OCEANRL_FUZZ_NETCDF_MODE=header:
# it stops after the header and variable checks, before any regridding).
binaries=()
for t in "${targets[@]}"; do binaries+=("fuzz_${t%_header}"); done
cmake --build build-fuzz -j"$(nproc 2>/dev/null || echo 2)" \
  --target $(printf '%s\n' "${binaries[@]}" | sort -u)

bash fuzz/make_seeds.sh build-fuzz/seeds

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/packaging/sanitizers/lsan.supp:print_suppressions=0}

run_target() {
  local t=$1 dirs=()
  mkdir -p "build-fuzz/corpus/$t" "build-fuzz/findings/$t"
  local kind=${t%_hdf5} bin=${t%_header} mode=full  # netcdf_hdf5 takes the netcdf seeds
  kind=${kind%_header}
  [ "$bin" != "$t" ] && mode=header
  for d in "fuzz/corpus/$kind" "build-fuzz/seeds/$kind" ${extra:+"$extra/$t"}; do
    [ -d "$d" ] && dirs+=("$d")
  done
  # -malloc_limit_mb: netCDF-C allocates a name's length as its damaged header gives it (up
  # to 4 GiB) before it finds the file too short; memory really used stays under -rss_limit_mb.
  local max_len=65536
  case $t in netcdf* | policy*) max_len=262144 ;; esac
  local options=(-max_total_time="$seconds" -timeout=60 -rss_limit_mb=3072 -malloc_limit_mb=8192 -max_len="$max_len"
                 -print_final_stats=1 -artifact_prefix="build-fuzz/findings/$t/")
  # A fixed seed and run count (FUZZ_SEED, FUZZ_RUNS_TEXT, FUZZ_RUNS_NETCDF) make a campaign
  # repeat exactly, so a CI gate gives the same answer on every machine; SECONDS still caps it.
  if [ -n "${FUZZ_SEED:-}" ]; then options+=(-seed="$FUZZ_SEED"); fi
  local runs=${FUZZ_RUNS_TEXT:-}
  case $t in netcdf* | policy*) runs=${FUZZ_RUNS_NETCDF:-} ;; esac
  # The header-only mode tries inputs several times faster: ten times the full target's runs.
  if [ "$mode" = header ] && [ -n "$runs" ]; then runs=${FUZZ_RUNS_HEADER:-$((runs * 10))}; fi
  if [ -n "$runs" ]; then options+=(-runs="$runs"); fi
  local dict=fuzz/$kind.dict
  [ "$t" = study ] && dict=fuzz/config.dict
  if [ -f "$dict" ]; then options+=(-dict="$dict"); fi
  echo "fuzz: $t for ${seconds}s (seeds: ${dirs[*]})"
  if OCEANRL_FUZZ_NETCDF_MODE=$mode "build-fuzz/fuzz/fuzz_$bin" "${options[@]}" \
      "build-fuzz/corpus/$t" "${dirs[@]}" \
      >"build-fuzz/fuzz_$t.log" 2>&1; then
    echo "fuzz: $t clean: $(grep -E 'stat::number_of_executed_units' "build-fuzz/fuzz_$t.log" |
      awk '{print $2}') executions, $(ls "build-fuzz/corpus/$t" | wc -l) corpus inputs"
  else
    echo "fuzz: $t FOUND A FAILURE (log: build-fuzz/fuzz_$t.log)"
    grep -E -m5 'ERROR|runtime error|unexpected exception|SUMMARY|Test unit written' \
      "build-fuzz/fuzz_$t.log" || tail -20 "build-fuzz/fuzz_$t.log"
    return 1
  fi
}

failed=()
pids=()
names=()
for t in "${targets[@]}"; do
  run_target "$t" &
  pids+=($!)
  names+=("$t")
  if [ ${#pids[@]} -ge "$jobs" ]; then
    wait "${pids[0]}" || failed+=("${names[0]}")
    pids=("${pids[@]:1}")
    names=("${names[@]:1}")
  fi
done
for i in "${!pids[@]}"; do
  wait "${pids[$i]}" || failed+=("${names[$i]}")
done

if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: failures in: ${failed[*]}; inputs saved in build-fuzz/findings/<target>/"
  echo "fuzz: reproduce with build-fuzz/fuzz/fuzz_<target> FILE; once fixed, add FILE to"
  echo "fuzz: tests/fuzz-regressions/<target>/ (netcdf/ and policy/ for the _hdf5 targets)"
  exit 1
fi
echo "fuzz: all ${#targets[@]} targets clean for ${seconds}s each"
