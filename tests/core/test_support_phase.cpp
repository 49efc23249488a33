#include "core/support_phase.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace walker {
namespace {

// Each foot's force spread evenly over its 4 corners.
SensorFrame frame(double t_s, double left_N, double right_N) {
  SensorFrame f;
  f.t_s = t_s;
  for (int k = 0; k < 4; ++k) {
    f.sole_force_N[kLeftFootFirstSensor + k] = left_N / 4.0;
    f.sole_force_N[kRightFootFirstSensor + k] = right_N / 4.0;
  }
  return f;
}

constexpr int L = 0, R = 1;

TEST(SupportPhase, RejectsBadConfig) {
  EXPECT_THROW(SupportPhase({0.0, 0.15, 0.05}), std::invalid_argument);
  EXPECT_THROW(SupportPhase({70.0, 0.05, 0.05}), std::invalid_argument);
  EXPECT_THROW(SupportPhase({70.0, 0.05, 0.10}), std::invalid_argument);
  EXPECT_THROW(SupportPhase({70.0, 0.15, -0.01}), std::invalid_argument);
  EXPECT_NO_THROW(SupportPhase({70.0, 0.15, 0.0}));
}

TEST(SupportPhase, ThresholdsAreFractionsOfBodyWeight) {
  SupportPhase sp({100.0, 0.2, 0.05});
  EXPECT_DOUBLE_EQ(sp.on_threshold_N(), 20.0);
  EXPECT_DOUBLE_EQ(sp.off_threshold_N(), 5.0);
}

TEST(SupportPhase, HysteresisBand) {
  SupportPhase sp({100.0, 0.2, 0.05});  // on 20 N, off 5 N
  EXPECT_FALSE(sp.update(frame(0.00, 12.0, 0.0)).loaded[L]);  // in the band, from unloaded: stays off
  EXPECT_FALSE(sp.update(frame(0.01, 19.9, 0.0)).loaded[L]);
  EXPECT_TRUE(sp.update(frame(0.02, 20.0, 0.0)).loaded[L]);   // reaches on
  EXPECT_TRUE(sp.update(frame(0.03, 12.0, 0.0)).loaded[L]);   // in the band, from loaded: stays on
  EXPECT_TRUE(sp.update(frame(0.04, 5.0, 0.0)).loaded[L]);
  EXPECT_FALSE(sp.update(frame(0.05, 4.9, 0.0)).loaded[L]);   // below off
  EXPECT_FALSE(sp.update(frame(0.06, 12.0, 0.0)).loaded[L]);
}

TEST(SupportPhase, WalkingSequenceEventsAndTimes) {
  SupportPhase sp({70.0, 0.15, 0.05});
  // First frame: set down on both feet -> both land now, double support.
  SupportState s = sp.update(frame(0.0, 35.0, 35.0));
  EXPECT_EQ(s.stance, Stance::double_support);
  EXPECT_TRUE(s.events.landed[L]);
  EXPECT_TRUE(s.events.landed[R]);
  EXPECT_TRUE(s.events.double_support_start);
  EXPECT_EQ(s.last_landing_t_s[L], 0.0);
  EXPECT_EQ(s.last_landing_t_s[R], 0.0);

  // Nothing changes: no events.
  s = sp.update(frame(0.05, 30.0, 40.0));
  EXPECT_FALSE(s.events.landed[L] || s.events.landed[R] || s.events.lifted[L] || s.events.lifted[R]);
  EXPECT_FALSE(s.events.double_support_start || s.events.flight_start);
  EXPECT_FALSE(s.events.single_support_start[L] || s.events.single_support_start[R]);

  // Left lifts: single support on the right starts.
  s = sp.update(frame(0.10, 0.0, 68.0));
  EXPECT_EQ(s.stance, Stance::right);
  EXPECT_TRUE(s.events.lifted[L]);
  EXPECT_TRUE(s.events.single_support_start[R]);
  EXPECT_FALSE(s.events.single_support_start[L]);
  EXPECT_EQ(s.single_support_start_t_s[R], 0.10);
  EXPECT_EQ(s.single_support_start_t_s[L], kNever_s);

  // Left lands: double support, landing time recorded.
  s = sp.update(frame(0.50, 20.0, 48.0));
  EXPECT_EQ(s.stance, Stance::double_support);
  EXPECT_TRUE(s.events.landed[L]);
  EXPECT_TRUE(s.events.double_support_start);
  EXPECT_EQ(s.last_landing_t_s[L], 0.50);
  EXPECT_EQ(s.last_landing_t_s[R], 0.0);
  EXPECT_TRUE(s.landed_last(Side::left));
  EXPECT_FALSE(s.landed_last(Side::right));

  // Right lifts: single support on the (landing) left foot.
  s = sp.update(frame(0.60, 68.0, 2.0));
  EXPECT_EQ(s.stance, Stance::left);
  EXPECT_TRUE(s.events.lifted[R]);
  EXPECT_TRUE(s.events.single_support_start[L]);
  EXPECT_EQ(s.single_support_start_t_s[L], 0.60);
  EXPECT_EQ(s.single_support_start_t_s[R], 0.10);  // kept from before
}

TEST(SupportPhase, FlightAndLandingFromFlight) {
  SupportPhase sp({70.0, 0.15, 0.05});
  sp.update(frame(0.0, 0.0, 68.0));
  SupportState s = sp.update(frame(0.1, 0.0, 0.0));
  EXPECT_EQ(s.stance, Stance::none);
  EXPECT_TRUE(s.events.flight_start);
  EXPECT_TRUE(s.events.lifted[R]);
  s = sp.update(frame(0.2, 50.0, 0.0));
  EXPECT_EQ(s.stance, Stance::left);
  EXPECT_TRUE(s.events.landed[L]);
  EXPECT_TRUE(s.events.single_support_start[L]);
  EXPECT_EQ(s.last_landing_t_s[L], 0.2);
}

TEST(SupportPhase, StartingInTheAirIsNoLanding) {
  SupportPhase sp;
  SupportState s = sp.update(frame(0.0, 0.0, 0.0));
  EXPECT_EQ(s.stance, Stance::none);
  EXPECT_FALSE(s.events.flight_start);  // never was in contact
  EXPECT_FALSE(s.landed_last(Side::left));
  EXPECT_FALSE(s.landed_last(Side::right));
  EXPECT_EQ(s.last_landing_t_s[L], kNever_s);
}

TEST(SupportPhase, BrushingSwingFootIsNotTheLandingLeg) {
  SupportPhase sp({70.0, 0.15, 0.05});
  sp.update(frame(0.0, 35.0, 35.0));
  sp.update(frame(0.1, 0.0, 68.0));           // single right
  sp.update(frame(0.2, 15.0, 55.0));          // left brushes the floor
  SupportState s = sp.update(frame(0.25, 0.0, 68.0));  // and lifts again
  EXPECT_TRUE(s.events.single_support_start[R]);
  EXPECT_FALSE(s.landed_last(Side::right));  // the last landing was the left foot's
}

TEST(SupportPhase, ResetForgetsEverything) {
  SupportPhase sp;
  sp.update(frame(0.0, 35.0, 35.0));
  sp.reset();
  EXPECT_EQ(sp.state().stance, Stance::none);
  EXPECT_EQ(sp.state().last_landing_t_s[L], kNever_s);
  SupportState s = sp.update(frame(1.0, 35.0, 35.0));
  EXPECT_TRUE(s.events.landed[L]);
  EXPECT_EQ(s.last_landing_t_s[R], 1.0);
}

TEST(SupportPhase, ParamSpecsMatchDefaults) {
  const SupportPhaseConfig d;
  const auto& specs = support_phase_param_specs();
  ASSERT_EQ(specs.size(), 2u);
  EXPECT_EQ(specs[0].name, "support_on_fraction");
  EXPECT_EQ(specs[0].default_value, d.on_fraction);
  EXPECT_EQ(specs[1].name, "support_off_fraction");
  EXPECT_EQ(specs[1].default_value, d.off_fraction);
}

}  // namespace
}  // namespace walker
