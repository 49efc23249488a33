// A trial's physics is bit-identical whatever else runs in the process.
#include <gtest/gtest.h>

#include <cstring>
#include <thread>
#include <vector>

#include "sim/robot_sim.hpp"
#include "sim/stand.hpp"

using namespace walker;

namespace {

// A short, eventful run: the crouch with a swaying hip roll, so contacts come and go.
std::vector<double> trace(double amplitude_rad, Stepper stepper) {
  PhysicsSettings p;
  p.stepper = stepper;
  if (stepper == Stepper::quick_step) p.quick_step_iterations = 300;
  RobotSim robot(hoap2_model(), p, gravity_vector(9.81, 0), RobotPlacement{walk_crouch_pose(), 0.002});
  std::vector<double> out;
  for (int i = 0; i < 600; ++i) {
    DofArray q = walk_crouch_pose();
    const double s = amplitude_rad * std::sin(2 * M_PI * 0.8 * robot.time_s());
    q[index(Dof::l_hip2)] = q[index(Dof::r_hip2)] = s;
    q[index(Dof::l_ankle2)] = q[index(Dof::r_ankle2)] = -s;
    robot.set_targets(q);
    robot.step();
    const auto& f = robot.sensors().sole_force_N;
    out.insert(out.end(), f.begin(), f.end());
    const Eigen::Vector3d c = robot.com_position_m();
    out.insert(out.end(), {c.x(), c.y(), c.z()});
  }
  return out;
}

bool identical(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

}  // namespace

TEST(Determinism, RepeatedAndConcurrentRunsAreBitIdentical) {
  for (Stepper stepper : {Stepper::world_step, Stepper::quick_step}) {
    const auto a = trace(0.12, stepper);
    const auto b = trace(0.12, stepper);
    EXPECT_TRUE(identical(a, b)) << to_string(stepper) << ": repeated run differs";
    const auto other_ref = trace(0.05, stepper);
    std::vector<double> c, d;
    std::thread t1([&] { c = trace(0.12, stepper); });
    std::thread t2([&] { d = trace(0.05, stepper); });
    t1.join();
    t2.join();
    EXPECT_TRUE(identical(a, c)) << to_string(stepper) << ": concurrent run differs";
    EXPECT_TRUE(identical(other_ref, d)) << to_string(stepper) << ": concurrent run differs";
  }
}
