// The walker kernel: run_trial is a pure function of (model, gait, condition, gains, options).
#include <gtest/gtest.h>

#include <cstring>
#include <thread>

#include "sim/trial.hpp"

using namespace walker;

namespace {

std::shared_ptr<const LearnedGait> gait() {
  static const auto g = std::make_shared<const LearnedGait>(read_gait_file(default_gait_path()));
  return g;
}

TrialOptions recorded() {
  TrialOptions o;
  o.record = true;
  return o;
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
  Condition c;
  c.speed = 1.1;
  const TrialResult r = run_trial(hoap2_model(), gait(), c, ReflexGains{}, TrialOptions{});
  EXPECT_EQ(r.status, TrialStatus::fell);
  EXPECT_LT(r.walk_time_s, 60.0);
  EXPECT_GT(r.walk_time_s, 1.0);  // not a broken start
}

TEST(Trial, ZeroGainIsTheReflexSwitchedOff) {
  Condition c;
  c.speed = 1.1;
  c.duration_s = 6.0;
  ReflexGains off;
  off.hip_on = true;  // something else on, so the trial is not trivially the open loop
  const TrialResult base = run_trial(hoap2_model(), gait(), c, off, recorded());
  for (const char* which : {"ankle", "sagittal", "torso"}) {
    ReflexGains g = off;
    if (std::string(which) == "ankle") g.ankle_on = true, g.B_ankle = 0.0;
    if (std::string(which) == "sagittal") g.sagittal_on = true, g.B_ankle_bis = 0.0;
    if (std::string(which) == "torso") g.torso_on = true, g.B_torso = 0.0;
    const TrialResult r = run_trial(hoap2_model(), gait(), c, g, recorded());
    EXPECT_TRUE(same_recording(*base.recording, *r.recording)) << which;
    EXPECT_EQ(base.walk_time_s, r.walk_time_s) << which;
  }
  // And a nonzero gain does change the trial.
  ReflexGains g = off;
  g.ankle_on = true;
  g.B_ankle = 1.0;
  EXPECT_FALSE(same_recording(*base.recording, *run_trial(hoap2_model(), gait(), c, g, recorded()).recording));
}

TEST(Trial, RepeatedAndConcurrentRunsAreIdentical) {
  Condition c;
  c.speed = 1.1;
  c.duration_s = 5.0;
  ReflexGains g;
  g.hip_on = g.knee_on = true;
  const TrialResult a = run_trial(hoap2_model(), gait(), c, g, recorded());
  Condition other = c;
  other.speed = 1.3;
  TrialResult b, d;
  std::thread t1([&] { b = run_trial(hoap2_model(), gait(), c, g, recorded()); });
  std::thread t2([&] { d = run_trial(hoap2_model(), gait(), other, g, recorded()); });
  t1.join();
  t2.join();
  EXPECT_TRUE(same_recording(*a.recording, *b.recording));
  EXPECT_EQ(a.walk_time_s, b.walk_time_s);
  EXPECT_EQ(a.energy_J, b.energy_J);
}

TEST(Trial, SpeedOneWalksTheWholeTrialForward) {
  // The learned real walk at its own speed: the cross-check against reality.
  Condition c;
  c.speed = 1.0;
  c.duration_s = 20.0;
  const TrialResult r = run_trial(hoap2_model(), gait(), c, ReflexGains{}, TrialOptions{});
  EXPECT_EQ(r.status, TrialStatus::walking);
  EXPECT_GT(r.distance_m, 0.8);  // ~0.09 m/s
}

TEST(Trial, BackwardsWalksBackwards) {
  Condition c;
  c.speed = 1.0;
  c.backwards = true;
  c.duration_s = 15.0;
  const TrialResult r = run_trial(hoap2_model(), gait(), c, ReflexGains{}, TrialOptions{});
  EXPECT_LT(r.distance_m, 0.0);
}
