#pragma once
// An experiment spec (experiments/specs/<table id>.json): the thesis's settings for
// every row of one table, what was assumed where the thesis is silent, and what to
// measure. Read strictly: an invalid spec is an error before any simulation.
//
//   {
//     "id": "speed_1.2_ankle",            the thesis table id (thesis_tables.json)
//     "kind": "trials",                    trials | stand | best_frequency | scaling_law
//     "about": "...",                      one line
//     "assumptions": ["...", ...],         where the thesis is implicit, and why
//     "base": {"condition": {...}, "reflexes": {...}, "variants": {...}, "gains": {...}},
//     "rows": [{"B_ankle": 0.2}, ...],     one per thesis row, in the thesis's order;
//                                          values by parameter name (trial_setup.hpp),
//                                          optional "variants": {...} and "label"
//     "measure": "walk_time_s",            TrialResult field compared with the thesis
//     "thesis_key": "walk_time_s",         the thesis row's key it is compared with
//     "frequency_grid": [0.4, ...],        best_frequency: speeds tried per row
//     "quick_duration_s": 4                --quick: trial length
//   }
// stand rows hold "pose": {"l_hip2": rad, ...} (thesis DOF names) and "seconds".
#include <string>
#include <vector>

#include "core/dof.hpp"
#include "experiments/trial_setup.hpp"

namespace walker {

enum class SpecKind { trials, stand, best_frequency, scaling_law };

struct SpecRow {
  std::string label;
  std::vector<std::pair<std::string, double>> values;  // in file order
  TrialSetup setup;                                    // base + values + variants
  DofArray pose_rad{};                                 // stand: pose overrides applied
  std::vector<bool> pose_set = std::vector<bool>(kDofCount, false);
  double stand_seconds = 5.0;
};

struct ExperimentSpec {
  std::string id;
  SpecKind kind = SpecKind::trials;
  std::string about;
  std::vector<std::string> assumptions;
  TrialSetup base;
  std::vector<SpecRow> rows;
  std::string measure = "walk_time_s";
  std::string thesis_key = "walk_time_s";
  std::vector<double> frequency_grid;
  double quick_duration_s = 4.0;
  nlohmann::json source;  // the file as read, for hashing and the result table
};

// Throws ConfigError naming the file and JSON path.
ExperimentSpec read_experiment_spec(const std::string& path);
const char* to_string(SpecKind k);

}  // namespace walker
