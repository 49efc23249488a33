#include "core/cpg_network.hpp"

#include <cmath>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

namespace walker {
namespace {

constexpr double kTwoPi = 2.0 * M_PI;
constexpr double kPeriod = 2.5;
constexpr double kDt = 0.002;

// A made-up gait with a distinct offset, shift and harmonic content per DOF, so
// the tests do not depend on the CSV. r_hip2 is nearly sinusoidal (one upward
// offset crossing per stride) for period measurements.
std::shared_ptr<const LearnedGait> synthetic_gait() {
  auto g = std::make_shared<LearnedGait>();
  g->period_s = kPeriod;
  g->oscillators_per_dof = 3;
  const double w = kTwoPi / kPeriod;
  for (int k = 0; k < kDofCount; ++k) {
    DofGait& d = g->dofs[k];
    d.offset_rad = 0.05 * k - 0.3;
    const double h = k == index(Dof::r_hip2) ? 0.02 : 0.1;
    d.oscillators = {{w, 0.2 + 0.01 * k, std::fmod(0.7 * k, kTwoPi)},
                     {2.0 * w, h, std::fmod(1.0 + 0.3 * k, kTwoPi)},
                     {3.0 * w, h / 2, 2.0}};
  }
  return g;
}

CpgSettings no_ramp() {
  CpgSettings s;
  s.ramp_s = 0.0;
  return s;
}

double wrap(double a) {
  a = std::fmod(a, kTwoPi);
  return a < 0.0 ? a + kTwoPi : a;
}

// Signed smallest angle from b to a.
double angle_diff(double a, double b) { return std::remainder(a - b, kTwoPi); }

void run(CpgNetwork& net, double seconds) {
  const long steps = std::lround(seconds / kDt);
  for (long k = 0; k < steps; ++k) net.step(kDt);
}

// Times (s) of the next `count` upward crossings of DOF d's offset.
std::vector<double> upward_crossings(CpgNetwork& net, Dof d, int count) {
  const double level = net.gait().dofs[index(d)].offset_rad;
  std::vector<double> out;
  double prev = net.targets()[index(d)];
  while (static_cast<int>(out.size()) < count) {
    const double t0 = net.time_s();
    const double now = net.step(kDt)[index(d)];
    if (prev < level && now >= level) out.push_back(t0 + (level - prev) / (now - prev) * kDt);
    prev = now;
  }
  return out;
}

TEST(CpgNetwork, StartsAtTheOffsetPoseAndRampsWithoutAJerk) {
  const auto gait = synthetic_gait();
  CpgNetwork net(gait);  // default ramp 2 s
  ASSERT_DOUBLE_EQ(net.settings().ramp_s, 2.0);
  for (int k = 0; k < kDofCount; ++k) EXPECT_DOUBLE_EQ(net.targets()[k], gait->dofs[k].offset_rad);

  DofArray prev = net.targets();
  double first_step_change = 0.0;
  for (int n = 0; net.time_s() < 2.0 - 1e-9; ++n) {
    const DofArray& now = net.step(kDt);
    const double s = net.ramp_factor();
    for (int k = 0; k < kDofCount; ++k) {
      double amp = 0.0;
      for (const OscillatorGait& o : gait->dofs[k].oscillators) amp += std::abs(o.amplitude_rad);
      ASSERT_LE(std::abs(now[k] - gait->dofs[k].offset_rad), s * amp + 1e-12);
      if (n == 0) first_step_change = std::max(first_step_change, std::abs(now[k] - prev[k]));
    }
    prev = now;
  }
  EXPECT_LT(first_step_change, 1e-5);  // smoothstep: zero slope at t = 0
  EXPECT_DOUBLE_EQ(net.ramp_factor(), 1.0);
  // After the ramp: the learned steady state.
  run(net, 1.0);
  for (int k = 0; k < kDofCount; ++k)
    EXPECT_NEAR(net.targets()[k], gait->dofs[k].angle_at_phase_rad(net.clock_phase_rad()), 1e-6);
}

TEST(CpgNetwork, PhaseRelationsComeBackAfterAPerturbation) {
  const auto gait = synthetic_gait();
  CpgNetwork net(gait, no_ramp());
  run(net, 3.0);
  CpgNetwork reference = net;  // value type: an unperturbed twin
  net.perturb_phase(Dof::r_hip1, 1.5);
  net.perturb_phase(Dof::l_knee, -2.0);
  net.perturb_phase(Dof::torso, 2.8);
  net.perturb_radius(Dof::l_ankle2, 0.4);
  net.step(kDt);
  reference.step(kDt);
  double disturbed = 0.0;
  for (int k = 0; k < kDofCount; ++k) disturbed = std::max(disturbed, std::abs(net.targets()[k] - reference.targets()[k]));
  ASSERT_GT(disturbed, 0.1);

  run(net, 15.0);
  run(reference, 15.0);
  for (int k = 0; k < kDofCount; ++k) {
    const Dof d = static_cast<Dof>(k);
    const double learned_shift = gait->dofs[k].oscillators[0].phase_rad;
    EXPECT_NEAR(angle_diff(net.phase_rad(d) - net.clock_phase_rad(), learned_shift), 0.0, 1e-4) << kDofThesisNames[k];
    EXPECT_NEAR(net.targets()[k], reference.targets()[k], 1e-4) << kDofThesisNames[k];
  }
}

TEST(CpgNetwork, FrequencyChangeGivesTheNewPeriodWithinAFewCycles) {
  for (double m : {1.1, 1.3, 1.5, 0.8}) {
    CpgNetwork net(synthetic_gait(), no_ramp());
    run(net, 5.0);
    // Largest step-to-step change before the switch, for the no-jump check.
    double max_change = 0.0;
    DofArray prev = net.targets();
    for (int n = 0; n < 2000; ++n) {
      const DofArray& now = net.step(kDt);
      for (int k = 0; k < kDofCount; ++k) max_change = std::max(max_change, std::abs(now[k] - prev[k]));
      prev = now;
    }
    net.set_frequency_multiplier(m);
    const DofArray& after = net.step(kDt);
    for (int k = 0; k < kDofCount; ++k) EXPECT_LE(std::abs(after[k] - prev[k]), m * max_change * 1.05);

    upward_crossings(net, Dof::r_hip2, 2);  // settle: at most a couple of cycles
    const std::vector<double> c = upward_crossings(net, Dof::r_hip2, 4);
    for (int j = 0; j + 1 < 4; ++j) EXPECT_NEAR((c[j + 1] - c[j]) / (kPeriod / m), 1.0, 0.002) << "m = " << m;
  }
}

TEST(CpgNetwork, NegativeFrequencyPlaysTheTrajectoryTimeReversed) {
  CpgNetwork forward(synthetic_gait(), no_ramp());
  run(forward, 4.0);
  // Record one period forwards, then turn the copy around at the end of it.
  const long steps = std::lround(kPeriod / kDt);
  std::vector<DofArray> history;
  history.push_back(forward.targets());
  for (long k = 0; k < steps; ++k) history.push_back(forward.step(kDt));
  CpgNetwork backward = forward;
  backward.set_frequency_multiplier(-1.0);
  double worst = 0.0;
  for (long k = 1; k <= steps; ++k) {
    const DofArray& now = backward.step(kDt);
    for (int j = 0; j < kDofCount; ++j)
      worst = std::max(worst, std::abs(now[j] - history[static_cast<std::size_t>(steps - k)][j]));
  }
  EXPECT_LT(worst, 1e-9);
  // The clock runs backwards.
  CpgNetwork probe = backward;
  const double before = probe.clock_phase_rad();
  probe.step(kDt);
  EXPECT_NEAR(angle_diff(probe.clock_phase_rad(), before), -kDt * kTwoPi / kPeriod, 1e-12);
}

TEST(CpgNetwork, AmplitudeMultiplierScalesTheOscillationAboutTheOffset) {
  const auto gait = synthetic_gait();
  CpgNetwork net(gait, no_ramp());
  run(net, 1.0);
  const DofArray before = net.targets();
  net.set_amplitude_multiplier(0.75);
  const DofArray& first = net.step(kDt);
  for (int k = 0; k < kDofCount; ++k) EXPECT_LT(std::abs(first[k] - before[k]), 0.01);  // no jump
  run(net, 3.0);
  for (int k = 0; k < kDofCount; ++k) {
    const double offset = gait->dofs[k].offset_rad;
    const double steady = gait->dofs[k].angle_at_phase_rad(net.clock_phase_rad());
    EXPECT_NEAR(net.targets()[k] - offset, 0.75 * (steady - offset), 1e-6) << kDofThesisNames[k];
    EXPECT_NEAR(net.radius(static_cast<Dof>(k)), 0.75, 1e-9);
  }
  EXPECT_THROW(net.set_amplitude_multiplier(-0.1), std::invalid_argument);
}

TEST(CpgNetwork, Hip2InputChangesOnlyTheHipRollRadius) {
  CpgNetwork net(synthetic_gait(), no_ramp());
  const double g = 0.5;
  net.set_hip2_radius_input(g, 0.0);  // right only
  run(net, 3.0);
  // Equilibrium of eq. 23: r^3 - r - G = 0 (mu = 1).
  const double r = net.radius(Dof::r_hip2);
  EXPECT_NEAR(r * r * r - r - g, 0.0, 1e-9);
  EXPECT_GT(r, 1.15);
  for (int k = 0; k < kDofCount; ++k) {
    if (k != index(Dof::r_hip2)) {
      EXPECT_NEAR(net.radius(static_cast<Dof>(k)), 1.0, 1e-12) << kDofThesisNames[k];
    }
  }
  // A negative G shrinks the cycle; both legs at once.
  net.set_hip2_radius_input(-0.2);
  run(net, 3.0);
  for (Dof d : {Dof::r_hip2, Dof::l_hip2}) {
    const double rr = net.radius(d);
    EXPECT_NEAR(rr * rr * rr - rr + 0.2, 0.0, 1e-9);
    EXPECT_LT(rr, 0.9);
  }
  // Far below the fold the cycle collapses to the floor, then regrows when G is removed.
  net.set_hip2_radius_input(-5.0);
  run(net, 1.0);
  EXPECT_DOUBLE_EQ(net.radius(Dof::l_hip2), net.settings().min_radius);
  net.set_hip2_radius_input(0.0);
  run(net, 3.0);
  EXPECT_NEAR(net.radius(Dof::l_hip2), 1.0, 1e-6);
}

TEST(CpgNetwork, CopiesAreIndependentAndRunsAreBitIdentical) {
  CpgNetwork a(synthetic_gait());
  run(a, 1.3);
  CpgNetwork b = a;
  a.set_frequency_multiplier(1.2);
  b.set_frequency_multiplier(1.2);
  for (int n = 0; n < 5000; ++n) {
    const DofArray ta = a.step(kDt);
    const DofArray tb = b.step(kDt);
    for (int k = 0; k < kDofCount; ++k) ASSERT_EQ(ta[k], tb[k]);
  }
  CpgNetwork c = a;
  c.step(kDt);
  EXPECT_NE(c.time_s(), a.time_s());
}

TEST(CpgNetwork, PhasesAreNormalizedAndFollowTheLearnedShifts) {
  const auto gait = synthetic_gait();
  CpgNetwork net(gait, no_ramp());
  for (int n = 0; n < 4000; ++n) {
    net.step(kDt);
    for (int k = 0; k < kDofCount; ++k) {
      const double p = net.phase_rad(static_cast<Dof>(k));
      ASSERT_GE(p, 0.0);
      ASSERT_LT(p, kTwoPi);
    }
    ASSERT_EQ(net.left_hip1_phase_rad(), net.phase_rad(Dof::l_hip1));
  }
  const double expect = wrap(net.clock_phase_rad() + gait->dofs[index(Dof::l_hip1)].oscillators[0].phase_rad);
  EXPECT_NEAR(angle_diff(net.left_hip1_phase_rad(), expect), 0.0, 1e-9);
}

TEST(CpgNetwork, RejectsUnusableGaits) {
  EXPECT_THROW(CpgNetwork(nullptr), std::invalid_argument);
  auto empty = std::make_shared<LearnedGait>(*synthetic_gait());
  empty->dofs[3].oscillators.clear();
  EXPECT_THROW(CpgNetwork(std::shared_ptr<const LearnedGait>(empty)), std::invalid_argument);
  auto bad_period = std::make_shared<LearnedGait>(*synthetic_gait());
  bad_period->period_s = 0.0;
  EXPECT_THROW(CpgNetwork(std::shared_ptr<const LearnedGait>(bad_period)), std::invalid_argument);
}

}  // namespace
}  // namespace walker
