#pragma once
// Everything that decides a trial, by name: the condition, the controller (CPG start, support
// thresholds, sensor pipeline, fall criteria), the physics (profile, step, contact, servos) and
// every reflex setting (core/reflex_registry.hpp). One TrialSetup is one trial's whole input
// besides the const model and gait; its JSON (SettingValues::to_json) is the one setup schema:
//   {"condition": {...}, "reflexes": {...}, "variants": {...}, "gains": {...},
//    "scales": {...}, "controller": {...}, "physics": {...}}
#include <memory>

#include "core/alpha_source.hpp"
#include "core/cpg_network.hpp"
#include "core/setting_values.hpp"
#include "core/support_phase.hpp"
#include "sim/condition.hpp"
#include "sim/fall_detector.hpp"
#include "sim/physics_settings.hpp"

namespace walker {

// When the controller's sole sensor values refresh (setting sensor_refresh).
enum class SensorRefresh {
  step,    // every control step
  impact,  // a foot's four values refresh only on control steps where that sole touches the
           // ground, and hold otherwise ("every time the robot's feet impact the ground, the
           // physics library sends the measured values to the controller", 3.1)
};

struct ControllerSettings {
  double control_dt_s = 0.01;  // a whole multiple of the physics step
  double settle_s = 0.5;       // hold the start pose before the CPG starts
  CpgSettings cpg;             // ramp_s, sagittal_delay_s from the settings (start phase: condition)
  AlphaKind alpha_kind = AlphaKind::cpg;  // alpha_source, and cpg_start teacher
  SupportPhaseConfig support;  // on/off fractions (body weight filled in by the trial)
  FallCriteria fall;
  SensorRefresh sensor_refresh = SensorRefresh::step;
  int sensor_delay_steps = 0;  // control steps between a sensor reading and the controller seeing it
};

// condition, controller and physics settings, then the reflex settings.
const std::shared_ptr<const SettingRegistry>& trial_registry();

class TrialSetup : public SettingValues {
 public:
  TrialSetup() : SettingValues(trial_registry()) {}

  Condition condition() const;
  ControllerSettings controller() const;
  // Throws std::invalid_argument when control_dt_s is not a whole multiple of dt_s.
  PhysicsSettings physics() const;
  // Physics steps per control step (control_dt_s / dt_s, checked to be whole).
  long steps_per_control() const;
  // The constraints between settings, which no single setting's range can say: control_dt_s a
  // whole multiple of dt_s, support_off_fraction below support_on_fraction. Throws
  // std::invalid_argument "<name>: ... <other name> ..." naming both. Call it where the settings
  // are read, before any trial (the trial itself would only fail later, row by row).
  void check_consistent() const;
};

// Reads a setup document (the sections above, each optional) on top of `base`; strict.
TrialSetup read_trial_setup(ConfigReader& cfg, TrialSetup base = {});

}  // namespace walker
