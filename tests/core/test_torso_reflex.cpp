#include "core/torso_reflex.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "core/reflex_scales.hpp"

namespace walker {
namespace {

SensorFrame pitched(double tilt_pitch_rad, double pitch_rate_rad_s = 0.0) {
  SensorFrame f;
  f.tilt_pitch_rad = tilt_pitch_rad;
  f.gyro_rad_s = {0.0, pitch_rate_rad_s, 0.0};
  return f;
}

TEST(TorsoReflex, LeaningBackUphillBendsForward) {
  const double k = kScaleTorsoTilt * 800.0;  // 0.8 rad/rad
  TorsoReflex r(TorsoSignal::tilt_pitch_rad, k);
  const double slope = 3.0 * 3.14159265358979323846 / 180.0;
  const double beta = r.step(pitched(-slope));
  EXPECT_GT(beta, 0.0);
  EXPECT_NEAR(beta, 0.8 * slope, 1e-15);
}

TEST(TorsoReflex, IntegratesTheDerivativeOfTheTilt) {
  const double k = 0.9;
  TorsoReflex r(TorsoSignal::tilt_pitch_rad, k);
  double prev_c = 0.0, prev_beta = 0.0;
  for (double c : {0.01, -0.02, -0.05, -0.05, -0.03, 0.0}) {
    const double beta = r.step(pitched(c));
    EXPECT_NEAR(beta - prev_beta, -k * (c - prev_c), 1e-15);
    prev_c = c;
    prev_beta = beta;
  }
  EXPECT_NEAR(prev_beta, 0.0, 1e-15);  // back upright -> back to 0
}

TEST(TorsoReflex, RateReadingUsesGyroPitchRate) {
  TorsoReflex r(TorsoSignal::gyro_pitch_rate_rad_s, 0.5);
  EXPECT_NEAR(r.step(pitched(0.3, -0.2)), 0.1, 1e-15);  // tilt ignored, pitching back -> forward
  EXPECT_EQ(torso_signal(TorsoSignal::tilt_pitch_rad, pitched(0.3, -0.2)), 0.3);
  EXPECT_EQ(torso_signal(TorsoSignal::gyro_pitch_rate_rad_s, pitched(0.3, -0.2)), -0.2);
}

TEST(TorsoReflex, Reset) {
  TorsoReflex r(TorsoSignal::tilt_pitch_rad, 1.0);
  r.step(pitched(-0.1));
  r.reset();
  EXPECT_EQ(r.beta_rad(), 0.0);
  EXPECT_NEAR(r.step(pitched(-0.1)), 0.1, 1e-15);
}

TEST(TorsoSignalNames, RoundTrip) {
  for (TorsoSignal s : {TorsoSignal::tilt_pitch_rad, TorsoSignal::gyro_pitch_rate_rad_s})
    EXPECT_EQ(parse_torso_signal(to_string(s)), s);
  EXPECT_THROW(parse_torso_signal("yaw"), std::invalid_argument);
}

}  // namespace
}  // namespace walker
