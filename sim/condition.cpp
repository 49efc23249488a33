#include "sim/condition.hpp"

namespace walker {

const ParamSpecList& condition_param_specs() {
  static const ParamSpecList specs = {
      {"speed", "1", 1.1, 0.05, 5.0, "frequency multiplier of the learned walk"},
      {"amplitude", "1", 1.0, 0.0, 2.0, "amplitude multiplier of the oscillations"},
      {"slope_deg", "deg", 0.0, -20.0, 20.0, "uphill slope, by tilting gravity"},
      {"gravity_mps2", "m/s^2", 9.81, 0.1, 30.0, "gravity magnitude"},
      {"duration_s", "s", 60.0, 0.1, 3600.0, "trial length (the thesis's infinity: 60 s)"},
      {"start_phase_rad", "rad", 0.0, -6.2832, 6.2832, "CPG clock phase at the start"},
  };
  return specs;
}

double* condition_value_by_name(Condition& c, const std::string& name) {
  if (name == "speed") return &c.speed;
  if (name == "amplitude") return &c.amplitude;
  if (name == "slope_deg") return &c.slope_deg;
  if (name == "gravity_mps2") return &c.gravity_mps2;
  if (name == "duration_s") return &c.duration_s;
  if (name == "start_phase_rad") return &c.start_phase_rad;
  return nullptr;
}

nlohmann::json to_json(const Condition& c) {
  return {{"speed", c.speed}, {"backwards", c.backwards}, {"amplitude", c.amplitude},
          {"slope_deg", c.slope_deg}, {"gravity_mps2", c.gravity_mps2}, {"duration_s", c.duration_s},
          {"start_phase_rad", c.start_phase_rad}};
}

}  // namespace walker
