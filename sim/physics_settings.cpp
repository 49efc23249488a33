#include "sim/physics_settings.hpp"

#include <stdexcept>

namespace walker {

double PhysicsSettings::contact_erp() const {
  const double kdt = dt_s * contact_stiffness_N_m;
  return kdt / (kdt + contact_damping_Ns_m);
}

double PhysicsSettings::contact_cfm() const {
  return 1.0 / (dt_s * contact_stiffness_N_m + contact_damping_Ns_m);
}

std::string to_string(Stepper s) { return s == Stepper::world_step ? "world_step" : "quick_step"; }

Stepper stepper_from_string(const std::string& s) {
  if (s == "world_step") return Stepper::world_step;
  if (s == "quick_step") return Stepper::quick_step;
  throw std::invalid_argument("unknown stepper '" + s + "' (world_step or quick_step)");
}

nlohmann::json to_json(const PhysicsSettings& p) {
  return {{"dt_s", p.dt_s},
          {"stepper", to_string(p.stepper)},
          {"quick_step_iterations", p.quick_step_iterations},
          {"contact_stiffness_N_m", p.contact_stiffness_N_m},
          {"contact_damping_Ns_m", p.contact_damping_Ns_m},
          {"contact_erp", p.contact_erp()},
          {"contact_cfm", p.contact_cfm()},
          {"friction_mu", p.friction_mu},
          {"bounce", p.bounce},
          {"bounce_velocity_mps", p.bounce_velocity_mps},
          {"joint_erp", p.joint_erp},
          {"joint_cfm", p.joint_cfm},
          {"servo_gain_per_s", p.servo_gain_per_s}};
}

}  // namespace walker
