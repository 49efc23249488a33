// The trial recording (sim/trial_recording.hpp): it reads the simulation and never changes
// it, and what it holds agrees with the trial's own result.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "sim/trial.hpp"

using namespace walker;

namespace {

std::shared_ptr<const LearnedGait> gait() {
  static const auto g = load_gait(std::string(WALKER_SOURCE_DIR) + "/core/data/hoap2_gait.json");
  return g;
}

TrialSetup setup(const std::vector<std::pair<std::string, std::string>>& values) {
  TrialSetup s;
  for (const auto& [name, text] : values) s.set_text(name, text);
  return s;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_identical(const TrialResult& a, const TrialResult& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.fall_cause, b.fall_cause);
  for (auto m : {&TrialResult::walk_time_s, &TrialResult::distance_m, &TrialResult::mean_speed_mps, &TrialResult::lateral_m,
                 &TrialResult::heading_change_rad, &TrialResult::turn_radius_m, &TrialResult::cop_variance_N2,
                 &TrialResult::tilt_roll_rms_rad, &TrialResult::tilt_pitch_rms_rad, &TrialResult::tilt_roll_max_rad,
                 &TrialResult::tilt_pitch_max_rad, &TrialResult::energy_J})
    EXPECT_TRUE(same_bits(a.*m, b.*m)) << a.*m << " vs " << b.*m;
  EXPECT_EQ(a.steps_taken, b.steps_taken);
  EXPECT_EQ(a.physics_steps, b.physics_steps);
}

TrialResult run(const TrialSetup& s, bool record, double record_dt_s = 0.02) {
  RecordOptions o;
  o.record = record;
  o.record_dt_s = record_dt_s;
  return run_trial(hoap2_model(), gait(), s, o);
}

}  // namespace

TEST(TrialRecording, RecordingDoesNotChangeTheResult) {
  // The learned CPG alone at x1.1 falls within seconds; with the hip reflex at x1.0 it walks.
  for (const TrialSetup& s : {setup({{"speed", "1.1"}, {"duration_s", "60"}}),
                              setup({{"speed", "1.0"}, {"duration_s", "4"}, {"hip", "1"}})}) {
    const TrialResult off = run(s, false);
    EXPECT_FALSE(off.recording);
    for (double dt : {0.01, 0.02, 0.1}) expect_identical(off, run(s, true, dt));
  }
}

TEST(TrialRecording, HoldsEverySeriesOncePerSampleAndTheFall) {
  const TrialResult r = run(setup({{"speed", "1.1"}, {"duration_s", "60"}}), true, 0.02);
  ASSERT_EQ(r.status, TrialStatus::fell);
  const TrialRecording& rec = *r.recording;
  const size_t n = rec.t_s.size();
  EXPECT_DOUBLE_EQ(rec.record_dt_s, 0.02);
  for (size_t size : {rec.alpha_rad.size(), rec.theta_rad.size(), rec.angle_rad.size(), rec.beta_rad.size(),
                      rec.sole_force_N.size(), rec.lateral_cop_N.size(), rec.cop_m.size(), rec.com_m.size(),
                      rec.torso_position_m.size(), rec.tilt_rad.size(), rec.torso_yaw_rad.size(), rec.stance.size(),
                      rec.body_pose.size(), rec.bodies_touching.size()})
    EXPECT_EQ(size, n);
  // 50 Hz from the CPG start, then the last sample at the fall.
  for (size_t i = 1; i + 1 < n; ++i) EXPECT_NEAR(rec.t_s[i] - rec.t_s[i - 1], 0.02, 1e-9);
  EXPECT_NEAR(rec.t_s.back(), r.walk_time_s, 1e-9);
  EXPECT_GT(rec.t_s.back(), rec.t_s[n - 2]);
  // The events: every landing the result counted, and the fall with its cause.
  int landed = 0, falls = 0;
  for (const TrialEvent& e : rec.events) {
    landed += e.kind == TrialEventKind::landed;
    if (e.kind == TrialEventKind::fell) {
      ++falls;
      EXPECT_EQ(e.cause, r.fall_cause);
      EXPECT_NEAR(e.t_s, r.walk_time_s, 1e-9);
      if (e.cause == "body_contact") {
        EXPECT_FALSE(e.links.empty());
      }
    }
  }
  EXPECT_EQ(landed, r.steps_taken);
  EXPECT_EQ(falls, 1);
  // theta = alpha + beta where the joint limits do not clip it.
  for (size_t i = 0; i < n; ++i)
    for (int d = 0; d < kDofCount; ++d) {
      const JointSpec& j = hoap2_model().dof_joint(static_cast<Dof>(d));
      const double sum = rec.alpha_rad[i][d] + rec.beta_rad[i][d];
      if (sum > j.min_rad && sum < j.max_rad) {
        EXPECT_NEAR(rec.theta_rad[i][d], sum, 1e-12);
      }
    }
}

