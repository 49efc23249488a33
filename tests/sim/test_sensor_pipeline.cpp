// The sensor pipeline: impact refresh and whole-step delays, as pure functions of the frames.
#include "sim/sensor_pipeline.hpp"

#include <gtest/gtest.h>

#include <algorithm>

using namespace walker;

TEST(SensorPipeline, DelaysWholeFrames) {
  SensorPipeline p(SensorRefresh::step, 2);
  for (int i = 0; i < 5; ++i) {
    SensorFrame f;
    f.t_s = i;
    EXPECT_EQ(p.push(f, {true, true}).t_s, std::max(0, i - 2));
  }
}

TEST(SensorPipeline, ImpactRefreshHoldsASoleInTheAir) {
  SensorPipeline p(SensorRefresh::impact, 0);
  SensorFrame f;
  f.sole_force_N = {1, 2, 3, 4, 5, 6, 7, 8};
  EXPECT_EQ(p.push(f, {true, true}).sole_force_N[0], 1.0);
  SensorFrame g;  // both read 0 now, the left sole in the air
  EXPECT_EQ(p.push(g, {false, true}).sole_force_N[0], 1.0);  // held
  EXPECT_EQ(p.push(g, {false, true}).sole_force_N[4], 0.0);  // refreshed
  // Every control step refresh: no hold.
  SensorPipeline q(SensorRefresh::step, 0);
  q.push(f, {true, true});
  EXPECT_EQ(q.push(g, {false, true}).sole_force_N[0], 0.0);
}
