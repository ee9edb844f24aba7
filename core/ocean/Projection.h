#pragma once

#include <cmath>

namespace oceanrl {

struct LonLat {
  double lon = 0.0;
  double lat = 0.0;
};

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

// Mean Earth radius (IUGG), metres.
inline constexpr double kEarthRadius = 6371008.8;
inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegToRad = kPi / 180.0;

// Local tangent plane about (lon0, lat0): x east, y north, metres. Equirectangular, so a
// regular lon/lat grid stays a regular metric grid; over a coastal region of ~100 km the
// distance error is well under 1%, far below the uncertainty of the currents themselves.
class LocalProjection {
 public:
  LocalProjection() = default;
  LocalProjection(double lon0, double lat0)
      : lon0_(lon0),
        lat0_(lat0),
        metresPerDegLon_(kEarthRadius * std::cos(lat0 * kDegToRad) * kDegToRad),
        metresPerDegLat_(kEarthRadius * kDegToRad) {}

  Vec2 toXY(LonLat p) const {
    return {(p.lon - lon0_) * metresPerDegLon_, (p.lat - lat0_) * metresPerDegLat_};
  }
  LonLat toLonLat(Vec2 p) const {
    return {lon0_ + p.x / metresPerDegLon_, lat0_ + p.y / metresPerDegLat_};
  }
  double lon0() const { return lon0_; }
  double lat0() const { return lat0_; }
  double metresPerDegLon() const { return metresPerDegLon_; }
  double metresPerDegLat() const { return metresPerDegLat_; }

 private:
  double lon0_ = 0.0;
  double lat0_ = 0.0;
  double metresPerDegLon_ = kEarthRadius * kDegToRad;
  double metresPerDegLat_ = kEarthRadius * kDegToRad;
};

}  // namespace oceanrl
