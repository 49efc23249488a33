#include "core/hip_reflex.hpp"

#include <gtest/gtest.h>

#include "core/reflex_scales.hpp"

namespace walker {
namespace {

TEST(HipReflex, GIsProportionalToLateralTilt) {
  const double k_G = kScaleHipG * 2040.0;  // thesis B1 = 2040
  EXPECT_DOUBLE_EQ(hip_reflex(k_G, 0.1, 0.05).hip2_radius_input_G, -2.04 * 0.05);
  EXPECT_DOUBLE_EQ(hip_reflex(k_G, 0.1, -0.05).hip2_radius_input_G, 2.04 * 0.05);
  EXPECT_DOUBLE_EQ(hip_reflex(k_G, 0.1, 0.04).hip2_radius_input_G,
                   2.0 * hip_reflex(k_G, 0.1, 0.02).hip2_radius_input_G);
  EXPECT_EQ(hip_reflex(k_G, 0.1, 0.0).hip2_radius_input_G, 0.0);
}

TEST(HipReflex, AnkleRestoresTheRoll) {
  const double k_ankle = kScaleHipAnkle * 100.0;  // thesis B2 = 100 -> 0.1 rad/rad
  // Leaning right (roll > 0): the sole normal turns to +y (ankle roll > 0), pushing the body left.
  const HipReflexOutput right_lean = hip_reflex(2.04, k_ankle, 0.03);
  EXPECT_DOUBLE_EQ(right_lean.ankle2_beta_rad, 0.1 * 0.03);
  const HipReflexOutput left_lean = hip_reflex(2.04, k_ankle, -0.03);
  EXPECT_LT(left_lean.ankle2_beta_rad, 0.0);
  // G and the ankle correction always have opposite signs ("specular").
  EXPECT_LT(right_lean.hip2_radius_input_G * right_lean.ankle2_beta_rad, 0.0);
  EXPECT_LT(left_lean.hip2_radius_input_G * left_lean.ankle2_beta_rad, 0.0);
}

TEST(HipReflex, ThesisGainGivesAModestRadiusChange) {
  // With the gyro-unit calibration, B1 = 2040 and a 0.05 rad tilt change the unit radius by
  // ~G/2 = 5 %, not by ~50x (which the raw thesis number would give).
  const double G = -hip_reflex(kScaleHipG * 2040.0, 0.0, 0.05).hip2_radius_input_G;
  EXPECT_GT(G, 0.01);
  EXPECT_LT(G, 0.5);
}

}  // namespace
}  // namespace walker
