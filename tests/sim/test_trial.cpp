// The walker kernel: run_trial is a pure function of (model, gait, setup).
#include <gtest/gtest.h>

#include <cstring>
#include <thread>

#include "core/walk_trajectory.hpp"
#include "sim/trial.hpp"

using namespace walker;

namespace {

std::shared_ptr<const LearnedGait> gait() {
  static const auto g = load_gait(std::string(WALKER_SOURCE_DIR) + "/core/data/hoap2_gait.json");
  return g;
}

RecordOptions recorded() {
  RecordOptions o;
  o.record = true;
  return o;
}

TrialSetup setup(const std::vector<std::pair<std::string, std::string>>& values) {
  TrialSetup s;
  for (const auto& [name, text] : values) s.set_text(name, text);
  return s;
}

bool same_recording(const TrialRecording& a, const TrialRecording& b) {
  if (a.t_s.size() != b.t_s.size()) return false;
  for (size_t i = 0; i < a.t_s.size(); ++i) {
    if (std::memcmp(a.theta_rad[i].data(), b.theta_rad[i].data(), sizeof(DofArray)) != 0) return false;
    if (std::memcmp(a.angle_rad[i].data(), b.angle_rad[i].data(), sizeof(DofArray)) != 0) return false;
    if (std::memcmp(a.sole_force_N[i].data(), b.sole_force_N[i].data(), sizeof(a.sole_force_N[i])) != 0) return false;
  }
  return true;
}

}  // namespace

TEST(Trial, NoReflexesAtSpeed11FallsBefore60s) {
  const TrialResult r = run_trial(hoap2_model(), gait(), setup({{"speed", "1.1"}}));
  EXPECT_EQ(r.status, TrialStatus::fell);
  EXPECT_LT(r.walk_time_s, 60.0);
  EXPECT_GT(r.walk_time_s, 1.0);  // not a broken start
}

TEST(Trial, ZeroGainIsTheReflexSwitchedOff) {
  // Something else on, so the trial is not trivially the open loop.
  const TrialSetup off = setup({{"speed", "1.1"}, {"duration_s", "6"}, {"hip", "1"}});
  const TrialResult base = run_trial(hoap2_model(), gait(), off, recorded());
  for (const auto& [reflex, gain] : std::vector<std::pair<std::string, std::string>>{
           {"ankle", "B_ankle"}, {"sagittal", "B_ankle_bis"}, {"torso", "B_torso"}}) {
    TrialSetup g = off;
    g.set(reflex, 1.0);
    g.set(gain, 0.0);
    const TrialResult r = run_trial(hoap2_model(), gait(), g, recorded());
    EXPECT_TRUE(same_recording(*base.recording, *r.recording)) << reflex;
    EXPECT_EQ(base.walk_time_s, r.walk_time_s) << reflex;
  }
  // And a nonzero gain does change the trial.
  TrialSetup g = off;
  g.set("ankle", 1.0);
  g.set("B_ankle", 1.0);
  EXPECT_FALSE(same_recording(*base.recording, *run_trial(hoap2_model(), gait(), g, recorded()).recording));
}

TEST(Trial, RecordingDoesNotChangeTheResult) {
  const TrialSetup s = setup({{"speed", "1.1"}, {"duration_s", "5"}, {"ankle", "1"}, {"knee", "1"}});
  const TrialResult a = run_trial(hoap2_model(), gait(), s);
  const TrialResult b = run_trial(hoap2_model(), gait(), s, recorded());
  EXPECT_EQ(a.walk_time_s, b.walk_time_s);
  EXPECT_EQ(a.energy_J, b.energy_J);
  EXPECT_EQ(a.distance_m, b.distance_m);
}

TEST(Trial, RepeatedAndConcurrentRunsAreIdentical) {
  const TrialSetup s = setup({{"speed", "1.1"}, {"duration_s", "5"}, {"hip", "1"}, {"knee", "1"}});
  const TrialResult a = run_trial(hoap2_model(), gait(), s, recorded());
  TrialSetup other = s;
  other.set("speed", 1.3);
  TrialResult b, d;
  std::thread t1([&] { b = run_trial(hoap2_model(), gait(), s, recorded()); });
  std::thread t2([&] { d = run_trial(hoap2_model(), gait(), other, recorded()); });
  t1.join();
  t2.join();
  EXPECT_TRUE(same_recording(*a.recording, *b.recording));
  EXPECT_EQ(a.walk_time_s, b.walk_time_s);
  EXPECT_EQ(a.energy_J, b.energy_J);
}

TEST(Trial, SpeedOneWalksTheWholeTrialForward) {
  // The learned real walk at its own speed: the cross-check against reality, in both profiles.
  for (const char* profile : {"converged", "webots"}) {
    const TrialResult r = run_trial(hoap2_model(), gait(), setup({{"duration_s", "20"}, {"physics", profile}}));
    EXPECT_EQ(r.status, TrialStatus::walking) << profile;
    EXPECT_GT(r.distance_m, 0.8) << profile;  // ~0.09 m/s
  }
}