TEST(TrialRecording, PosesAndGeometryDescribeTheRobot) {
  const TrialResult r = run(setup({{"speed", "1.1"}, {"duration_s", "3"}}), true, 0.02);
  const TrialRecording& rec = *r.recording;
  const RecordedGeometry& g = rec.geometry;
  const Hoap2Model& model = hoap2_model();
  ASSERT_EQ(g.bodies.size(), 14u);
  EXPECT_EQ(g.bodies[0].name, "torso");
  EXPECT_EQ(g.bodies[g.foot_body[0]].name, "l_foot");
  EXPECT_EQ(g.bodies[g.foot_body[1]].name, "r_foot");
  size_t shapes = 0, model_shapes = 0, links = 0;
  double mass = 0.0;
  for (const RecordedBody& b : g.bodies) shapes += b.shapes.size(), links += b.links.size(), mass += b.mass_kg;
  for (const LinkSpec& l : model.links) model_shapes += l.boxes.size() + l.spheres.size();
  EXPECT_EQ(shapes, model_shapes);
  EXPECT_EQ(links, model.links.size());
  EXPECT_NEAR(mass, model.total_mass_kg(), 1e-9);
  EXPECT_NEAR(g.gravity_mps2[2], -9.81, 1e-12);
  for (size_t i = 0; i < rec.t_s.size(); ++i) {
    ASSERT_EQ(rec.body_pose[i].size(), g.bodies.size());
    for (const BodyPose& p : rec.body_pose[i]) {
      const auto& q = p.quaternion_wxyz;
      EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, 1e-9);
    }
    // The CoP of a loaded foot lies on its sole, near the ground; the CoM is the sensors'.
    for (int side = 0; side < 2; ++side) {
      double force = 0.0;
      for (int k = 0; k < 4; ++k) force += rec.sole_force_N[i][4 * side + k];
      const auto& cop = rec.cop_m[i][side];
      if (force <= 0.0) {
        EXPECT_TRUE(std::isnan(cop[0]));
        continue;
      }
      const BodyPose& foot = rec.body_pose[i][g.foot_body[side]];
      const Eigen::Quaterniond q(foot.quaternion_wxyz[0], foot.quaternion_wxyz[1], foot.quaternion_wxyz[2], foot.quaternion_wxyz[3]);
      const Eigen::Vector3d local = q.inverse() * (Eigen::Vector3d(cop[0], cop[1], cop[2]) -
                                                   Eigen::Vector3d(foot.position_m[0], foot.position_m[1], foot.position_m[2]));
      const auto& front_left = g.sole_corner_m[4 * side], &rear_right = g.sole_corner_m[4 * side + 2];
      EXPECT_GE(local.x(), rear_right[0] - 1e-9);
      EXPECT_LE(local.x(), front_left[0] + 1e-9);
      EXPECT_GE(local.y(), rear_right[1] - 1e-9);
      EXPECT_LE(local.y(), front_left[1] + 1e-9);
      EXPECT_NEAR(cop[2], 0.0, 0.01);
    }
    // A standing start: the feet touch the ground, nothing else does.
    const std::uint32_t feet = (1U << g.foot_body[0]) | (1U << g.foot_body[1]);
    if (i == 0) {
      EXPECT_EQ(rec.bodies_touching[i], feet);
    }
    EXPECT_EQ(rec.bodies_touching[i] & ~feet, 0U) << "t = " << rec.t_s[i];
  }
}
