// SPDX-License-Identifier: GPL-3.0-or-later
#include "experiments/JobArray.h"

#include <sched.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <stdexcept>
#include <thread>

namespace oceanrl {
namespace {

std::string trimmed(const std::string& s) {
  size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

// A non-negative decimal integer, or -1.
long long indexOf(const std::string& text) {
  const std::string s = trimmed(text);
  if (s.empty() || s.size() > 9) return -1;
  for (const char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return -1;
  return std::stoll(s);
}

}  // namespace

std::vector<int> parseIndexList(const std::string& text, int count) {
  const std::string range = count > 0 ? "0 to " + std::to_string(count - 1) : "none";
  auto fail = [&](const std::string& why) -> std::invalid_argument {
    return std::invalid_argument("--only " + text + ": " + why + " (the study has points " + range +
                                 "; see --list)");
  };
  std::vector<int> out;
  size_t start = 0;
  while (true) {
    const size_t comma = text.find(',', start);
    const std::string item =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (trimmed(item).empty()) throw fail("an empty item; give K, A-B or a list like 1,4,7-9");
    const size_t dash = item.find('-');
    long long lo = 0, hi = 0;
    if (dash == std::string::npos) {
      lo = hi = indexOf(item);
      if (lo < 0) throw fail("'" + trimmed(item) + "' is not a point number");
    } else {
      lo = indexOf(item.substr(0, dash));
      hi = indexOf(item.substr(dash + 1));
      if (lo < 0 || hi < 0)
        throw fail("'" + trimmed(item) + "' is not a range of point numbers like 0-9");
      if (hi < lo) throw fail("the range " + trimmed(item) + " runs backwards");
    }
    if (hi >= count) throw fail("point " + std::to_string(hi) + " is out of range");
    for (long long k = lo; k <= hi; ++k) out.push_back(static_cast<int>(k));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

int availableCpus() {
  int cpus = 0;
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) cpus = CPU_COUNT(&set);
  if (cpus <= 0) cpus = static_cast<int>(std::thread::hardware_concurrency());
  if (const char* slurm = std::getenv("SLURM_CPUS_PER_TASK")) {
    const long long n = indexOf(slurm);
    if (n > 0) cpus = cpus > 0 ? std::min<long long>(cpus, n) : static_cast<int>(n);
  }
  return std::max(cpus, 1);
}

}  // namespace oceanrl
