#pragma once
// What one trial runs: condition + reflex switches, variants and gains, filled from a
// config object or from named values (spec rows, CLI options). Names are the ones in
// condition_param_specs() and reflex_param_specs(), plus the switches
// ankle, knee, hip, sagittal, torso, turning (0/1), backwards (0/1) and
// alpha_plus_beta_rad (turning, keeping alpha/beta = 0.13/0.11 as thesis 4.2).
#include <string>
#include <vector>

#include "core/config_reader.hpp"
#include "core/reflex_gains.hpp"
#include "sim/condition.hpp"

namespace walker {

struct TrialSetup {
  Condition condition;
  ReflexGains gains;
};

const std::vector<std::string>& reflex_switch_names();

// Throws std::invalid_argument naming `name` if it is not a known value or switch.
void apply_value(TrialSetup& setup, const std::string& name, double value);
// ankle_variant, knee_variant, sagittal_signal, torso_signal.
void apply_variant(TrialSetup& setup, const std::string& name, const std::string& value);
bool is_value_name(const std::string& name);

// Reads {"condition": {...}, "reflexes": {"ankle": true, ...}, "variants": {...}, "gains": {...}}
// from `cfg` (each part optional) on top of `base`. Strict: unknown keys are errors.
TrialSetup read_trial_setup(ConfigReader& cfg, TrialSetup base = {});

nlohmann::json to_json(const TrialSetup& s);

}  // namespace walker
