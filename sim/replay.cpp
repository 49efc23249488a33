#include "sim/replay.hpp"

#include <algorithm>
#include <cmath>

#include "sim/robot_sim.hpp"
#include "sim/stand.hpp"

namespace walker {

ReplayResult run_replay(const Hoap2Model& model, const PhysicsSettings& physics,
                        const Trajectory& walk, const ReplayOptions& o) {
  RobotPlacement place;  // all-zero pose, as Webots starts
  place.sole_clearance_m = o.start_clearance_m;
  RobotSim robot(model, physics, gravity_vector(o.gravity_mps2, o.slope_rad), place);
  ReplayResult r;
  const double file_end_s = walk.t_s.empty() ? 0.0 : walk.t_s.back();
  const double play_s = file_end_s / o.speed;
  const double total_s = o.wait_s + play_s + o.extra_hold_s;
  const long n_steps = std::lround(total_s / physics.dt_s);
  const long steps_per_control = std::max(1L, std::lround(o.control_step_s / physics.dt_s));
  Eigen::Vector3d start_torso = robot.torso_position_m();
  size_t row = 0;
  for (long i = 0; i < n_steps; ++i) {
    const double t = i * physics.dt_s;
    if (i % steps_per_control == 0 && t >= o.wait_s - 1e-12) {
      // The latest row whose time has come (the file's clock, scaled by speed).
      const double file_t = (t - o.wait_s) * o.speed;
      while (row + 1 < walk.t_s.size() && walk.t_s[row + 1] <= file_t + 1e-9) ++row;
      if (t - o.wait_s < 1e-12) start_torso = robot.torso_position_m();
      robot.set_targets(walk.angle_rad[row]);
    }
    robot.step();
    ++r.steps;
    if (!robot.state_is_finite()) {
      r.finite = false;
      r.fell = true;
      r.fall_cause = "diverged";
      r.fall_time_s = std::max(0.0, t - o.wait_s);
      break;
    }
    const SensorFrame& s = robot.sensors();
    r.max_tilt_rad = std::max(r.max_tilt_rad, std::acos(std::min(1.0, std::cos(s.tilt_roll_rad) * std::cos(s.tilt_pitch_rad))));
    const FallCause cause = detect_fall(robot, o.fall);
    if (cause != FallCause::none) {
      r.fell = true;
      r.fall_cause = to_string(cause);
      r.fall_time_s = std::max(0.0, robot.time_s() - o.wait_s);
      break;
    }
  }
  const double since_start = std::max(0.0, r.steps * physics.dt_s - o.wait_s);
  r.played_s = std::min(file_end_s, since_start * o.speed);
  const Eigen::Vector3d d = robot.torso_position_m() - start_torso;
  r.distance_m = d.x();
  r.lateral_m = d.y();
  const Eigen::Matrix3d R = robot.torso_rotation();
  r.final_heading_rad = std::atan2(R(1, 0), R(0, 0));
  return r;
}

}  // namespace walker
