#pragma once
// The condition a trial runs under: what the thesis varies between experiments (settings of
// section "condition", sim/trial_setup.cpp).
#include <nlohmann/json.hpp>

namespace walker {

struct Condition {
  double speed = 1.0;            // frequency multiplier of the learned gait (thesis 4.1)
  bool backwards = false;        // thesis 4.3: the frequency is inverted
  double amplitude = 1.0;        // amplitude multiplier (thesis 4.4: 0.72-0.76)
  double slope_deg = 0.0;        // uphill, made by tilting gravity (thesis 4.4)
  double gravity_mps2 = 9.81;    // magnitude (thesis 4.5)
  double duration_s = 60.0;      // the thesis's "infinity": at least one minute
  double start_phase_rad = 0.0;  // CPG clock phase at the start (re-evaluations vary it)
};

nlohmann::json to_json(const Condition& c);

}  // namespace walker
