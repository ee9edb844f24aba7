// SPDX-License-Identifier: GPL-3.0-or-later
#include "ocean/NoGoAreas.h"

#include <cpl_error.h>
#include <gdal.h>
#include <ogr_geometry.h>
#include <ogr_spatialref.h>
#include <ogrsf_frmts.h>

#include <cmath>
#include <memory>
#include <mutex>

#include "Errors.h"
#include "io/InputFile.h"
#include "ocean/IsolatedRead.h"
#include "ocean/OgrSupport.h"

namespace oceanrl {
namespace {

constexpr std::size_t kMaxPoints = 10'000'000;

const char* typeName(OGRwkbGeometryType t) {
  switch (wkbFlatten(t)) {
    case wkbPoint:
    case wkbMultiPoint:
      return "a point";
    case wkbLineString:
    case wkbMultiLineString:
    case wkbCircularString:
    case wkbCompoundCurve:
    case wkbMultiCurve:
      return "a line";
    default:
      return "not a polygon";
  }
}

class Reader {
 public:
  explicit Reader(const std::string& path) : path_(path) {}

  std::vector<NoGoArea> run() {
    const QuietGdal quiet;
    GDALDatasetUniquePtr ds = openVectorFile(path_);
    if (!ds)
      throw DataError(path_ +
                      ": not a polygon file GDAL/OGR can read (GeoJSON, KML, GeoPackage, "
                      "Shapefile ...)");
    for (OGRLayer* layer : ds->GetLayers()) readLayer(*layer);
    if (areas_.empty())
      throw DataError(path_ + ": holds no polygon; a no-go file needs at least one polygon");
    return std::move(areas_);
  }

 private:
  void readLayer(OGRLayer& layer) {
    bool failed = false;
    const std::unique_ptr<OGRCoordinateTransformation> toWgs84Transform = toWgs84(layer, &failed);
    if (failed)
      throw DataError(path_ + ": layer '" + layer.GetName() +
                      "': its coordinate system cannot be turned into WGS 84");
    const int nameField = nameFieldOf(layer);
    for (const auto& feature : layer) {
      const OGRGeometry* geometry = feature->GetGeometryRef();
      if (geometry == nullptr || geometry->IsEmpty()) continue;
      std::string name =
          nameField >= 0 && feature->IsFieldSetAndNotNull(nameField)
              ? std::string(feature->GetFieldAsString(nameField))
              : "feature " + std::to_string(static_cast<long long>(feature->GetFID()));
      std::unique_ptr<OGRGeometry> linear(geometry->getLinearGeometry());
      if (!linear) throw DataError(path_ + ": " + name + ": its geometry cannot be read");
      if (toWgs84Transform && linear->transform(toWgs84Transform.get()) != OGRERR_NONE)
        throw DataError(path_ + ": " + name + ": cannot be transformed to WGS 84");
      addGeometry(*linear, name);
    }
  }

  static int nameFieldOf(OGRLayer& layer) {
    const OGRFeatureDefn* defn = layer.GetLayerDefn();
    for (const char* candidate : {"name", "Name", "NAME", "title"}) {
      const int k = defn->GetFieldIndex(candidate);
      if (k >= 0) return k;
    }
    return -1;
  }

  void addGeometry(const OGRGeometry& g, const std::string& name) {
    const OGRwkbGeometryType type = wkbFlatten(g.getGeometryType());
    if (type == wkbPolygon) return addPolygon(*g.toPolygon(), name);
    if (type == wkbMultiPolygon || type == wkbGeometryCollection) {
      for (const OGRGeometry* part : *g.toGeometryCollection()) addGeometry(*part, name);
      return;
    }
    throw DataError(path_ + ": " + name + " is " + typeName(type) +
                    ", not a polygon: a no-go area must be a polygon");
  }

  void addPolygon(const OGRPolygon& polygon, const std::string& name) {
    NoGoArea area;
    area.file = path_;
    area.name = name;
    for (const OGRLinearRing* ring : polygon) {
      std::vector<LonLat> points;
      points.reserve(static_cast<std::size_t>(ring->getNumPoints()));
      for (int k = 0; k < ring->getNumPoints(); ++k) {
        const LonLat p{ring->getX(k), ring->getY(k)};
        if (!(std::isfinite(p.lon) && std::isfinite(p.lat) && p.lon >= -360 && p.lon <= 360 &&
              p.lat >= -90 && p.lat <= 90))
          throw DataError(path_ + ": " + name + " has a point at " + std::to_string(p.lon) + ", " +
                          std::to_string(p.lat) +
                          ", which is not a longitude and latitude (is the file's coordinate "
                          "system given?)");
        points.push_back(p);
      }
      points_ += points.size();
      if (points_ > kMaxPoints)
        throw DataError(path_ + ": more than 10 million points of polygons: refused");
      if (points.size() >= 3) area.rings.push_back(std::move(points));
    }
    if (!area.rings.empty()) areas_.push_back(std::move(area));
  }

  const std::string& path_;
  std::vector<NoGoArea> areas_;
  std::size_t points_ = 0;
};

}  // namespace

std::vector<NoGoArea> readNoGoAreas(const std::string& path) {
  // Refused at once when missing or not a regular file (a FIFO would block GDAL).
  { const InputFile check = openInputFileForData(path); }
  return isolatedRead<std::vector<NoGoArea>>(
      path, [&] { return Reader(path).run(); },
      [](ResultWriter& out, const std::vector<NoGoArea>& areas) {
        out.value<std::uint64_t>(areas.size());
        for (const NoGoArea& a : areas) {
          out.text(a.file);
          out.text(a.name);
          out.value<std::uint64_t>(a.rings.size());
          for (const auto& ring : a.rings) out.array(ring);
        }
      },
      [](ResultReader& in) {
        std::vector<NoGoArea> areas;
        const auto n = in.value<std::uint64_t>();
        for (std::uint64_t k = 0; k < n; ++k) {
          NoGoArea a;
          a.file = in.text();
          a.name = in.text();
          const auto rings = in.value<std::uint64_t>();
          for (std::uint64_t r = 0; r < rings; ++r) a.rings.push_back(in.array<LonLat>());
          areas.push_back(std::move(a));
        }
        return areas;
      });
}

std::vector<std::string> noGoFileList(const std::string& list) {
  std::vector<std::string> files;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = list.find(',', start);
    const std::string one =
        list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (!one.empty()) files.push_back(one);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return files;
}

std::vector<NoGoArea> readNoGoFiles(const std::string& list) {
  std::vector<NoGoArea> all;
  for (const std::string& file : noGoFileList(list)) {
    std::vector<NoGoArea> areas = readNoGoAreas(file);
    all.insert(all.end(), std::make_move_iterator(areas.begin()),
               std::make_move_iterator(areas.end()));
  }
  return all;
}

}  // namespace oceanrl
