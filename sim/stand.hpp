#pragma once
// Standing still: the first physics cross-check (sum of the sole sensors = m g).
#include <array>

#include "core/dof.hpp"
#include "sim/hoap2_model.hpp"
#include "sim/physics_settings.hpp"

namespace walker {

// The walk file's first row (HOAP2_MODEL.md §10): a mirror-symmetric crouch,
// hip pitch -20 deg, knee +40 deg, ankle pitch -22 deg.
DofArray walk_crouch_pose();

struct StandOptions {
  double seconds = 10.0;
  double average_last_s = 1.0;
  double gravity_mps2 = 9.81;
  double slope_rad = 0.0;          // gravity tilted in the sagittal plane (thesis 4.4)
  DofArray pose_rad = walk_crouch_pose();
  double sole_clearance_m = 0.0;
};

struct StandResult {
  double total_mass_kg = 0.0;
  double weight_N = 0.0;                    // m |g|
  std::array<double, 8> sole_force_N{};     // mean over the last average_last_s
  double sum_force_N = 0.0;
  double normal_weight_N = 0.0;             // m |g| cos(slope): what the soles must carry
  double cop_x_m = 0.0;                     // centre of pressure, ground frame (mean)
  double cop_y_m = 0.0;
  double com_x_m = 0.0, com_y_m = 0.0, com_z_m = 0.0;
  double max_speed_mps = 0.0;               // largest CoM speed over the averaging window
  bool finite = true;
  long steps = 0;
};

Eigen::Vector3d gravity_vector(double gravity_mps2, double slope_rad);

StandResult run_stand(const Hoap2Model& model, const PhysicsSettings& physics, const StandOptions& options);

}  // namespace walker
