#include "core/gait_learning.hpp"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "core/walk_csv.hpp"

namespace walker {
namespace {

namespace fs = std::filesystem;
constexpr double kTwoPi = 2.0 * M_PI;

// A synthetic walk: 2 start-up strides with growing amplitude, 5 steady strides of
// 2.4 s, one short stride (a glitch), 2 more steady strides, then rest. Every DOF
// column is present; the right hip roll delimits strides. (The first stride rises
// from the rest value, which is the mid-value itself, so it has no crossing.)
std::string synthetic_walk_csv() {
  const std::string path =
      (fs::temp_directory_path() / ("walker_synthetic_walk_" + std::to_string(::getpid()) + ".csv")).string();
  std::ofstream out(path);
  out << "t_s";
  for (int k = 0; k < kDofCount; ++k) out << "," << kDofMotorNames[k];
  out << "\n";
  // Stride boundaries and per-stride amplitudes.
  const double durations[] = {2.4, 2.4, 2.4, 2.4, 2.4, 2.4, 2.4, 2.1, 2.4, 2.4};
  const double amps[] = {0.3, 0.7, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0};
  double start = 1.0;  // rest before
  std::vector<double> starts;
  for (double d : durations) {
    starts.push_back(start);
    start += d;
  }
  const double end = start;
  for (int row = 0;; ++row) {
    const double t = 0.01 * row;
    if (t > end + 1.0) break;
    double phase = 0.0, amp = 0.0;
    for (std::size_t j = 0; j < starts.size(); ++j)
      if (t >= starts[j] && t < starts[j] + durations[j]) {
        phase = kTwoPi * (t - starts[j]) / durations[j];
        amp = amps[j];
      }
    out << t;
    // The right hip roll (k = 1) is a pure sine that rises through its mid-value
    // exactly at each stride start; the others have their own shift and a harmonic.
    for (int k = 0; k < kDofCount; ++k)
      out << "," << 0.1 * k + amp * 0.2 * std::sin(phase + 0.5 * (k - 1)) + (k == 1 ? 0.0 : amp * 0.05 * std::sin(2 * phase));
    out << "\n";
  }
  return path;
}

TEST(SteadyWalk, FindsTheLongestRunOfAgreeingStridesInASyntheticWalk) {
  const std::string path = synthetic_walk_csv();
  const WalkCsv csv = WalkCsv::read(path);
  const SteadyWalk w = detect_steady_walk(csv);
  fs::remove(path);
  // Strides 3..7 (5 of them, starting at 1 + 2 * 2.4 = 5.8 s): not the ramp-up,
  // not across the short stride.
  ASSERT_EQ(w.strides(), 5);
  EXPECT_NEAR(w.t_begin_s, 1.0 + 2 * 2.4, 0.02);
  EXPECT_NEAR(w.t_end_s, 1.0 + 7 * 2.4, 0.02);
  EXPECT_NEAR(w.period_s, 2.4, 0.005);
  EXPECT_GE(csv.t_s()[w.first_row], w.t_begin_s);
  EXPECT_LT(csv.t_s()[w.first_row - 1], w.t_begin_s);
  EXPECT_LE(csv.t_s()[w.last_row], w.t_end_s);
  EXPECT_GT(csv.t_s()[w.last_row + 1], w.t_end_s);
}

TEST(SteadyWalk, FailsClearlyWithoutStrides) {
  const std::string path =
      (fs::temp_directory_path() / ("walker_flat_walk_" + std::to_string(::getpid()) + ".csv")).string();
  {
    std::ofstream out(path);
    out << "t_s";
    for (int k = 0; k < kDofCount; ++k) out << "," << kDofMotorNames[k];
    out << "\n";
    for (int row = 0; row < 300; ++row) {
      out << 0.01 * row;
      for (int k = 0; k < kDofCount; ++k) out << "," << (row == 100 ? 0.1 : 0.0);
      out << "\n";
    }
  }
  const WalkCsv csv = WalkCsv::read(path);
  fs::remove(path);
  try {
    detect_steady_walk(csv);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(GaitLearning, RunLearnReportsAMissingCsv) {
  std::ostringstream log;
  EXPECT_EQ(run_learn("/no/such/walk.csv", "/tmp/never_written.json", log), 1);
  EXPECT_NE(log.str().find("/no/such/walk.csv"), std::string::npos) << log.str();
  EXPECT_FALSE(fs::exists("/tmp/never_written.json"));
}

class ReferenceWalk : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(default_walk_csv_path())) GTEST_SKIP() << "no reference CSV at " << default_walk_csv_path();
    csv_ = std::make_unique<WalkCsv>(WalkCsv::read(default_walk_csv_path()));
  }
  std::unique_ptr<WalkCsv> csv_;
};

TEST_F(ReferenceWalk, SteadyPartIsWholeStridesOfAbout2p51Seconds) {
  const SteadyWalk w = detect_steady_walk(*csv_);
  EXPECT_GE(w.strides(), 3);
  EXPECT_NEAR(w.period_s, 2.51, 0.01);
  // Not the start-up (first crossing ~2.5 s) and not the stop (~22.5 s on).
  EXPECT_GT(w.t_begin_s, 3.0);
  EXPECT_LT(w.t_end_s, 22.5);
  // Excludes the 6.3 deg right hip pitch jump at t = 16.83 s (README).
  EXPECT_FALSE(w.t_begin_s < 16.83 && 16.83 < w.t_end_s);
  for (int j = 0; j < w.strides(); ++j)
    EXPECT_NEAR(w.stride_start_s[j + 1] - w.stride_start_s[j], w.period_s, 0.01 * w.period_s);
}

TEST_F(ReferenceWalk, RelearningGivesTheCommittedGait) {
  const LearnedGait committed = read_gait_file(std::string(WALKER_SOURCE_DIR) + "/core/data/hoap2_gait.json");
  GaitLearningSettings s;
  s.oscillators = committed.oscillators_per_dof;  // skip the N sweep: 1 of 8 runs
  const LearnedGait again = learn_gait(*csv_, s);
  EXPECT_DOUBLE_EQ(again.period_s, committed.period_s);
  for (int k = 0; k < kDofCount; ++k) {
    const DofGait &a = again.dofs[k], &c = committed.dofs[k];
    EXPECT_NEAR(a.offset_rad, c.offset_rad, 1e-12) << kDofThesisNames[k];
    ASSERT_EQ(a.oscillators.size(), c.oscillators.size());
    for (std::size_t i = 0; i < a.oscillators.size(); ++i) {
      EXPECT_NEAR(a.oscillators[i].frequency_rad_s, c.oscillators[i].frequency_rad_s, 1e-12);
      EXPECT_NEAR(a.oscillators[i].amplitude_rad, c.oscillators[i].amplitude_rad, 1e-12);
      EXPECT_NEAR(a.oscillators[i].phase_rad, c.oscillators[i].phase_rad, 1e-9);
    }
    EXPECT_NEAR(again.provenance.rms_error_deg[k], committed.provenance.rms_error_deg[k], 1e-9);
  }
}

TEST_F(ReferenceWalk, LearningIsBitIdenticalRunToRun) {
  const SteadyWalk w = detect_steady_walk(*csv_);
  const GaitCycle cycle = average_cycle(*csv_, w, 250);
  GaitLearningSettings s;
  s.duration_s = 120.0;  // short: this checks determinism, not quality
  s.averaging_s = 10.0;
  const DofGait a = learn_dof(cycle.angle_rad[index(Dof::r_knee)], w.period_s, 4, s);
  const DofGait b = learn_dof(cycle.angle_rad[index(Dof::r_knee)], w.period_s, 4, s);
  EXPECT_EQ(a.offset_rad, b.offset_rad);
  for (std::size_t i = 0; i < a.oscillators.size(); ++i) {
    EXPECT_EQ(a.oscillators[i].frequency_rad_s, b.oscillators[i].frequency_rad_s);
    EXPECT_EQ(a.oscillators[i].amplitude_rad, b.oscillators[i].amplitude_rad);
    EXPECT_EQ(a.oscillators[i].phase_rad, b.oscillators[i].phase_rad);
  }
}

TEST_F(ReferenceWalk, LearnedFrequenciesAreNearHarmonicsOfTheStride) {
  const LearnedGait g = read_gait_file(std::string(WALKER_SOURCE_DIR) + "/core/data/hoap2_gait.json");
  const double w = g.frequency_rad_s();
  // Moving DOFs: each large component sits on a harmonic of the stride.
  for (Dof d : {Dof::r_hip1, Dof::r_knee, Dof::r_ankle1, Dof::l_hip2, Dof::l_ankle2}) {
    for (const OscillatorGait& o : g.dofs[index(d)].oscillators) {
      if (std::abs(o.amplitude_rad) < 0.01) continue;  // < 0.6 deg: may wander
      const double h = o.frequency_rad_s / w;
      EXPECT_NEAR(h, std::round(h), 2e-3) << kDofThesisNames[index(d)];
    }
  }
}

}  // namespace
}  // namespace walker
