// Physics cross-checks of the HOAP-2 model.
#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "sim/robot_sim.hpp"
#include "sim/stand.hpp"

using namespace walker;

namespace {

PhysicsSettings physics() { return PhysicsSettings{}; }

}  // namespace

TEST(Hoap2Model, TotalMassIsWebots) {
  EXPECT_NEAR(hoap2_model().total_mass_kg(), 7.1598898, 1e-6);
  RobotSim robot(hoap2_model(), physics(), gravity_vector(9.81, 0), RobotPlacement{walk_crouch_pose()});
  EXPECT_NEAR(robot.total_mass_kg(), 7.16, 0.005);
  EXPECT_EQ(robot.body_count(), 14);  // torso(+arms, head), pelvis, 2 x 6 leg links
}

TEST(Hoap2Model, HasAll25Hinges) {
  int hinges = 0;
  for (const auto& j : hoap2_model().joints) hinges += j.fixed ? 0 : 1;
  EXPECT_EQ(hinges, 25);
}

TEST(RobotSim, HingeAngleSignMatchesWebots) {
  // Flex the left knee to +0.5 rad in the description; the ODE hinge must read +0.5.
  DofArray pose = walk_crouch_pose();
  pose[index(Dof::l_knee)] = 0.9;
  pose[index(Dof::r_hip2)] = -0.1;
  RobotSim robot(hoap2_model(), physics(), gravity_vector(9.81, 0), RobotPlacement{pose, 0.1});
  const DofArray q = robot.joint_angles_rad();
  for (int d = 0; d < kDofCount; ++d) EXPECT_NEAR(q[d], pose[d], 1e-9) << kDofThesisNames[d];
  // More left knee flexion puts the left ankle behind the right (shank turns about +y).
  EXPECT_LT(robot.sensors().foot_position_m[0][0], robot.sensors().foot_position_m[1][0]);
}

TEST(RobotSim, StandingForceSumIsWeight) {
  StandOptions o;
  o.seconds = 10.0;
  const StandResult r = run_stand(hoap2_model(), physics(), o);
  ASSERT_TRUE(r.finite);
  EXPECT_NEAR(r.sum_force_N / r.weight_N, 1.0, 0.02);
  EXPECT_LT(r.max_speed_mps, 1e-3);
  for (double f : r.sole_force_N) EXPECT_GT(f, 1.0);  // flat feet: all eight corners loaded
}

TEST(RobotSim, MirroredPosesGiveMirroredSensors) {
  // Lean on the left leg, then the mirror pose leaning on the right.
  DofArray pose = walk_crouch_pose();
  pose[index(Dof::l_hip2)] = 0.06;
  pose[index(Dof::l_ankle2)] = -0.06;
  pose[index(Dof::r_hip2)] = 0.06;
  pose[index(Dof::r_ankle2)] = -0.06;
  DofArray mirror = pose;
  for (Dof d : {Dof::l_hip2, Dof::l_ankle2, Dof::r_hip2, Dof::r_ankle2}) mirror[index(d)] = -pose[index(d)];
  StandOptions o;
  o.seconds = 3.0;
  o.pose_rad = pose;
  const StandResult a = run_stand(hoap2_model(), physics(), o);
  o.pose_rad = mirror;
  const StandResult b = run_stand(hoap2_model(), physics(), o);
  // Mirror map of corners: left FL(0) <-> right FR(5), FR(1) <-> FL(4), RR(2) <-> RL(7), RL(3) <-> RR(6).
  const int map[8] = {5, 4, 7, 6, 1, 0, 3, 2};
  // The Webots model is not exactly symmetric (right side reuses unmirrored left
  // nodes, masses differ by grams): allow 3% of the weight.
  for (int k = 0; k < 8; ++k) EXPECT_NEAR(a.sole_force_N[k], b.sole_force_N[map[k]], 0.03 * a.weight_N) << k;
  EXPECT_NEAR(a.cop_y_m, -b.cop_y_m, 0.003);
  EXPECT_GT(std::abs(a.cop_y_m), 0.005);  // the lean really moved the CoP
}

