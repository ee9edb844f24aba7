// SPDX-License-Identifier: GPL-3.0-or-later
#include "ocean/FileSeries.h"

#include <glob.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "ocean/CfTime.h"

namespace oceanrl {
namespace {

bool hasGlobCharacters(const std::string& s) { return s.find_first_of("*?[") != std::string::npos; }

std::string hoursText(double seconds) {
  char buf[64];
  if (std::fabs(seconds - std::round(seconds / 3600) * 3600) < 0.5)
    std::snprintf(buf, sizeof buf, "%g h", std::round(seconds / 3600));
  else if (std::fabs(seconds - std::round(seconds / 60) * 60) < 0.5)
    std::snprintf(buf, sizeof buf, "%g min", std::round(seconds / 60));
  else
    std::snprintf(buf, sizeof buf, "%g s", seconds);
  return buf;
}

std::string numberText(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

struct Part {
  std::string path;
  std::unique_ptr<OceanReader> reader;
  DatasetInfo info;
  int firstIndex = 0;  // index of the part's first time in the series
};

// Same family and grid, as far as the files' descriptions tell (the read fields are
// compared again when they are put together).
void checkSameGrid(const Part& a, const Part& b) {
  auto differs = [&](const std::string& what) {
    throw DataError(b.path + ": grid differs from " + a.path + " (" + what + ")");
  };
  const DatasetInfo &x = a.info, &y = b.info;
  if (x.family != y.family) differs("data family " + y.family + ", not " + x.family);
  if (x.uVariable != y.uVariable || x.vVariable != y.vVariable)
    differs("velocities " + y.uVariable + "/" + y.vVariable + ", not " + x.uVariable + "/" +
            x.vVariable);
  if (x.nativeNx != y.nativeNx || x.nativeNy != y.nativeNy)
    differs(std::to_string(y.nativeNx) + " x " + std::to_string(y.nativeNy) + " points, not " +
            std::to_string(x.nativeNx) + " x " + std::to_string(x.nativeNy));
  const double tol = 1e-6;
  if (std::fabs(x.lonMin - y.lonMin) > tol || std::fabs(x.lonMax - y.lonMax) > tol ||
      std::fabs(x.latMin - y.latMin) > tol || std::fabs(x.latMax - y.latMax) > tol)
    differs("region lon " + numberText(y.lonMin) + ".." + numberText(y.lonMax) + ", lat " +
            numberText(y.latMin) + ".." + numberText(y.latMax) + ", not lon " +
            numberText(x.lonMin) + ".." + numberText(x.lonMax) + ", lat " + numberText(x.latMin) +
            ".." + numberText(x.latMax));
  if (x.verticalKind != y.verticalKind || x.levels != y.levels)
    differs("vertical levels (" + y.verticalKind + ") differ");
}

class FileSeriesReader : public OceanReader {
 public:
  FileSeriesReader(const std::vector<std::string>& paths, const std::string& gridPath) {
    for (const std::string& p : paths) {
      Part part;
      part.path = p;
      part.reader = openOceanFile(p, gridPath);
      part.info = part.reader->info();
      if (part.info.times.empty())
        throw DataError(p + ": has no time axis, so it cannot be part of a series of files");
      if (!parts_.empty()) checkSameGrid(parts_.front(), part);
      parts_.push_back(std::move(part));
    }
    std::stable_sort(parts_.begin(), parts_.end(), [](const Part& a, const Part& b) {
      return a.info.times.front() < b.info.times.front();
    });
    // The files' own step: the smallest step inside any file; files of one time each
    // step by the smallest step between them.
    double step = 0;
    for (const Part& p : parts_)
      for (size_t k = 1; k < p.info.times.size(); ++k) {
        const double d = p.info.times[k] - p.info.times[k - 1];
        if (step == 0 || d < step) step = d;
      }
    for (size_t n = 1; n < parts_.size(); ++n) {
      const Part &a = parts_[n - 1], &b = parts_[n];
      const double last = a.info.times.back(), first = b.info.times.front();
      if (!(first > last))
        throw DataError(b.path + " overlaps " + a.path + ": its first time " + isoUtc(first) +
                        " is not after " + a.path + "'s last time " + isoUtc(last));
    }
    if (step == 0)
      for (size_t n = 1; n < parts_.size(); ++n) {
        const double d = parts_[n].info.times.front() - parts_[n - 1].info.times.back();
        if (step == 0 || d < step) step = d;
      }
    for (size_t n = 1; n < parts_.size(); ++n) {
      const Part &a = parts_[n - 1], &b = parts_[n];
      const double last = a.info.times.back(), first = b.info.times.front();
      if (first - last > step * 1.01)
        throw DataError("a gap of " + hoursText(first - last) + " between " + a.path + " (last " +
                        isoUtc(last) + ") and " + b.path + " (first " + isoUtc(first) +
                        "); the files step every " + hoursText(step));
    }
    info_ = parts_.front().info;
    info_.times.clear();
    std::string list;
    for (Part& p : parts_) {
      p.firstIndex = static_cast<int>(info_.times.size());
      info_.times.insert(info_.times.end(), p.info.times.begin(), p.info.times.end());
      list += (list.empty() ? "" : ", ") + p.path;
    }
    info_.path = list;
    const auto sz = [](size_t n) { return std::to_string(n); };
    std::string note = "series of " + sz(parts_.size()) + " files, " + sz(info_.times.size()) +
                       " times, " + isoUtc(info_.times.front()) + " to " +
                       isoUtc(info_.times.back()) + ":";
    for (const Part& p : parts_)
      note += " " + p.path + " (times " + sz(p.firstIndex) + "-" +
              sz(p.firstIndex + p.info.times.size() - 1) + ")";
    info_.notes.insert(info_.notes.begin(), note);
  }

  DatasetInfo info() const override { return info_; }

  FlowField read(const SliceRequest& request) const override {
    const int nt = static_cast<int>(info_.times.size());
    int first = 0, last = nt - 1;
    if (request.timeIndex) {
      first = last = *request.timeIndex;
    } else if (request.timeRange) {
      first = request.timeRange->first;
      last = request.timeRange->second;
    }
    if (first < 0 || last >= nt || last < first)
      throw DataError(info_.path + ": time index " + std::to_string(first < 0 ? first : last) +
                      " is out of range: the series has " + std::to_string(nt) + " time(s), 0 to " +
                      std::to_string(nt - 1));
    FlowField out;
    std::vector<std::uint8_t> water, land;
    std::vector<double> times;
    int t0 = 0;  // next time of `out` to fill
    for (const Part& p : parts_) {
      const int pn = static_cast<int>(p.info.times.size());
      const int a = std::max(first, p.firstIndex), b = std::min(last, p.firstIndex + pn - 1);
      if (a > b) continue;
      SliceRequest local = request;
      local.timeIndex.reset();
      local.timeRange.reset();
      if (a == b)
        local.timeIndex = a - p.firstIndex;
      else
        local.timeRange = std::make_pair(a - p.firstIndex, b - p.firstIndex);
      const FlowField piece = p.reader->read(local);
      if (times.empty()) {
        out = FlowField(piece.nx(), piece.ny(), last - first + 1, piece.x0(), piece.y0(),
                        piece.dx(), piece.dy(), piece.projection());
        FieldOrigin origin = piece.origin();
        origin.path = info_.path;
        out.setOrigin(origin);
        out.setFirstTimeIndex(first);
        water.assign(piece.waterData(), piece.waterData() + size_t(piece.nx()) * piece.ny());
        land.assign(water.size(), 0);
      } else if (piece.nx() != out.nx() || piece.ny() != out.ny() ||
                 std::fabs(piece.x0() - out.x0()) > 1e-6 * std::fabs(out.dx()) ||
                 std::fabs(piece.y0() - out.y0()) > 1e-6 * std::fabs(out.dy()) ||
                 std::fabs(piece.dx() - out.dx()) > 1e-9 * out.dx() ||
                 std::fabs(piece.dy() - out.dy()) > 1e-9 * out.dy()) {
        throw DataError(p.path + ": grid differs from " + parts_.front().path +
                        " (its currents fall on another grid)");
      } else {
        for (size_t k = 0; k < water.size(); ++k) water[k] = water[k] && piece.waterData()[k];
      }
      for (int j = 0; j < out.ny(); ++j)
        for (int i = 0; i < out.nx(); ++i)
          if (piece.nodeKind(j, i) == FlowField::NodeKind::Land) land[size_t(j) * out.nx() + i] = 1;
      if (piece.nt() != b - a + 1)
        throw DataError(p.path + ": read " + std::to_string(piece.nt()) + " time(s), expected " +
                        std::to_string(b - a + 1));
      for (int t = 0; t < piece.nt(); ++t) {
        for (int j = 0; j < out.ny(); ++j)
          for (int i = 0; i < out.nx(); ++i) {
            out.u(t0 + t, j, i) = piece.u(t, j, i);
            out.v(t0 + t, j, i) = piece.v(t, j, i);
          }
        times.push_back(piece.times()[t]);
      }
      t0 += piece.nt();
    }
    // Water only where every loaded hour of every file has data; land holds 0 m/s.
    for (int j = 0; j < out.ny(); ++j)
      for (int i = 0; i < out.nx(); ++i) {
        const bool w = water[size_t(j) * out.nx() + i] != 0;
        out.setWaterNode(j, i, w);
        out.setNoDataNode(j, i, !w && !land[size_t(j) * out.nx() + i]);
        if (!w)
          for (int t = 0; t < out.nt(); ++t) out.u(t, j, i) = out.v(t, j, i) = 0.0f;
      }
    out.setTimes(std::move(times));
    return out;
  }

 private:
  std::vector<Part> parts_;
  DatasetInfo info_;
};

}  // namespace

bool isFileSeries(const std::string& spec) {
  if (spec.find(',') == std::string::npos && !hasGlobCharacters(spec)) return false;
  std::error_code ec;
  return !std::filesystem::is_regular_file(spec, ec);
}

std::vector<std::string> seriesFiles(const std::string& spec) {
  std::vector<std::string> out;
  size_t begin = 0;
  while (begin <= spec.size()) {
    size_t end = spec.find(',', begin);
    if (end == std::string::npos) end = spec.size();
    const std::string name = spec.substr(begin, end - begin);
    begin = end + 1;
    if (name.empty()) continue;
    std::error_code ec;
    if (!hasGlobCharacters(name) || std::filesystem::is_regular_file(name, ec)) {
      out.push_back(name);
      continue;
    }
    glob_t g{};
    const int rc = ::glob(name.c_str(), 0, nullptr, &g);  // sorted by the C library
    if (rc != 0) {
      globfree(&g);
      throw DataError(name + ": no file matches this pattern");
    }
    for (size_t k = 0; k < g.gl_pathc; ++k) out.emplace_back(g.gl_pathv[k]);
    globfree(&g);
  }
  if (out.empty()) throw DataError("'" + spec + "' names no data file");
  return out;
}

std::unique_ptr<OceanReader> openFileSeries(const std::vector<std::string>& paths,
                                            const std::string& gridPath) {
  if (paths.size() == 1) return openOceanFile(paths.front(), gridPath);
  return std::make_unique<FileSeriesReader>(paths, gridPath);
}

}  // namespace oceanrl
