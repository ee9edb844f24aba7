// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cmath>
#include <cstddef>

namespace oceanrl {

struct LonLat {
  double lon = 0.0;
  double lat = 0.0;
};

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

// Longitudes of a region in one convention, in place: -180..180 unless the region crosses
// the 180th meridian, then 0..360 (whichever gives the narrower span). Files in 0..360
// (240.5 for 119.5 W) and files in -180..180 then read alike. Non-finite values stay.
inline void normaliseLongitudes(double* lon, size_t n) {
  double loA = 1e300, hiA = -1e300, loB = 1e300, hiB = -1e300;
  for (size_t k = 0; k < n; ++k) {
    if (!std::isfinite(lon[k])) continue;
    const double a = std::remainder(lon[k], 360.0);  // [-180, 180]
    const double b = a < 0 ? a + 360.0 : a;          // [0, 360)
    loA = a < loA ? a : loA;
    hiA = a > hiA ? a : hiA;
    loB = b < loB ? b : loB;
    hiB = b > hiB ? b : hiB;
  }
  const bool eastern = hiB - loB < hiA - loA - 1e-9;
  for (size_t k = 0; k < n; ++k) {
    if (!std::isfinite(lon[k])) continue;
    const double a = std::remainder(lon[k], 360.0);
    lon[k] = eastern && a < 0 ? a + 360.0 : a;
  }
}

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

  // Longitudes are taken modulo 360 about lon0: 241.3 and -118.7 are the same point, so a
  // user may type either convention whichever the file uses.
  Vec2 toXY(LonLat p) const {
    return {std::remainder(p.lon - lon0_, 360.0) * metresPerDegLon_,
            (p.lat - lat0_) * metresPerDegLat_};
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