TEST(RobotSim, MotorsOffEnergyNeverIncreases) {
  // A limp robot tumbling in the air, spinning: joints only exchange energy, so
  // kinetic + potential energy is conserved up to the integrator's dissipation.
  DofArray pose = walk_crouch_pose();
  pose[index(Dof::l_hip1)] = -0.8;
  pose[index(Dof::r_knee)] = 1.2;
  RobotSim robot(hoap2_model(), physics(), gravity_vector(9.81, 0), RobotPlacement{pose, 5.0}, false);
  // Set the limbs swinging with the servos first, then go limp.
  robot.set_targets(walk_crouch_pose());
  for (int i = 0; i < 40; ++i) robot.step();
  robot.set_motors_enabled(false);
  robot.step();
  const double internal_J = robot.kinetic_energy_J() - 0.5 * robot.total_mass_kg() * robot.com_velocity_mps().squaredNorm();
  ASSERT_GT(internal_J, 1e-3);  // there is internal motion to conserve
  double e_prev = robot.kinetic_energy_J() + robot.potential_energy_J();
  double worst_rise = 0.0;
  for (int i = 0; i < 1000; ++i) {
    robot.step();
    const double e = robot.kinetic_energy_J() + robot.potential_energy_J();
    worst_rise = std::max(worst_rise, e - e_prev);
    e_prev = e;
  }
  EXPECT_LT(worst_rise, 1e-6);
}

TEST(RobotSim, MotorsOffOnGroundEnergyDecays) {
  // Dropped limp from 2 cm onto the ground: contacts and joints dissipate. The soft
  // contact stores some energy as a spring that KE + PE does not see, so compare
  // each second's peak, not single steps.
  RobotSim robot(hoap2_model(), physics(), gravity_vector(9.81, 0), RobotPlacement{walk_crouch_pose(), 0.02});
  robot.set_motors_enabled(false);
  const double e0 = robot.kinetic_energy_J() + robot.potential_energy_J();
  double prev_peak = e0 + 1e-9;
  const int per_second = static_cast<int>(1.0 / physics().dt_s);
  for (int s = 0; s < 3; ++s) {
    double peak = -1e9;
    for (int i = 0; i < per_second; ++i) {
      robot.step();
      peak = std::max(peak, robot.kinetic_energy_J() + robot.potential_energy_J());
    }
    EXPECT_LE(peak, prev_peak) << "second " << s;
    prev_peak = peak;
  }
  EXPECT_LT(prev_peak, e0 - 1.0);  // it collapsed
}

TEST(RobotSim, NoGroundComFallsAtG) {
  for (double g : {9.81, 1.635}) {
    RobotSim robot(hoap2_model(), physics(), gravity_vector(g, 0), RobotPlacement{walk_crouch_pose(), 1.0}, false);
    const Eigen::Vector3d z0 = robot.com_position_m();
    const int n = 250;
    for (int i = 0; i < n; ++i) robot.step();
    const double t = n * physics().dt_s;
    // Semi-implicit Euler: v exact, x off by g t dt / 2.
    EXPECT_NEAR(robot.com_velocity_mps().z(), -g * t, 1e-9 * g);
    EXPECT_NEAR(robot.com_position_m().z() - z0.z(), -0.5 * g * t * (t + physics().dt_s), 1e-9);
    EXPECT_NEAR(robot.com_position_m().x(), z0.x(), 1e-9);
  }
}

TEST(RobotSim, GravityTiltShiftsCentreOfPressure) {
  // Static balance under gravity tilted by s: the CoP sits where the gravity line
  // through the CoM meets the ground, x_cop = x_com - h tan(s).
  StandOptions o;
  o.seconds = 4.0;
  for (double slope_deg : {2.0, -2.0}) {
    o.slope_rad = slope_deg * M_PI / 180.0;
    const StandResult r = run_stand(hoap2_model(), physics(), o);
    const double expected = r.com_x_m - r.com_z_m * std::tan(o.slope_rad);
    EXPECT_NEAR(r.cop_x_m, expected, 0.002) << slope_deg;
    EXPECT_NEAR(r.sum_force_N, r.normal_weight_N, 0.02 * r.weight_N);
  }
}
