#include "core/hopf_oscillator.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace walker {
namespace {

// Mean frequency over [t_avg_s, t_end_s] of an oscillator driven by `input`.
double mean_learned_omega(AdaptiveHopfOscillator& osc, const TimeSignal& input, double t_end_s, double t_avg_s) {
  const double dt = 0.002;
  double sum = 0.0;
  long count = 0;
  const long steps = std::lround(t_end_s / dt);
  for (long k = 0; k < steps; ++k) {
    const double t = k * dt;
    osc.step(t, dt, input);
    if (t >= t_avg_s) {
      sum += osc.omega_rad_s();
      ++count;
    }
  }
  return sum / count;
}

TEST(HopfOscillator, LocksOntoSinusoidFrequencyWithinOnePercent) {
  // Righetti's constants, a stride-like teaching frequency, start 30 % too slow.
  const double omega_true = 2.5;
  const TimeSignal input = [&](double t) { return std::cos(omega_true * t); };
  AdaptiveHopfOscillator osc(HopfParams{}, 0.7 * omega_true);
  const double learned = mean_learned_omega(osc, input, 200.0, 180.0);
  EXPECT_NEAR(learned / omega_true, 1.0, 0.01);
}

TEST(HopfOscillator, LocksFromAboveToo) {
  const double omega_true = 6.0;
  const TimeSignal input = [&](double t) { return 0.8 * std::sin(omega_true * t + 0.3); };
  AdaptiveHopfOscillator osc(HopfParams{}, 1.25 * omega_true);
  const double learned = mean_learned_omega(osc, input, 200.0, 180.0);
  EXPECT_NEAR(learned / omega_true, 1.0, 0.01);
}

TEST(HopfOscillator, KeepsLearnedFrequencyWhenInputStops) {
  // The frequency is stored in omega, not in the input: remove the input, it stays.
  const double omega_true = 3.0;
  AdaptiveHopfOscillator osc(HopfParams{}, 2.4);
  mean_learned_omega(osc, [&](double t) { return std::cos(omega_true * t); }, 200.0, 190.0);
  const double before = osc.omega_rad_s();
  const TimeSignal none = [](double) { return 0.0; };
  for (int k = 0; k < 5000; ++k) osc.step(200.0 + k * 0.002, 0.002, none);
  EXPECT_DOUBLE_EQ(osc.omega_rad_s(), before);
  EXPECT_NEAR(osc.radius(), 1.0, 1e-6);  // back on the sqrt(mu) circle
}

TEST(HopfOscillator, UnforcedConvergesToLimitCycleRadius) {
  HopfParams p;
  p.mu = 2.25;  // radius 1.5
  for (double x0 : {0.05, 1.0, 4.0}) {
    AdaptiveHopfOscillator osc(p, 2.0, x0, 0.0);
    const TimeSignal none = [](double) { return 0.0; };
    for (int k = 0; k < 5000; ++k) osc.step(k * 0.002, 0.002, none);
    EXPECT_NEAR(osc.radius(), 1.5, 1e-6) << "x0 = " << x0;
    EXPECT_DOUBLE_EQ(osc.omega_rad_s(), 2.0);  // no input, no learning
  }
}

TEST(HopfOscillator, PhaseIsInZeroTwoPiAndMatchesCosine) {
  AdaptiveHopfOscillator osc(HopfParams{}, 2.0, 1.0, 0.0);
  const TimeSignal none = [](double) { return 0.0; };
  for (int k = 0; k < 3000; ++k) {
    osc.step(k * 0.001, 0.001, none);
    const double th = osc.phase_rad();
    ASSERT_GE(th, 0.0);
    ASSERT_LT(th, 2.0 * M_PI);
    ASSERT_NEAR(osc.radius() * std::cos(th), osc.state().x, 1e-12);
  }
  // Free rotation: theta = omega t from x = 1, y = 0 (RK4 at 1 ms).
  EXPECT_NEAR(osc.phase_rad(), std::fmod(2.0 * 3.0, 2.0 * M_PI), 1e-6);
}

TEST(HopfOscillator, SameInputsGiveBitIdenticalStates) {
  const TimeSignal input = [](double t) { return std::cos(2.5 * t) + 0.3 * std::cos(5.0 * t); };
  AdaptiveHopfOscillator a(HopfParams{}, 2.0), b(HopfParams{}, 2.0);
  for (int k = 0; k < 10000; ++k) {
    a.step(k * 0.002, 0.002, input);
    b.step(k * 0.002, 0.002, input);
  }
  EXPECT_EQ(a.state().x, b.state().x);
  EXPECT_EQ(a.state().y, b.state().y);
  EXPECT_EQ(a.omega_rad_s(), b.omega_rad_s());
}

}  // namespace
}  // namespace walker
