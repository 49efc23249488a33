#pragma once
// Physics engine settings, built from the physics settings of a TrialSetup (sim/trial_setup.hpp).
// Defaults: the converged profile, chosen by the dt study in sim/README.md, not by taste.
#include <nlohmann/json.hpp>
#include <string>


namespace walker {

enum class Stepper { world_step, quick_step };

struct PhysicsSettings {
  double dt_s = 0.005;  // chosen by the dt study: sim/README.md
  Stepper stepper = Stepper::world_step;  // dWorldStep: no global RNG (see ode_runtime.hpp)
  int quick_step_iterations = 20;
  // The spring-damper that Webots' softERP 0.5 / softCFM 0.001 make at its 25 ms step
  // (k = ERP/(dt CFM), c = (1-ERP)/CFM), held fixed when our dt changes so that
  // dt studies compare the same ground.
  double contact_stiffness_N_m = 2.0e4;
  double contact_damping_Ns_m = 500.0;
  double friction_mu = 1.0;
  double bounce = 0.5;
  double bounce_velocity_mps = 0.01;
  double joint_erp = 0.2;   // Webots/ODE defaults
  double joint_cfm = 1e-5;
  double servo_gain_per_s = 10.0;  // Webots position control P (HOAP2_MODEL 8)

  double contact_erp() const;
  double contact_cfm() const;
};

std::string to_string(Stepper s);
Stepper stepper_from_string(const std::string& s);  // throws std::invalid_argument
nlohmann::json to_json(const PhysicsSettings& p);

}  // namespace walker
