#pragma once
// Open-loop replay of the real HOAP-2 walk on the model: the first check against
// reality. Protocol of the Webots sample controller (HOAP2_MODEL.md §10): hold the
// all-zero pose for wait_s = 2.5 s, then send one row every control_step_s = 50 ms
// (sample and hold), following the file's own time column. The arms stay at their
// held pose throughout (see hoap2_model.cpp).
#include <vector>

#include "core/dof.hpp"
#include "core/walk_csv.hpp"
#include "core/walk_trajectory.hpp"
#include "sim/fall_detector.hpp"
#include "sim/hoap2_model.hpp"
#include "sim/physics_settings.hpp"

namespace walker {

struct ReplayOptions {
  double wait_s = 2.5;
  double control_step_s = 0.05;
  double speed = 1.0;            // time-scale factor on the file's clock
  double extra_hold_s = 2.0;     // keep simulating after the last row
  double gravity_mps2 = 9.81;
  double slope_rad = 0.0;
  double start_clearance_m = 0.0045;  // Webots: soles 4.5 mm above the floor
  FallCriteria fall;
};

struct ReplayResult {
  bool fell = false;
  double fall_time_s = 0.0;       // since the first row was sent
  std::string fall_cause = "none";
  double played_s = 0.0;          // file time covered before the fall or the end
  double distance_m = 0.0;        // forward (x) displacement of the torso since the first row
  double lateral_m = 0.0;
  double final_heading_rad = 0.0; // torso yaw at the end
  double max_tilt_rad = 0.0;
  bool finite = true;
  long steps = 0;
};

ReplayResult run_replay(const Hoap2Model& model, const PhysicsSettings& physics,
                        const Trajectory& walk, const ReplayOptions& options);

}  // namespace walker
