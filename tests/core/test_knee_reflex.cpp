#include "core/knee_reflex.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace walker {
namespace {

constexpr int L = 0, R = 1;

KneeProfile profile(KneeVariant v, double rate = 1.0, double delta = 0.1, double eps = 0.3,
                    double k = 50.0) {
  KneeProfile p;
  p.variant = v;
  p.rate_rad_s = rate;
  p.delta_s = delta;
  p.duration_s = eps;
  p.k_per_s = k;
  return p;
}

TEST(KneeEq20, RampHoldRampBackToExactlyZero) {
  const KneeProfile p = profile(KneeVariant::eq20_ramp, 1.0, 0.1, 0.3);
  EXPECT_EQ(knee_profile_rad(p, -0.01), 0.0);
  EXPECT_EQ(knee_profile_rad(p, 0.0), 0.0);
  EXPECT_NEAR(knee_profile_rad(p, 0.05), 0.05, 1e-15);  // rising at +B
  EXPECT_NEAR(knee_profile_rad(p, 0.10), 0.10, 1e-15);  // plateau B delta
  EXPECT_NEAR(knee_profile_rad(p, 0.25), 0.10, 1e-15);  // hold for eps
  EXPECT_NEAR(knee_profile_rad(p, 0.40), 0.10, 1e-15);
  EXPECT_NEAR(knee_profile_rad(p, 0.45), 0.05, 1e-15);  // falling at -B
  EXPECT_EQ(knee_profile_end_s(p), 0.5);
  EXPECT_EQ(knee_profile_rad(p, 0.5), 0.0);
  EXPECT_EQ(knee_profile_rad(p, 0.7), 0.0);
  // Slopes: +B in the first delta, 0 in the hold, -B in the last delta.
  EXPECT_NEAR((knee_profile_rad(p, 0.06) - knee_profile_rad(p, 0.04)) / 0.02, 1.0, 1e-9);
  EXPECT_NEAR((knee_profile_rad(p, 0.30) - knee_profile_rad(p, 0.20)) / 0.10, 0.0, 1e-12);
  EXPECT_NEAR((knee_profile_rad(p, 0.46) - knee_profile_rad(p, 0.44)) / 0.02, -1.0, 1e-9);
}

TEST(KneeEq20, SampledProfileNeverExceedsPlateauAndEndsAtZero) {
  const KneeProfile p = profile(KneeVariant::eq20_ramp, 1.0, 0.1, 0.3);
  double max_beta = 0.0;
  for (int n = 0; n <= 100; ++n) {
    const double beta = knee_profile_rad(p, n * 0.01);
    EXPECT_GE(beta, 0.0);  // + = flexion only
    max_beta = std::max(max_beta, beta);
    if (n * 0.01 >= 0.5 + 1e-9) {
      EXPECT_EQ(beta, 0.0);
    }
  }
  EXPECT_NEAR(max_beta, 0.1, 1e-12);
}

TEST(KneeEq18, StepOfPlateauHeightForEps) {
  const KneeProfile p = profile(KneeVariant::eq18_step, 2.0, 0.1, 0.3);
  EXPECT_EQ(knee_profile_rad(p, -1e-9), 0.0);
  EXPECT_DOUBLE_EQ(knee_profile_rad(p, 0.0), 0.2);
  EXPECT_DOUBLE_EQ(knee_profile_rad(p, 0.29), 0.2);
  EXPECT_EQ(knee_profile_rad(p, 0.3), 0.0);
}

TEST(KneeEq21, ApproachesDelayedEq18ForLargeK) {
  const KneeProfile step = profile(KneeVariant::eq18_step, 1.0, 0.1, 0.3);
  const KneeProfile smooth = profile(KneeVariant::eq21_sigmoid, 1.0, 0.1, 0.3, 1e5);
  for (int n = 0; n <= 800; ++n) {
    const double tau = n * 0.001 + 0.0005;  // never on an edge
    // eq. 21's sigmoids sit at t0 + delta and t0 + delta + eps: eq. 18 delayed by delta.
    EXPECT_NEAR(knee_profile_rad(smooth, tau), knee_profile_rad(step, tau - 0.1), 1e-6) << tau;
  }
}

TEST(KneeEq21, DefaultsGiveBetaAtT0NearZeroAndEndExactlyZero) {
  const KneeProfile p = profile(KneeVariant::eq21_sigmoid, 1.0, 0.1, 0.3, 50.0);
  const double plateau = 0.1;
  EXPECT_LT(knee_profile_rad(p, 0.0), 1e-4 * plateau);
  EXPECT_GT(knee_profile_rad(p, 0.0), 0.0);
  EXPECT_NEAR(knee_profile_rad(p, 0.25), plateau, 1e-6 * plateau);
  const double end = knee_profile_end_s(p);
  EXPECT_LT(knee_profile_rad(p, end - 1e-9), 1e-15);  // nothing left to cut at the end
  EXPECT_EQ(knee_profile_rad(p, end), 0.0);
}

// Support states as a detector would produce them.
SupportState state(double t, Stance stance, std::array<double, 2> last_landing) {
  SupportState s;
  s.t_s = t;
  s.stance = stance;
  s.last_landing_t_s = last_landing;
  return s;
}

SupportState single_start(double t, Side side, std::array<double, 2> last_landing) {
  SupportState s = state(t, side == Side::left ? Stance::left : Stance::right, last_landing);
  s.events.single_support_start[foot_index(side)] = true;
  s.single_support_start_t_s[foot_index(side)] = t;
  return s;
}

TEST(KneeReflex, FiresOnTheLandingLegAtSingleSupportStart) {
  KneeReflex knee(profile(KneeVariant::eq20_ramp, 1.0, 0.1, 0.3));
  // Double support after the left foot landed at 1.0: nothing yet (landing alone is no trigger).
  SupportState ds = state(1.0, Stance::double_support, {1.0, 0.4});
  ds.events.landed[L] = true;
  ds.events.double_support_start = true;
  auto beta = knee.step(ds);
  EXPECT_EQ(beta[L], 0.0);
  EXPECT_EQ(beta[R], 0.0);
  // Right lifts at 1.1: single support on the left, which landed last -> left knee.
  beta = knee.step(single_start(1.1, Side::left, {1.0, 0.4}));
  EXPECT_EQ(beta[L], 0.0);  // beta(t0) = 0
  EXPECT_TRUE(knee.active(Side::left));
  EXPECT_EQ(knee.t0_s(Side::left), 1.1);
  beta = knee.step(state(1.15, Stance::left, {1.0, 0.4}));
  EXPECT_NEAR(beta[L], 0.05, 1e-12);
  EXPECT_EQ(beta[R], 0.0);
  beta = knee.step(state(1.4, Stance::left, {1.0, 0.4}));
  EXPECT_NEAR(beta[L], 0.1, 1e-12);
  beta = knee.step(state(1.6, Stance::left, {1.0, 0.4}));  // t0 + 2 delta + eps
  EXPECT_EQ(beta[L], 0.0);
  EXPECT_FALSE(knee.active(Side::left));
}

TEST(KneeReflex, BrushingTouchDoesNotFire) {
  KneeReflex knee(profile(KneeVariant::eq20_ramp));
  // Stance right; the left foot brushed the floor at 2.0 and lifted: single support on the right
  // starts again, but the right foot is not the landing leg.
  const auto beta = knee.step(single_start(2.05, Side::right, {2.0, 1.0}));
  EXPECT_FALSE(knee.active(Side::right));
  EXPECT_EQ(beta[R], 0.0);
  EXPECT_EQ(knee.step(state(2.15, Stance::right, {2.0, 1.0}))[R], 0.0);
}

TEST(KneeReflex, RetriggerWhileActiveIgnoredThenAllowed) {
  KneeReflex knee(profile(KneeVariant::eq20_ramp, 1.0, 0.1, 0.3));
  knee.step(single_start(1.0, Side::right, {0.5, 0.9}));
  knee.step(single_start(1.2, Side::right, {0.5, 1.15}));  // ignored
  EXPECT_EQ(knee.t0_s(Side::right), 1.0);
  EXPECT_NEAR(knee.step(state(1.45, Stance::right, {0.5, 1.15}))[R], 0.05, 1e-12);
  // At 1.5 the first profile is over and a new single support may fire in the same step.
  knee.step(single_start(1.5, Side::right, {0.5, 1.45}));
  EXPECT_EQ(knee.t0_s(Side::right), 1.5);
  EXPECT_NEAR(knee.step(state(1.55, Stance::right, {0.5, 1.45}))[R], 0.05, 1e-12);
}

TEST(KneeVariantNames, RoundTrip) {
  for (KneeVariant v : {KneeVariant::eq18_step, KneeVariant::eq20_ramp, KneeVariant::eq21_sigmoid})
    EXPECT_EQ(parse_knee_variant(to_string(v)), v);
  EXPECT_THROW(parse_knee_variant("eq19"), std::invalid_argument);
}

}  // namespace
}  // namespace walker
