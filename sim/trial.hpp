#pragma once
// The walker kernel: run_trial(model, gait, setup) -> TrialResult.
// A pure function: the model and the gait are const and shared; the setup holds every
// setting that decides the trial (sim/trial_setup.hpp); the robot, the CPG and the
// reflexes are created inside and belong to the trial alone.
#include <memory>
#include <string>
#include <vector>

#include "core/cpg_network.hpp"
#include "core/gait_file.hpp"
#include "sim/hoap2_model.hpp"
#include "sim/trial_recording.hpp"
#include "sim/trial_setup.hpp"

namespace walker {

// What to keep of a trial besides its result; none of it changes the result.
struct RecordOptions {
  bool record = false;
  double record_dt_s = 0.01;
};

enum class TrialStatus { walking, fell, diverged };
const char* to_string(TrialStatus s);

// The measured quantities, their units and how each is computed: sim/measure_registry.hpp.
struct TrialResult {
  TrialStatus status = TrialStatus::walking;
  std::string fall_cause = "none";
  double walk_time_s = 0.0;          // from the CPG start to the fall or the end
  double distance_m = 0.0;           // torso displacement along the start heading (+x)
  double mean_speed_mps = 0.0;       // distance / walk time
  double lateral_m = 0.0;
  double heading_change_rad = 0.0;   // unwrapped torso yaw change
  double turn_radius_m = 0.0;        // circle fitted to the torso path; NaN unless |heading| > 1 rad
  double cop_variance_N2 = 0.0;      // stance foot lateral CoP c (eq. 15) in single support, N^2
  double tilt_roll_rms_rad = 0.0, tilt_pitch_rms_rad = 0.0;
  double tilt_roll_max_rad = 0.0, tilt_pitch_max_rad = 0.0;
  double energy_J = 0.0;             // sum |tau omega| dt over the driven joints
  double cost_of_transport = 0.0;    // energy_J / (m g |distance_m|)
  int steps_taken = 0;               // landings detected
  long physics_steps = 0;
  std::shared_ptr<TrialRecording> recording;  // only with RecordOptions::record
};

// Throws std::invalid_argument for a setup that cannot run (control_dt_s not a multiple of dt_s).
TrialResult run_trial(const Hoap2Model& model, std::shared_ptr<const LearnedGait> gait, const TrialSetup& setup,
                      const RecordOptions& record = {});

}  // namespace walker
