// alpha(t) from the CPG, from the walk file, or from the file's start then the CPG: the CPG
// reading is the CpgNetwork bit for bit; file playback is the file on its time-scaled clock,
// its learned window looped; the teacher start hands over to the CPG locked in phase. A made-up
// gait and trajectory keep the tests independent of the CSV.
#include "core/alpha_source.hpp"

#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "core/math_constants.hpp"

namespace walker {
namespace {

constexpr double kPeriod = 2.0;
constexpr double kBegin = 3.0;  // the learned window: two strides
constexpr double kEnd = 7.0;
constexpr double kDt = 0.01;

// The "file" the gait was learned from, exactly: before kBegin a start that grows in,
// from kBegin the locked gait (so the loop and the CPG agree with the file there).
std::shared_ptr<const LearnedGait> gait() {
  auto g = std::make_shared<LearnedGait>();
  g->period_s = kPeriod;
  g->oscillators_per_dof = 2;
  const double w = kTwoPi / kPeriod;
  for (int k = 0; k < kDofCount; ++k) {
    g->dofs[k].offset_rad = 0.02 * k - 0.1;
    g->dofs[k].oscillators = {{w, 0.2 + 0.01 * k, std::fmod(0.5 * k, kTwoPi)}, {2 * w, 0.03, 1.0}};
  }
  g->provenance.t_begin_s = kBegin;
  g->provenance.t_end_s = kEnd;
  return g;
}

double file_angle(const LearnedGait& g, int k, double t) {
  const double psi = kTwoPi * (t - kBegin) / kPeriod;
  const double locked = g.dofs[k].angle_at_phase_rad(std::fmod(psi + 100 * kTwoPi, kTwoPi));
  const double grow = t >= kBegin ? 1.0 : t / kBegin;
  return g.dofs[k].offset_rad + grow * (locked - g.dofs[k].offset_rad);
}

std::shared_ptr<const Trajectory> walk(const LearnedGait& g) {
  auto tr = std::make_shared<Trajectory>();
  for (int i = 0; i <= 1000; ++i) {
    const double t = 0.01 * i;
    tr->t_s.push_back(t);
    DofArray a{};
    for (int k = 0; k < kDofCount; ++k) a[k] = file_angle(g, k, t);
    tr->angle_rad.push_back(a);
  }
  return tr;
}

AlphaSettings settings(AlphaKind kind) {
  AlphaSettings s;
  s.kind = kind;
  return s;
}

TEST(AlphaSource, CpgReadingIsTheCpgNetworkBitForBit) {
  const auto g = gait();
  AlphaSettings s = settings(AlphaKind::cpg);
  s.cpg.start_phase_rad = 1.3;
  AlphaSource a(g, nullptr, s);
  CpgNetwork n(g, s.cpg);
  a.set_frequency_multiplier(1.2);
  n.set_frequency_multiplier(1.2);
  for (int i = 0; i < 500; ++i) {
    if (i == 200) {
      a.set_hip2_radius_input(0.3, -0.1);
      n.set_hip2_radius_input(0.3, -0.1);
    }
    const DofArray x = a.step(kDt), y = n.step(kDt);
    for (int k = 0; k < kDofCount; ++k) ASSERT_EQ(x[k], y[k]) << i << " " << k;
    ASSERT_EQ(a.left_hip1_phase_rad(), n.left_hip1_phase_rad());
  }
}

TEST(AlphaSource, FilePlaysTheFileOnItsScaledClockThenLoopsTheWindow) {
  const auto g = gait();
  const auto w = walk(*g);
  AlphaSource a(g, w, settings(AlphaKind::file));
  a.set_frequency_multiplier(1.25);
  for (int k = 0; k < kDofCount; ++k) EXPECT_NEAR(a.targets()[k], w->angle_rad[0][k], 1e-15);
  for (int i = 1; i <= 1600; ++i) {  // 16 s of trial time = 20 s of file time: 4+ loops
    a.step(kDt);
    const double tau = 1.25 * kDt * i;
    const double expect_tau = tau < kBegin ? tau : kBegin + std::fmod(tau - kBegin, kEnd - kBegin);
    // Times are compared on the loop (a wrap may fall either side of a rounding).
    ASSERT_NEAR(std::remainder(a.file_time_s() - expect_tau, kEnd - kBegin), 0.0, 1e-9) << i;
    for (int k = 0; k < kDofCount; ++k) ASSERT_NEAR(a.targets()[k], w->angles_at(a.file_time_s())[k], 1e-12) << i;
  }
  EXPECT_TRUE(a.playing_file());
}

TEST(AlphaSource, FileBackwardsPlaysTheStartForwardsAndTheLoopBackwards) {
  const auto g = gait();
  AlphaSource a(g, walk(*g), settings(AlphaKind::file));
  a.set_frequency_multiplier(-1.0);
  for (int i = 0; i < 250; ++i) a.step(kDt);  // 2.5 s: still in the start
  EXPECT_NEAR(a.file_time_s(), 2.5, 1e-9);
  for (int i = 0; i < 100; ++i) a.step(kDt);  // 3.5 s: 0.5 s into the loop, backwards
  EXPECT_NEAR(a.file_time_s(), kEnd - 0.5, kDt + 1e-9);  // the hand-over falls on a step
}

TEST(AlphaSource, FileAmplitudeAndHipInputFollowTheCpgsRadialLaw) {
  const auto g = gait();
  AlphaSource a(g, walk(*g), settings(AlphaKind::file));
  a.set_amplitude_multiplier(0.5);
  CpgSettings c;
  c.ramp_s = 0.0;
  CpgNetwork n(g, c);  // the same law, same start radius 1
  n.set_amplitude_multiplier(0.5);
  for (int i = 0; i < 400; ++i) {
    a.step(kDt);
    n.step(kDt);
  }
  for (Dof d : {Dof::l_knee, Dof::r_hip2}) EXPECT_NEAR(n.radius(d), 0.5, 1e-6);
  // alpha = o + r (F - o): at the converged radius the oscillation is halved.
  const int k = index(Dof::l_knee);
  const double o = g->dofs[k].offset_rad;
  EXPECT_NEAR(a.targets()[k] - o, 0.5 * (walk(*g)->angles_at(a.file_time_s())[k] - o), 1e-6);
  // G > 0 grows the hip roll radius past a (r^3 - mu r = G), and only the hip roll.
  a.set_hip2_radius_input(0.2);
  n.set_hip2_radius_input(0.2);
  for (int i = 0; i < 400; ++i) {
    a.step(kDt);
    n.step(kDt);
  }
  const int h = index(Dof::r_hip2);
  const double oh = g->dofs[h].offset_rad;
  const double fh = walk(*g)->angles_at(a.file_time_s())[h] - oh;
  EXPECT_NEAR((a.targets()[h] - oh) / fh, n.radius(Dof::r_hip2), 1e-6);
  EXPECT_GT(n.radius(Dof::r_hip2), 0.6);
}

TEST(AlphaSource, TeacherStartHandsOverToTheCpgInPhase) {
  const auto g = gait();
  const auto w = walk(*g);
  AlphaSource a(g, w, settings(AlphaKind::teacher));
  a.set_frequency_multiplier(1.0);
  for (int i = 0; i < 299; ++i) a.step(kDt);
  EXPECT_TRUE(a.playing_file());
  a.step(kDt);
  a.step(kDt);  // past t_begin = 3 s: the CPG plays
  EXPECT_FALSE(a.playing_file());
  // The file equals the locked gait from t_begin on, so a CPG locked in phase at the hand-over
  // goes on playing the file: continuous, and in phase a stride later.
  for (int i = 301; i < 600; ++i) {
    for (int k = 0; k < kDofCount; ++k) ASSERT_NEAR(a.targets()[k], file_angle(*g, k, kDt * i), 1e-6) << i << " " << k;
    a.step(kDt);
  }
}

TEST(AlphaSource, FileReadingsNeedTheWalkFile) {
  EXPECT_THROW(AlphaSource(gait(), nullptr, settings(AlphaKind::file)), std::invalid_argument);
  EXPECT_THROW(AlphaSource(gait(), nullptr, settings(AlphaKind::teacher)), std::invalid_argument);
  auto g = std::make_shared<LearnedGait>(*gait());
  g->provenance.t_end_s = 50.0;  // beyond the file
  EXPECT_THROW(AlphaSource(g, walk(*g), settings(AlphaKind::file)), std::invalid_argument);
}

TEST(AlphaSource, FileLeftHip1PhaseIsTheClockReadAsTheCpgs) {
  const auto g = gait();
  AlphaSource a(g, walk(*g), settings(AlphaKind::file));
  for (int i = 0; i < 300; ++i) a.step(kDt);  // tau = t_begin: clock phase 0
  EXPECT_NEAR(std::remainder(a.left_hip1_phase_rad() - g->dofs[index(Dof::l_hip1)].oscillators[0].phase_rad, kTwoPi),
              0.0, 1e-9);
}

}  // namespace
}  // namespace walker