TEST(Trial, BackwardsWalksBackwards) {
  const TrialResult r = run_trial(hoap2_model(), gait(), setup({{"backwards", "1"}, {"duration_s", "15"}}));
  EXPECT_LT(r.distance_m, 0.0);
}

TEST(Trial, WebotsProfileStepsOncePerControlStep) {
  const TrialSetup s = setup({{"physics", "webots"}, {"duration_s", "2"}});
  EXPECT_EQ(s.steps_per_control(), 1);
  EXPECT_DOUBLE_EQ(s.number("dt_s"), 0.025);
  EXPECT_EQ(s.number("sensor_delay_steps"), 1.0);
  EXPECT_NEAR(s.number("contact_stiffness_N_m"), 0.5 / (0.025 * 0.001), 1e-6);  // softERP 0.5 / softCFM 0.001
  EXPECT_NEAR(s.number("contact_damping_Ns_m"), 0.5 / 0.001, 1e-9);
  const TrialResult r = run_trial(hoap2_model(), gait(), s);
  EXPECT_EQ(r.physics_steps, 80);  // 2 s of 25 ms steps
}

// The constraints between settings, checked where the settings are read (issue 23: off >= on ran
// every trial into an error row).
TEST(Trial, SettingsThatContradictEachOtherAreRefusedNamingBoth) {
  try {
    setup({{"support_on_fraction", "0.1"}, {"support_off_fraction", "0.5"}}).check_consistent();
    ADD_FAILURE() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "support_off_fraction: 0.5 must be below support_on_fraction (0.1)");
  }
  EXPECT_THROW(setup({{"support_on_fraction", "0.2"}, {"support_off_fraction", "0.2"}}).check_consistent(), std::invalid_argument);
  EXPECT_THROW(setup({{"control_dt_s", "0.012"}}).check_consistent(), std::invalid_argument);
  EXPECT_NO_THROW(setup({{"support_on_fraction", "0.2"}, {"support_off_fraction", "0.1"}}).check_consistent());
  EXPECT_NO_THROW(TrialSetup{}.check_consistent());
}

TEST(Trial, ControlStepMustBeAWholeMultipleOfThePhysicsStep) {
  EXPECT_THROW(setup({{"control_dt_s", "0.012"}}).steps_per_control(), std::invalid_argument);
  EXPECT_THROW(run_trial(hoap2_model(), gait(), setup({{"control_dt_s", "0.012"}})), std::invalid_argument);
  EXPECT_EQ(setup({{"control_dt_s", "0.02"}}).steps_per_control(), 4);
}

// alpha_source file: the robot starts at the walk file's first pose and the controller plays the
// file (the CSV read by path); at speed 1 the commanded angles follow the file's rows.
TEST(Trial, FileAlphaPlaysTheWalkFileFromItsFirstPose) {
  const auto walk = load_walk_trajectory(default_walk_csv_path());
  const TrialResult r = run_trial(hoap2_model(), gait(), setup({{"alpha_source", "file"}, {"duration_s", "3"}}), recorded());
  ASSERT_TRUE(r.recording);
  const TrialRecording& rec = *r.recording;
  ASSERT_GT(rec.t_s.size(), 100u);
  // A sample at t holds the alpha just computed for the next control step (t + 10 ms).
  for (std::size_t i = 1; i + 1 < rec.t_s.size(); i += 25) {
    const DofArray f = walk->angles_at(rec.t_s[i] + 0.01);
    for (int d = 0; d < kDofCount; ++d) ASSERT_NEAR(rec.alpha_rad[i][d], f[d], 1e-9) << rec.t_s[i] << " " << d;
  }
}

TEST(Trial, TeacherStartDiffersFromTheStagedStartAndIsDeterministic) {
  const TrialSetup t = setup({{"cpg_start", "teacher"}, {"speed", "1.1"}, {"duration_s", "8"}});
  const TrialResult a = run_trial(hoap2_model(), gait(), t, recorded());
  const TrialResult b = run_trial(hoap2_model(), gait(), t, recorded());
  EXPECT_TRUE(same_recording(*a.recording, *b.recording));
  const TrialResult staged = run_trial(hoap2_model(), gait(), setup({{"speed", "1.1"}, {"duration_s", "8"}}), recorded());
  EXPECT_FALSE(same_recording(*a.recording, *staged.recording));
}

TEST(Trial, CpgStartActsOnlyWithTheCpg) {
  TrialSetup s = setup({{"alpha_source", "file"}, {"cpg_start", "teacher"}});
  EXPECT_EQ(s.ineffective_explicit(), std::vector<std::string>{"cpg_start"});
}
