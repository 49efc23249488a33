#pragma once
// The walker kernel: run_trial(model, gait, condition, gains, options) -> TrialResult.
// A pure function: the model and the gait are const and shared; the robot, the CPG
// and the reflexes are created inside and belong to the trial alone.
#include <memory>
#include <string>
#include <vector>

#include "core/cpg_network.hpp"
#include "core/gait_file.hpp"
#include "core/reflex_gains.hpp"
#include "core/reflex_scales.hpp"
#include "sim/condition.hpp"
#include "sim/fall_detector.hpp"
#include "sim/hoap2_model.hpp"
#include "sim/physics_settings.hpp"
#include "sim/trial_recording.hpp"

namespace walker {

inline CpgSettings staged_start() {
  CpgSettings c;
  c.ramp_s = 2.5;
  c.sagittal_delay_s = 2.5;
  return c;
}

struct TrialOptions {
  PhysicsSettings physics;
  double control_dt_s = 0.01;   // controller rate (the walk file's 100 Hz)
  double settle_s = 0.5;        // hold the start pose before the CPG starts
  // Start from rest, staged as the Fujitsu file itself starts (it sways for about a
  // stride before its steps grow, and is steady from t = 5.0 s): the lateral DOFs ramp
  // up over one stride (2.5 s), the sagittal ones over the next.
  CpgSettings cpg = staged_start();
  ReflexScales scales;          // thesis gain units -> SI (core/reflex_scales.hpp)
  FallCriteria fall;
  bool record = false;
  double record_dt_s = 0.01;
};

enum class TrialStatus { walking, fell, diverged };
const char* to_string(TrialStatus s);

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
  int steps_taken = 0;               // landings detected
  long physics_steps = 0;
  std::shared_ptr<TrialRecording> recording;  // only with options.record
};

TrialResult run_trial(const Hoap2Model& model, std::shared_ptr<const LearnedGait> gait, const Condition& condition,
                      const ReflexGains& gains, const TrialOptions& options);

}  // namespace walker
