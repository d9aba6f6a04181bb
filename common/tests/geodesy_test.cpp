#include "cf/common/geodesy.hpp"

#include <gtest/gtest.h>

namespace cf {
namespace {

TEST(LocalFrame, OriginMapsToZero) {
  const LocalFrame frame({54.1717, 10.1322, 30.0});
  const Vec3 p = frame.to_enu({54.1717, 10.1322, 30.0});
  EXPECT_NEAR(p.norm(), 0.0, 1e-9);
}

TEST(LocalFrame, OneThousandthDegreeNorthIsAbout111Metres) {
  // Arrange: meridian radius M = a(1-e2)/(1-e2 sin2(54 deg))^1.5 = 6377298 m; 0.001 deg of arc = 111.305 m.
  const LocalFrame frame({54.0, 10.0, 0.0});
  // Act
  const Vec3 p = frame.to_enu({54.001, 10.0, 0.0});
  // Assert
  EXPECT_NEAR(p.y(), 111.305, 0.005);
  EXPECT_NEAR(p.x(), 0.0, 1e-6);
}

TEST(LocalFrame, RoundTripIsExactToMillimetres) {
  const LocalFrame frame({37.41, -6.0, 10.0});
  const Vec3 enu(1234.5, -987.25, 42.0);
  const Vec3 back = frame.to_enu(frame.to_geo(enu));
  EXPECT_NEAR((back - enu).norm(), 0.0, 1e-3);
}

}  // namespace
}  // namespace cf
