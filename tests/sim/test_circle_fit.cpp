#include "sim/circle_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace walker;

TEST(CircleFit, RecoversAnArcOfKnownRadius) {
  std::vector<double> x, y;
  for (int i = 0; i < 50; ++i) {
    const double a = 0.05 * i;  // 2.5 rad of arc
    x.push_back(1.0 + 0.65 * std::cos(a) + 0.002 * std::sin(7.0 * i));
    y.push_back(-2.0 + 0.65 * std::sin(a));
  }
  const Circle c = fit_circle(x, y);
  ASSERT_TRUE(c.ok);
  EXPECT_NEAR(c.radius_m, 0.65, 0.005);
  EXPECT_NEAR(c.cx, 1.0, 0.01);
  EXPECT_NEAR(c.cy, -2.0, 0.01);
}

TEST(CircleFit, RejectsDegenerateInput) {
  EXPECT_FALSE(fit_circle({0, 1}, {0, 1}).ok);
}
