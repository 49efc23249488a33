#include "sim/stand.hpp"

#include <cmath>

#include "sim/robot_sim.hpp"

namespace walker {

DofArray walk_crouch_pose() {
  constexpr double deg = M_PI / 180.0;
  DofArray q{};
  for (Dof hip1 : {Dof::l_hip1, Dof::r_hip1}) q[index(hip1)] = -20.0 * deg;
  for (Dof knee : {Dof::l_knee, Dof::r_knee}) q[index(knee)] = 40.0 * deg;
  for (Dof ankle1 : {Dof::l_ankle1, Dof::r_ankle1}) q[index(ankle1)] = -22.0 * deg;
  return q;
}

// Uphill along +x: the ground rises ahead, so gravity gains a backward (-x) component.
Eigen::Vector3d gravity_vector(double gravity_mps2, double slope_rad) {
  return Eigen::Vector3d(-gravity_mps2 * std::sin(slope_rad), 0.0, -gravity_mps2 * std::cos(slope_rad));
}

StandResult run_stand(const Hoap2Model& model, const PhysicsSettings& physics, const StandOptions& o) {
  RobotPlacement place;
  place.pose_rad = o.pose_rad;
  place.sole_clearance_m = o.sole_clearance_m;
  RobotSim robot(model, physics, gravity_vector(o.gravity_mps2, o.slope_rad), place);
  StandResult r;
  r.total_mass_kg = robot.total_mass_kg();
  r.weight_N = r.total_mass_kg * o.gravity_mps2;
  r.normal_weight_N = r.weight_N * std::cos(o.slope_rad);
  const long n = std::lround(o.seconds / physics.dt_s);
  const long n_avg = std::max(1L, std::lround(o.average_last_s / physics.dt_s));
  double cop_x_sum = 0.0, cop_y_sum = 0.0;
  long averaged = 0;
  for (long i = 0; i < n; ++i) {
    robot.step();
    if (!robot.state_is_finite()) {
      r.finite = false;
      break;
    }
    if (i >= n - n_avg) {
      const SensorFrame& s = robot.sensors();
      double sum = 0.0, mx = 0.0, my = 0.0;
      for (int k = 0; k < 8; ++k) {
        r.sole_force_N[k] += s.sole_force_N[k];
        sum += s.sole_force_N[k];
      }
      // CoP from the corner sensors: corner positions in the ground frame are not
      // tracked here, so use the ankle positions plus the corner offsets (flat feet).
      for (int side = 0; side < 2; ++side) {
        const int f = side == 0 ? kLeftFootFirstSensor : kRightFootFirstSensor;
        const double xs[4] = {model.sole_x_range_m[1], model.sole_x_range_m[1], model.sole_x_range_m[0], model.sole_x_range_m[0]};
        const double ys[4] = {model.sole_y_range_m[1], model.sole_y_range_m[0], model.sole_y_range_m[0], model.sole_y_range_m[1]};
        for (int k = 0; k < 4; ++k) {
          mx += s.sole_force_N[f + k] * (s.foot_position_m[side][0] + xs[k]);
          my += s.sole_force_N[f + k] * (s.foot_position_m[side][1] + ys[k]);
        }
      }
      if (sum > 0) {
        cop_x_sum += mx / sum;
        cop_y_sum += my / sum;
      }
      const double speed = std::sqrt(s.com_velocity_mps[0] * s.com_velocity_mps[0] +
                                     s.com_velocity_mps[1] * s.com_velocity_mps[1] +
                                     s.com_velocity_mps[2] * s.com_velocity_mps[2]);
      r.max_speed_mps = std::max(r.max_speed_mps, speed);
      ++averaged;
    }
  }
  r.steps = n;
  if (averaged > 0) {
    for (double& f : r.sole_force_N) f /= averaged;
    for (double f : r.sole_force_N) r.sum_force_N += f;
    r.cop_x_m = cop_x_sum / averaged;
    r.cop_y_m = cop_y_sum / averaged;
  }
  const Eigen::Vector3d com = robot.com_position_m();
  r.com_x_m = com.x();
  r.com_y_m = com.y();
  r.com_z_m = com.z();
  return r;
}

}  // namespace walker
