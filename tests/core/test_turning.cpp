#include "core/turning.hpp"

#include <gtest/gtest.h>

#include <cstring>

namespace walker {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(Turning, AlphaWhenLeftLegForwardMinusBetaWhenBack) {
  EXPECT_DOUBLE_EQ(turning_hip3_right_rad(0.13, 0.11, +1.0), 0.13);
  EXPECT_DOUBLE_EQ(turning_hip3_right_rad(0.13, 0.11, -1.0), -0.11);
  EXPECT_DOUBLE_EQ(turning_hip3_right_rad(0.13, 0.11, 0.0), 0.01);  // midway: (alpha - beta)/2
}

TEST(Turning, ZeroAnglesGiveExactlyPositiveZero) {
  for (double u : {-1.0, -0.3, 0.0, 0.7, 1.0}) {
    const double h = turning_hip3_right_rad(0.0, 0.0, u);
    const double zero = 0.0;
    EXPECT_EQ(std::memcmp(&h, &zero, sizeof h), 0) << u;
  }
}

TEST(Turning, PhaseAndNormalizedInputs) {
  EXPECT_DOUBLE_EQ(turning_u_from_left_hip1_phase(0.0), 1.0);
  EXPECT_DOUBLE_EQ(turning_u_from_left_hip1_phase(kPi), -1.0);
  EXPECT_NEAR(turning_u_from_left_hip1_phase(kPi / 2), 0.0, 1e-15);
  EXPECT_EQ(turning_u_from_left_hip1_normalized(-1.0), 1.0);  // most flexed = fully forward
  EXPECT_EQ(turning_u_from_left_hip1_normalized(1.0), -1.0);
  EXPECT_EQ(turning_u_from_left_hip1_normalized(-1.3), 1.0);  // clamped
  EXPECT_DOUBLE_EQ(turning_hip3_right_rad(0.13, 0.11, turning_u_from_left_hip1_phase(0.0)), 0.13);
}

TEST(Turning, PhaseFromCpgPutsZeroAtMostFlexedHip1) {
  // hip1 = A cos(theta): for A > 0 the minimum (leg forward) is at theta = pi -> phi = 0.
  EXPECT_NEAR(turning_phase_from_cpg(kPi, 0.3), 0.0, 1e-15);
  EXPECT_NEAR(turning_phase_from_cpg(0.0, 0.3), kPi, 1e-15);
  EXPECT_NEAR(turning_phase_from_cpg(0.0, -0.3), 0.0, 1e-15);  // A < 0: minimum at theta = 0
  const double phi = turning_phase_from_cpg(1.9 * kPi, 0.3);
  EXPECT_GE(phi, 0.0);
  EXPECT_LT(phi, 2.0 * kPi);
  EXPECT_NEAR(phi, 0.9 * kPi, 1e-12);
}

TEST(Turning, SumSplitKeepsThesisRatio) {
  const TurnAngles a = turn_angles_from_sum(0.24);
  EXPECT_DOUBLE_EQ(a.turn_alpha_rad, 0.13);
  EXPECT_DOUBLE_EQ(a.turn_beta_rad, 0.11);
  const TurnAngles b = turn_angles_from_sum(0.17);
  EXPECT_NEAR(b.turn_alpha_rad + b.turn_beta_rad, 0.17, 1e-15);
  EXPECT_NEAR(b.turn_alpha_rad / b.turn_beta_rad, kTurnAlphaOverBeta, 1e-12);
}

}  // namespace
}  // namespace walker
