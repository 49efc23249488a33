#include "core/ankle_reflex.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace walker {
namespace {

constexpr int L = 0, R = 1;
constexpr double kPi = 3.14159265358979323846;

// A foot with total force f whose lateral CoP (right minus left side) is c.
void set_foot(SensorFrame& fr, Side side, double f_N, double c_N) {
  const int first = side == Side::left ? kLeftFootFirstSensor : kRightFootFirstSensor;
  const double right_side = (f_N + c_N) / 2.0, left_side = (f_N - c_N) / 2.0;
  fr.sole_force_N[first + 0] = left_side / 2.0;   // front-left
  fr.sole_force_N[first + 1] = right_side / 2.0;  // front-right
  fr.sole_force_N[first + 2] = right_side / 2.0;  // rear-right
  fr.sole_force_N[first + 3] = left_side / 2.0;   // rear-left
}

TEST(AnkleEq15, ProportionalWithCompliantSign) {
  const double k = 1e-4;
  for (double c : {-40.0, -5.0, 0.0, 3.0, 25.0}) EXPECT_DOUBLE_EQ(ankle_eq15_beta_rad(k, c), -k * c);
  EXPECT_DOUBLE_EQ(ankle_eq15_beta_rad(k, 40.0), 2.0 * ankle_eq15_beta_rad(k, 20.0));
  EXPECT_LT(ankle_eq15_beta_rad(k, 10.0), 0.0);  // right edge pressed -> yield: roll negative
}

TEST(AnkleEq15, EachFootUsesItsOwnCop) {
  SensorFrame fr;
  set_foot(fr, Side::left, 30.0, -10.0);
  set_foot(fr, Side::right, 40.0, 20.0);
  ASSERT_NEAR(lateral_cop_N(fr, Side::left), -10.0, 1e-12);
  ASSERT_NEAR(lateral_cop_N(fr, Side::right), 20.0, 1e-12);
  AnkleReflex ankle({AnkleVariant::eq15_proportional, AnkleSignal::foot, AnkleSign::fujitsu, 1e-3});
  const auto beta = ankle.step(fr, SupportState{}, 0.01);
  EXPECT_NEAR(beta[L], 1e-2, 1e-15);
  EXPECT_NEAR(beta[R], -2e-2, 1e-15);
}

TEST(AnkleEq15, SwingFootInTheAirGetsNothing) {
  SensorFrame fr;
  set_foot(fr, Side::right, 60.0, 15.0);  // left in the air: all zero
  AnkleReflex ankle({AnkleVariant::eq15_proportional, AnkleSignal::foot, AnkleSign::fujitsu, 1e-4});
  const auto beta = ankle.step(fr, SupportState{}, 0.01);
  EXPECT_EQ(beta[L], 0.0);
  EXPECT_NE(beta[R], 0.0);
}

TEST(AnkleEq16, DecaysAsOneOverTimeSinceLanding) {
  const double k = 1e-5, c = 20.0, t0 = 1.0;
  const double b1 = ankle_eq16_beta_rad(k, c, t0 + 0.1, t0, 0.01);
  const double b2 = ankle_eq16_beta_rad(k, c, t0 + 0.2, t0, 0.01);
  const double b4 = ankle_eq16_beta_rad(k, c, t0 + 0.4, t0, 0.01);
  EXPECT_NEAR(b1, -k * c / 0.1, 1e-12);
  EXPECT_NEAR(b2, b1 / 2.0, 1e-12);
  EXPECT_NEAR(b4, b1 / 4.0, 1e-12);
  for (double tau : {0.05, 0.3, 0.7}) EXPECT_NEAR(ankle_eq16_beta_rad(k, c, t0 + tau, t0, 0.01) * tau, -k * c, 1e-12);
}

TEST(AnkleEq16, SingularityGuardedByMinimumElapsed) {
  const double k = 1e-5, c = 20.0;
  EXPECT_DOUBLE_EQ(ankle_eq16_beta_rad(k, c, 2.0, 2.0, 0.01), -k * c / 0.01);   // at t = t0
  EXPECT_DOUBLE_EQ(ankle_eq16_beta_rad(k, c, 2.004, 2.0, 0.01), -k * c / 0.01); // inside one step
  EXPECT_TRUE(std::isfinite(ankle_eq16_beta_rad(k, c, 2.0, 2.0, 0.01)));
}

TEST(AnkleEq16, ZeroBeforeFirstLanding) {
  EXPECT_EQ(ankle_eq16_beta_rad(1e-5, 20.0, 3.0, kNever_s, 0.01), 0.0);
}

TEST(AnkleEq16, ReflexUsesEachFootsLandingTime) {
  SensorFrame fr;
  fr.t_s = 1.5;
  set_foot(fr, Side::left, 30.0, 10.0);
  set_foot(fr, Side::right, 30.0, 10.0);
  SupportState st;
  st.last_landing_t_s = {1.0, 1.4};
  AnkleReflex ankle({AnkleVariant::eq16_stance_decay, AnkleSignal::foot, AnkleSign::fujitsu, 1e-5});
  const auto beta = ankle.step(fr, st, 0.01);
  EXPECT_NEAR(beta[L], -1e-5 * 10.0 / 0.5, 1e-15);
  EXPECT_NEAR(beta[R], -1e-5 * 10.0 / 0.1, 1e-15);
}

TEST(AnkleEq17, IntegratesTheDerivative) {
  const double k = 4.5e-4 / 30.0, dt = 0.01;
  AnkleEq17Integrator integ(k);
  double prev_beta = 0.0, prev_c = 0.0;
  for (int n = 0; n < 300; ++n) {
    const double t = n * dt;
    const double c = 20.0 * std::sin(2.0 * kPi * t) + 5.0 * t;  // synthetic stance CoP
    const double beta = integ.step(c);
    EXPECT_NEAR(beta - prev_beta, -k * (c - prev_c), 1e-15);  // d(beta) = -k dc
    EXPECT_NEAR(beta, -k * c, 1e-12);                           // integral from c = 0
    prev_beta = beta;
    prev_c = c;
  }
}

TEST(AnkleEq17, RampGivesConstantRate) {
  const double k = 1e-3, dt = 0.01, rate_N_s = 50.0;
  AnkleEq17Integrator integ(k);
  integ.step(0.0);
  const double b1 = integ.step(rate_N_s * dt);
  const double b2 = integ.step(rate_N_s * 2 * dt);
  EXPECT_NEAR((b2 - b1) / dt, -k * rate_N_s, 1e-9);
}

TEST(AnkleEq17, ReturnsToZeroWhenFootLifts) {
  AnkleEq17Integrator integ(1e-3);
  for (double c : {0.0, 5.0, 18.0, 30.0, 12.0, 0.0}) integ.step(c);
  EXPECT_NEAR(integ.beta_rad(), 0.0, 1e-15);
  integ.step(7.0);
  integ.reset();
  EXPECT_EQ(integ.beta_rad(), 0.0);
  EXPECT_NEAR(integ.step(7.0), -7e-3, 1e-15);  // reference back at c = 0
}

// --- The readings of c (pure functions of the frame, and landing_hold's one held value).

TEST(AnkleSignal, FootGivesEachFootItsOwnCop) {
  SensorFrame fr;
  set_foot(fr, Side::left, 30.0, -10.0);
  set_foot(fr, Side::right, 40.0, 20.0);
  AnkleSignalReader r(AnkleSignal::foot);
  const auto c = r.read(fr, SupportState{});
  EXPECT_NEAR(c[L], -10.0, 1e-12);
  EXPECT_NEAR(c[R], 20.0, 1e-12);
  EXPECT_FALSE(r.shared());
}

TEST(AnkleSignal, StanceSumsBothSolesRightMinusLeftCorners) {
  SensorFrame fr;
  set_foot(fr, Side::left, 30.0, -10.0);
  set_foot(fr, Side::right, 40.0, 20.0);
  AnkleSignalReader r(AnkleSignal::stance);
  const auto c = r.read(fr, SupportState{});
  EXPECT_NEAR(c[L], 10.0, 1e-12);
  EXPECT_EQ(c[L], c[R]);
  EXPECT_TRUE(r.shared());
  // In single support it is the stance foot's own c.
  SensorFrame single;
  set_foot(single, Side::right, 60.0, 15.0);
  EXPECT_NEAR(r.read(single, SupportState{})[L], 15.0, 1e-12);
}

TEST(AnkleSignal, BodyIsRightSoleMinusLeftSole) {
  SensorFrame fr;
  set_foot(fr, Side::left, 30.0, -10.0);
  set_foot(fr, Side::right, 40.0, 20.0);
  AnkleSignalReader r(AnkleSignal::body);
  const auto c = r.read(fr, SupportState{});
  EXPECT_NEAR(c[L], 10.0, 1e-12);  // 40 - 30 N
  EXPECT_EQ(c[L], c[R]);
  SensorFrame on_left;
  set_foot(on_left, Side::left, 70.0, 5.0);
  EXPECT_NEAR(r.read(on_left, SupportState{})[R], -70.0, 1e-12);
}

TEST(AnkleSignal, LandingHoldKeepsTheLandingValueThroughStance) {
  AnkleSignalReader r(AnkleSignal::landing_hold);
  SensorFrame fr;
  SupportState st;
  set_foot(fr, Side::right, 30.0, 12.0);
  st.loaded = {false, true};
  st.events.landed = {false, true};
  EXPECT_NEAR(r.read(fr, st)[R], 12.0, 1e-12);  // sampled at the landing
  set_foot(fr, Side::right, 60.0, -25.0);
  st.events.landed = {false, false};
  EXPECT_NEAR(r.read(fr, st)[R], 12.0, 1e-12);  // held through the stance
  EXPECT_EQ(r.read(fr, st)[L], 0.0);            // the left foot never landed
  st.loaded = {false, false};
  EXPECT_EQ(r.read(fr, st)[R], 0.0);            // lifted: back to 0
}

TEST(AnkleSign, WebotsIsTheOppositeOfFujitsu) {
  SensorFrame fr;
  set_foot(fr, Side::left, 30.0, -10.0);
  set_foot(fr, Side::right, 40.0, 20.0);
  for (AnkleVariant v : {AnkleVariant::eq15_proportional, AnkleVariant::eq17_derivative})
    for (AnkleSignal c : {AnkleSignal::foot, AnkleSignal::stance, AnkleSignal::body}) {
      AnkleReflex fujitsu({v, c, AnkleSign::fujitsu, 1e-3}), webots({v, c, AnkleSign::webots, 1e-3});
      const auto a = fujitsu.step(fr, SupportState{}, 0.01), b = webots.step(fr, SupportState{}, 0.01);
      EXPECT_EQ(a[L], -b[L]);
      EXPECT_EQ(a[R], -b[R]);
    }
  // webots: beta = +k c in model coordinates, so the loaded right foot (c > 0 for the body)
  // rolls the body back towards the midline.
  AnkleReflex body({AnkleVariant::eq15_proportional, AnkleSignal::body, AnkleSign::webots, 1e-4});
  EXPECT_NEAR(body.step(fr, SupportState{}, 0.01)[R], 1e-4 * 10.0, 1e-18);
}

TEST(AnkleEq16, SharedReadingDecaysFromTheLatestLanding) {
  SensorFrame fr;
  fr.t_s = 1.5;
  set_foot(fr, Side::left, 30.0, 0.0);
  set_foot(fr, Side::right, 40.0, 0.0);
  SupportState st;
  st.last_landing_t_s = {1.0, 1.4};
  AnkleReflex ankle({AnkleVariant::eq16_stance_decay, AnkleSignal::body, AnkleSign::webots, 1e-5});
  const auto beta = ankle.step(fr, st, 0.01);
  EXPECT_NEAR(beta[L], 1e-5 * 10.0 / 0.1, 1e-15);
  EXPECT_EQ(beta[L], beta[R]);
}

TEST(AnkleVariantNames, RoundTrip) {
  for (AnkleVariant v : {AnkleVariant::eq15_proportional, AnkleVariant::eq16_stance_decay,
                         AnkleVariant::eq17_derivative})
    EXPECT_EQ(parse_ankle_variant(to_string(v)), v);
  EXPECT_THROW(parse_ankle_variant("eq18"), std::invalid_argument);
}

}  // namespace
}  // namespace walker
