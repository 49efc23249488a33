#include "core/sagittal_reflex.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace walker {
namespace {

// Feet at x_left / x_right with the given total forces spread evenly; CoM at com_x.
SensorFrame frame(double com_x, double x_left, double f_left, double x_right, double f_right) {
  SensorFrame f;
  f.com_m = {com_x, 0.0, 0.25};
  f.foot_position_m[0] = {x_left, 0.039, 0.04};
  f.foot_position_m[1] = {x_right, -0.039, 0.04};
  for (int k = 0; k < 4; ++k) {
    f.sole_force_N[kLeftFootFirstSensor + k] = f_left / 4.0;
    f.sole_force_N[kRightFootFirstSensor + k] = f_right / 4.0;
  }
  return f;
}

TEST(SagittalSupportPoint, LoadWeightedAnkleMean) {
  EXPECT_NEAR(*sagittal_support_point_x_m(frame(0, 0.0, 30.0, 0.1, 10.0)), 0.025, 1e-15);
  EXPECT_NEAR(*sagittal_support_point_x_m(frame(0, 0.0, 0.0, 0.1, 10.0)), 0.1, 1e-15);
  EXPECT_FALSE(sagittal_support_point_x_m(frame(0, 0.0, 0.0, 0.1, 0.0)).has_value());
}

TEST(SagittalCom, CoMAheadGivesToesDownProportionally) {
  const double k = 1.0 / 3.0;
  SagittalReflex r(SagittalSignal::com_over_support_m, k);
  EXPECT_NEAR(r.step(frame(0.03, 0.0, 68.0, 0.05, 0.0)), k * 0.03, 1e-15);  // ahead of left ankle
  EXPECT_NEAR(r.step(frame(0.01, 0.0, 68.0, 0.05, 0.0)), k * 0.01, 1e-15);
  EXPECT_NEAR(r.step(frame(-0.02, 0.0, 68.0, 0.05, 0.0)), -k * 0.02, 1e-15);  // behind: toes up
}

TEST(SagittalCom, IntegratesTheDerivative) {
  const double k = 0.4;
  SagittalReflex r(SagittalSignal::com_over_support_m, k);
  double prev_beta = 0.0, prev_c = 0.0;
  for (int n = 0; n < 100; ++n) {
    const double c = 0.03 * std::sin(0.1 * n);
    const double beta = r.step(frame(c, 0.0, 68.0, 0.1, 0.0));
    EXPECT_NEAR(beta - prev_beta, k * (c - prev_c), 1e-15);
    prev_beta = beta;
    prev_c = c;
  }
}

TEST(SagittalCom, ContinuousThroughLoadTransfer) {
  // CoM fixed between the feet while the load moves from the rear (left) to the front (right)
  // foot over 20 steps: the support point slides, beta changes in small steps only.
  const double k = 1.0 / 3.0, step_len = 0.06, com_x = 0.03;
  SagittalReflex r(SagittalSignal::com_over_support_m, k);
  double beta_prev = r.step(frame(com_x, 0.0, 68.0, step_len, 0.0));
  for (int n = 1; n <= 20; ++n) {
    const double w = n / 20.0;
    const double beta = r.step(frame(com_x, 0.0, 68.0 * (1 - w), step_len, 68.0 * w));
    EXPECT_LE(std::abs(beta - beta_prev), k * step_len / 20.0 + 1e-15);
    beta_prev = beta;
  }
  EXPECT_NEAR(beta_prev, k * (com_x - step_len), 1e-15);
}

TEST(SagittalCom, HoldsInFlightAndCatchesUpOnLanding) {
  const double k = 0.5;
  SagittalReflex r(SagittalSignal::com_over_support_m, k);
  r.step(frame(0.02, 0.0, 68.0, 0.1, 0.0));
  EXPECT_NEAR(r.step(frame(0.04, 0.0, 0.0, 0.1, 0.0)), k * 0.02, 1e-15);  // no load: hold
  EXPECT_NEAR(r.step(frame(0.05, 0.0, 68.0, 0.1, 0.0)), k * 0.05, 1e-15);
}

TEST(SagittalCop, ToesPressedGivesToesUp) {
  const double k = 2e-4;
  SagittalReflex r(SagittalSignal::sagittal_cop_N, k);
  SensorFrame f;
  f.sole_force_N = {20, 20, 10, 10, 15, 15, 5, 5};  // both feet toe-heavy
  const double c = sagittal_cop_N(f, Side::left) + sagittal_cop_N(f, Side::right);
  ASSERT_DOUBLE_EQ(c, 40.0);
  EXPECT_NEAR(r.step(f), -k * 40.0, 1e-15);
  EXPECT_EQ(sagittal_signal(SagittalSignal::sagittal_cop_N, SensorFrame{}).value(), 0.0);
}

TEST(SagittalSignalNames, RoundTrip) {
  for (SagittalSignal s : {SagittalSignal::com_over_support_m, SagittalSignal::sagittal_cop_N})
    EXPECT_EQ(parse_sagittal_signal(to_string(s)), s);
  EXPECT_THROW(parse_sagittal_signal("zmp"), std::invalid_argument);
}

}  // namespace
}  // namespace walker
