#pragma once
// What `walker optimize` is asked to do, before any trial: its settings, read from a config file
// and from options, checked whole, and turned into one gain search (gain_objective.hpp). The
// CLI (experiments/cli/cmd_optimize.cpp) only maps options onto these.
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiments/studies/gain_objective.hpp"
#include "sim/trial_setup.hpp"

namespace walker {

struct OptimizeSettings {
  TrialSetup base;
  std::vector<std::pair<std::string, std::vector<double>>> lists = {{"speed", {1.1}}};  // section 3's speed
  std::string space = kThreeGainSpace;
  double budget = 200, seed = 1, threads = 0, finalists = 3, local_starts = 2;
  double global_fraction = 0.4;
  std::string aggregate = "mean", goal = "walk";
  double search_duration_s = 30.0, final_duration_s = 60.0;
  std::vector<double> check_phases = kCheckPhasesRad;
  bool start_from_base = false;
};

// The condition lists by their setting names; each takes one value or a list.
const std::vector<std::string>& optimize_condition_lists();

// Every value must lie in the range of the condition setting `name` (UsageError "<where>: x is
// outside [lo, hi] unit").
void check_condition_values(const std::string& name, const std::vector<double>& values, const std::string& where);

// Replaces (or adds) the list of condition `name`, checked as above; an empty list is a
// UsageError too.
void set_condition_list(OptimizeSettings& s, const std::string& name, const std::vector<double>& values,
                        const std::string& where);

// The config file, strict: the setup sections as walker run's, "conditions": {"speed": [..],
// "slope_deg": [..], ...}, "space": "name:lo:hi:scale,..." or [{"name", "lower", "upper",
// "scale"}], and the search settings by their option names. Throws ConfigError naming the
// file and key.
void read_optimize_config(const std::string& path, OptimizeSettings& s);
// The same from a parsed document; `file` names it in messages (the Python module's "config").
void read_optimize_config_doc(const nlohmann::json& doc, const std::string& file, OptimizeSettings& s);

// The search the settings describe. Throws UsageError naming the option for a space that does
// not parse, a searched name that is also a condition list or that does nothing, an unknown
// aggregate or goal, and an explicit setting of the base that does nothing.
GainSearchSpec make_gain_search_spec(const OptimizeSettings& s);

// The settings as written into the result ("settings" of the run context).
nlohmann::ordered_json optimize_settings_json(const OptimizeSettings& s);

}  // namespace walker
