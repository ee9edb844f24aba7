// SPDX-License-Identifier: GPL-3.0-or-later
// What the child process of a read costs (ocean/IsolatedRead.h): a file opened (its info)
// and opened and read (the surface at the first hour, as `oceanrl train` reads it) in a child
// process against the same in this process, for a small bundled file and the largest one.
// Each case runs --runs times (21 by default), alternating in-process and child runs; the
// report gives the median with the quartiles and the extremes, in milliseconds.
//
//   bench_isolated_read [--runs N] [FILE ...]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "ocean/IsolatedOceanReader.h"
#include "ocean/IsolatedRead.h"
#include "ocean/OceanReader.h"

namespace fs = std::filesystem;
using namespace oceanrl;

namespace {

struct Spread {
  double median, q1, q3, min, max;
};

Spread spreadOf(std::vector<double> ms) {
  std::sort(ms.begin(), ms.end());
  auto at = [&](double q) { return ms[static_cast<std::size_t>(q * double(ms.size() - 1) + 0.5)]; };
  return {at(0.5), at(0.25), at(0.75), ms.front(), ms.back()};
}

double millisecondsOf(const std::function<void()>& run) {
  const auto start = std::chrono::steady_clock::now();
  run();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

void report(const char* what, const Spread& s) {
  std::printf("  %-26s median %8.2f ms  (quartiles %.2f-%.2f, range %.2f-%.2f)\n", what, s.median,
              s.q1, s.q3, s.min, s.max);
}

void bench(const std::string& path, int runs) {
  std::printf("%s (%.0f KB)\n", fs::path(path).filename().c_str(),
              double(fs::file_size(path)) / 1024.0);
  std::vector<double> openHere, openChild, readHere, readChild;
  volatile double sink = 0;
  for (int k = 0; k < runs + 1; ++k) {  // the first round warms the page cache, not counted
    const double a = millisecondsOf([&] { sink = openOceanFileHere(path, "")->info().lonMin; });
    const double b = millisecondsOf([&] { sink = IsolatedOceanReader(path, "").info().lonMin; });
    const double c = millisecondsOf(
        [&] { sink = openOceanFileHere(path, "")->read(SliceRequest{}).maxSpeed(); });
    const double d =
        millisecondsOf([&] { sink = readIsolated(path, "", SliceRequest{}).maxSpeed(); });
    if (k == 0) continue;
    openHere.push_back(a);
    openChild.push_back(b);
    readHere.push_back(c);
    readChild.push_back(d);
  }
  const Spread oh = spreadOf(openHere), oc = spreadOf(openChild);
  const Spread rh = spreadOf(readHere), rc = spreadOf(readChild);
  report("open, in this process", oh);
  report("open, in a child", oc);
  report("open + read, in process", rh);
  report("open + read, in a child", rc);
  std::printf("  child's cost per open: %.2f ms (open), %.2f ms (open + read), medians\n",
              oc.median - oh.median, rc.median - rh.median);
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 21;
  std::vector<std::string> files;
  for (int k = 1; k < argc; ++k) {
    if (std::strcmp(argv[k], "--runs") == 0 && k + 1 < argc)
      runs = std::max(3, std::atoi(argv[++k]));
    else
      files.emplace_back(argv[k]);
  }
  if (files.empty()) {
    const fs::path data = fs::path(OCEANRL_SOURCE_DIR) / "data";
    files = {(data / "roms_wcofs_ncal_offshore_surface_20220728.nc").string(),
             (data / "roms_arctic20km_zlevels_polarstereo_20160201.nc").string()};
  }
  std::printf("bench_isolated_read: %d runs each\n", runs);
  {
    // The round trip alone: a child that reads nothing and returns one value.
    std::vector<double> empty;
    for (int k = 0; k < runs + 1; ++k) {
      const double ms = millisecondsOf([] {
        (void)isolatedRead<int>(
            "none", [] { return 1; }, [](ResultWriter& out, int v) { out.value(v); },
            [](ResultReader& in) { return in.value<int>(); });
      });
      if (k > 0) empty.push_back(ms);
    }
    report("a child reading nothing", spreadOf(empty));
  }
  for (const auto& f : files) bench(f, runs);
  return 0;
}
