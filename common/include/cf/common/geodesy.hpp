#pragma once
// Geodetic (WGS-84) <-> local ENU at a mission origin, with GeographicLib's LocalCartesian
// (exact ellipsoidal transformation, not a flat-earth approximation).
#include <GeographicLib/LocalCartesian.hpp>

#include "cf/common/geometry.hpp"

namespace cf {

struct GeoPoint {
  double lat = 0.0;
  double lon = 0.0;
  double alt = 0.0;
};

class LocalFrame {
 public:
  explicit LocalFrame(const GeoPoint& origin);
  [[nodiscard]] Vec3 to_enu(const GeoPoint& p) const;
  [[nodiscard]] GeoPoint to_geo(const Vec3& enu) const;
  [[nodiscard]] const GeoPoint& origin() const { return origin_; }

 private:
  GeoPoint origin_;
  GeographicLib::LocalCartesian proj_;
};

}  // namespace cf
