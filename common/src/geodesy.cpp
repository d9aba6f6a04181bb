#include "cf/common/geodesy.hpp"

namespace cf {

LocalFrame::LocalFrame(const GeoPoint& origin) : origin_(origin), proj_(origin.lat, origin.lon, origin.alt) {}

Vec3 LocalFrame::to_enu(const GeoPoint& p) const {
  Vec3 out;
  proj_.Forward(p.lat, p.lon, p.alt, out.x(), out.y(), out.z());
  return out;
}

GeoPoint LocalFrame::to_geo(const Vec3& enu) const {
  GeoPoint g;
  proj_.Reverse(enu.x(), enu.y(), enu.z(), g.lat, g.lon, g.alt);
  return g;
}

}  // namespace cf
