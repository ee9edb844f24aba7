// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/PathFile.h"

#include <cpl_error.h>
#include <gdal.h>
#include <ogr_geometry.h>
#include <ogr_spatialref.h>
#include <ogrsf_frmts.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <memory>
#include <mutex>
#include <sstream>

#include "Errors.h"
#include "io/InputFile.h"
#include "io/JsonText.h"
#include "ocean/IsolatedRead.h"
#include "ocean/OgrSupport.h"

namespace oceanrl {
namespace {

constexpr std::uint64_t kMaxTextFile = 256ull << 20;
constexpr std::size_t kMaxPoints = 10'000'000;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::string extensionOf(const std::string& path) {
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  return lower(path.substr(dot + 1));
}

void requireLonLat(const std::string& path, LonLat p, std::size_t index) {
  if (!(std::isfinite(p.lon) && std::isfinite(p.lat) && p.lon >= -360 && p.lon <= 360 &&
        p.lat >= -90 && p.lat <= 90))
    throw DataError(path + ": point " + std::to_string(index + 1) + " (" + std::to_string(p.lon) +
                    ", " + std::to_string(p.lat) + ") is not a longitude and latitude");
}

// QGroundControl's plan: mission.items, SimpleItems whose frame is global (0, 3, 10) with a
// position in params[4] (latitude) and params[5] (longitude).
PathFile readPlan(const std::string& path) {
  nlohmann::json plan;
  try {
    plan = parseJsonText(readDataFile(path, kMaxTextFile), path);
  } catch (const SettingsError& e) {
    throw DataError(e.what());
  }
  PathFile out;
  out.format = "QGroundControl plan";
  const auto mission = plan.find("mission");
  if (!plan.is_object() || mission == plan.end() || !mission->is_object() ||
      !mission->contains("items") || !(*mission)["items"].is_array())
    throw DataError(path + ": not a QGroundControl plan (no mission.items)");
  for (const auto& item : (*mission)["items"]) {
    if (!item.is_object() || item.value("type", std::string()) != "SimpleItem") continue;
    const auto params = item.find("params");
    if (params == item.end() || !params->is_array() || params->size() < 6) continue;
    const auto& lat = (*params)[4];
    const auto& lon = (*params)[5];
    if (!lat.is_number() || !lon.is_number()) continue;  // a command without a position
    if (lat.get<double>() == 0.0 && lon.get<double>() == 0.0) continue;
    out.points.push_back({lon.get<double>(), lat.get<double>()});
  }
  return out;
}

// A CSV with a header naming the longitude and latitude columns.
PathFile readCsv(const std::string& path) {
  const std::string text = readDataFile(path, kMaxTextFile);
  std::istringstream in(text);
  std::string line;
  auto split = [](const std::string& l) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream s(l);
    while (std::getline(
        s, cell, l.find(';') != std::string::npos && l.find(',') == std::string::npos ? ';' : ','))
      cells.push_back(cell);
    return cells;
  };
  if (!std::getline(in, line)) throw DataError(path + ": empty file");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const auto header = split(line);
  int lonColumn = -1, latColumn = -1;
  for (int k = 0; k < static_cast<int>(header.size()); ++k) {
    std::string h = lower(header[k]);
    h.erase(std::remove(h.begin(), h.end(), '"'), h.end());
    h.erase(std::remove(h.begin(), h.end(), ' '), h.end());
    if (lonColumn < 0 && (h == "lon" || h == "lng" || h == "long" || h == "longitude" || h == "x"))
      lonColumn = k;
    if (latColumn < 0 && (h == "lat" || h == "latitude" || h == "y")) latColumn = k;
  }
  if (lonColumn < 0 || latColumn < 0)
    throw DataError(path +
                    ": a waypoint CSV needs a header naming its longitude and latitude columns "
                    "(lon, longitude / lat, latitude)");
  PathFile out;
  out.format = "waypoint CSV";
  int row = 1;
  while (std::getline(in, line)) {
    ++row;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const auto cells = split(line);
    const std::size_t need = static_cast<std::size_t>(std::max(lonColumn, latColumn));
    if (cells.size() <= need)
      throw DataError(path + ": row " + std::to_string(row) + " has no longitude or latitude");
    char* end = nullptr;
    const double lon = std::strtod(cells[lonColumn].c_str(), &end);
    const bool lonOk = end != cells[lonColumn].c_str();
    const double lat = std::strtod(cells[latColumn].c_str(), &end);
    if (!lonOk || end == cells[latColumn].c_str())
      throw DataError(path + ": row " + std::to_string(row) + ": '" + cells[lonColumn] + "', '" +
                      cells[latColumn] + "' is not a longitude and latitude");
    out.points.push_back({lon, lat});
    if (out.points.size() > kMaxPoints) throw DataError(path + ": more than 10 million points");
  }
  return out;
}

// Through GDAL/OGR: the first line, else the points in order.
PathFile readOgr(const std::string& path) {
  const QuietGdal quiet;
  GDALDatasetUniquePtr ds = openVectorFile(path);
  if (!ds)
    throw DataError(path +
                    ": not a path file oceanrl can read (GPX, GeoJSON, KML, a waypoint CSV or a "
                    "QGroundControl plan)");
  const std::string driver = ds->GetDriver() ? ds->GetDriver()->GetDescription() : "OGR";
  PathFile line, points;
  for (OGRLayer* layer : ds->GetLayers()) {
    bool failed = false;
    const std::unique_ptr<OGRCoordinateTransformation> toWgs84Transform = toWgs84(*layer, &failed);
    for (const auto& feature : layer) {
      const OGRGeometry* g = feature->GetGeometryRef();
      if (g == nullptr || g->IsEmpty()) continue;
      std::unique_ptr<OGRGeometry> linear(g->getLinearGeometry());
      if (!linear) continue;
      if ((failed || toWgs84Transform) &&
          (failed || linear->transform(toWgs84Transform.get()) != OGRERR_NONE))
        throw DataError(path + ": its coordinates cannot be transformed to WGS 84");
      const OGRwkbGeometryType type = wkbFlatten(linear->getGeometryType());
      auto addLine = [&](const OGRLineString& l) {
        for (int k = 0; k < l.getNumPoints(); ++k) line.points.push_back({l.getX(k), l.getY(k)});
      };
      if (line.points.empty() && type == wkbLineString) {
        addLine(*linear->toLineString());
        line.format = driver + " line";
      } else if (line.points.empty() && type == wkbMultiLineString) {
        for (const OGRLineString* part : *linear->toMultiLineString()) addLine(*part);
        line.format = driver + " track";
      } else if (type == wkbPoint) {
        const OGRPoint* p = linear->toPoint();
        points.points.push_back({p->getX(), p->getY()});
        points.format = driver + " points";
      }
      if (line.points.size() + points.points.size() > kMaxPoints)
        throw DataError(path + ": more than 10 million points");
    }
    // A GPX's route or track comes before its waypoints' layer is read: a line wins.
    if (!line.points.empty()) break;
  }
  return !line.points.empty() ? line : points;
}

}  // namespace

PathFile readPathFile(const std::string& path) {
  { const InputFile check = openInputFileForData(path); }  // missing, FIFO: refused at once
  const std::string ext = extensionOf(path);
  PathFile out;
  if (ext == "plan") {
    out = readPlan(path);
  } else if (ext == "csv" || ext == "txt") {
    out = readCsv(path);
  } else {
    out = isolatedRead<PathFile>(
        path, [&] { return readOgr(path); },
        [](ResultWriter& w, const PathFile& p) {
          w.text(p.format);
          w.array(p.points);
        },
        [](ResultReader& r) {
          PathFile p;
          p.format = r.text();
          p.points = r.array<LonLat>();
          return p;
        });
  }
  for (std::size_t k = 0; k < out.points.size(); ++k) requireLonLat(path, out.points[k], k);
  if (out.points.size() < 2)
    throw DataError(path + ": holds " + std::to_string(out.points.size()) +
                    (out.points.size() == 1 ? " point" : " points") +
                    "; a path needs at least two");
  return out;
}

}  // namespace oceanrl
