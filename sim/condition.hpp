#pragma once
// The condition a trial runs under: what the thesis varies between experiments.
#include <nlohmann/json.hpp>

#include "core/param_spec.hpp"

namespace walker {

struct Condition {
  double speed = 1.1;            // frequency multiplier of the learned gait (thesis 4.1)
  bool backwards = false;        // thesis 4.3: the frequency is inverted
  double amplitude = 1.0;        // amplitude multiplier (thesis 4.4: 0.72-0.76)
  double slope_deg = 0.0;        // uphill, made by tilting gravity (thesis 4.4)
  double gravity_mps2 = 9.81;    // magnitude (thesis 4.5)
  double duration_s = 60.0;      // the thesis's "infinity": at least one minute
  double start_phase_rad = 0.0;  // CPG clock phase at the start (re-evaluations vary it)
};

// speed, amplitude, slope_deg, gravity_mps2, duration_s, start_phase_rad (backwards is a switch).
const ParamSpecList& condition_param_specs();
double* condition_value_by_name(Condition& c, const std::string& name);
nlohmann::json to_json(const Condition& c);

}  // namespace walker
