#include "cf/ual/radio_impairment.hpp"

#include <gtest/gtest.h>

namespace cf::ual {
namespace {

TEST(RadioImpairment, LosesTheConfiguredShareAndDelaysTheRest) {
  RadioImpairment radio({0.05, 0.1, 0.02}, "drone1");
  int lost = 0;
  double min_delay = 1, max_delay = 0;
  for (int i = 0; i < 20000; ++i) {
    const auto d = radio.pass();
    if (!d) {
      ++lost;
      continue;
    }
    min_delay = std::min(min_delay, *d);
    max_delay = std::max(max_delay, *d);
  }
  EXPECT_NEAR(lost / 20000.0, 0.05, 0.006);  // 4 sigma of a binomial(20000, 0.05)
  EXPECT_GE(min_delay, 0.08);
  EXPECT_LE(max_delay, 0.12);
  EXPECT_LT(min_delay, 0.081);
  EXPECT_EQ(radio.lost(), static_cast<std::uint64_t>(lost));
}

TEST(RadioImpairment, TheSameSeedLosesTheSameSamples) {
  RadioImpairment a({0.3, 0, 0}, "x"), b({0.3, 0, 0}, "x"), c({0.3, 0, 0}, "y");
  int same_ab = 0, same_ac = 0;
  for (int i = 0; i < 1000; ++i) {
    const bool la = !a.pass(), lb = !b.pass(), lc = !c.pass();
    same_ab += la == lb;
    same_ac += la == lc;
  }
  EXPECT_EQ(same_ab, 1000);
  EXPECT_LT(same_ac, 1000);
}

TEST(RadioImpairment, ANoneImpairedRadioPassesEverythingAtOnce) {
  RadioImpairment r({}, "z");
  EXPECT_FALSE(r.active());
  EXPECT_EQ(r.pass(), std::optional<double>(0.0));
}

}  // namespace
}  // namespace cf::ual
