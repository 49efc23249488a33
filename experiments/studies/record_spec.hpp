#pragma once
// A record of `walker records`, as a spec: experiments/data/records/<id>.json (the format is in
// experiments/README.md, "Record specs"). Read strictly with ConfigReader: an unknown key, a
// value out of range, a search dimension that does nothing in the base setup or a level the
// level setting refuses is a ConfigError naming the file and the JSON path, before any trial.
//
//   {
//     "id": "highest_speed", "order": 1,           order: place in records.json (then by id)
//     "title": "...", "unit": "x",
//     "level_setting": "speed",                      the setting a level sets (absent: one level)
//     "levels": {"from": 1.1, "to": 2.0, "step": 0.05},   or a list, in the order climbed
//     "quick_levels": [1.0, 1.1],                    --quick (default: the first two levels)
//     "lower_is_better": false,
//     "base": {<setup sections, as walker run --config>},
//     "reflexes": "...", "space": "B_ankle:0.001:3:log,...",   space: as walker optimize --space
//     "goal": "walk", "budget_factor": 1, "start_rank": 2,
//     "thesis": {"value": 1.3, "text": "..."}
//   }
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiments/studies/record_ladder.hpp"

namespace walker {

struct RecordSpec {
  std::string id, title, unit, level_name;  // level_name: "" = no level (one optimisation)
  std::vector<double> levels, quick_levels;  // empty without a level setting
  bool lower_is_better = false;
  nlohmann::json base = nlohmann::json::object();  // setup sections as written (applied on the model)
  std::string reflexes, space;
  ScoreGoal goal = ScoreGoal::walk;
  std::size_t budget_factor = 1;
  nlohmann::ordered_json thesis;  // {"value", "text"}, or null
  int order = 0;
  int start_rank = 0;  // which ladders start first on few threads (lower first; wall time only)
  std::string path;  // the file
};

// Throws ConfigError naming the file and JSON path.
RecordSpec record_spec_from_json(const nlohmann::json& doc, const std::string& file);
RecordSpec read_record_spec(const std::string& path);

// Every <dir>/*.json, sorted by order then id; each id must be its file's name. Throws
// ConfigError for a missing or empty folder or a bad spec.
std::vector<RecordSpec> load_record_specs(const std::string& dir);

// What a ladder runs: the model, then the spec's base; the quick or the full levels (no level
// setting: one NaN level).
RecordDef record_def(const RecordSpec& spec, bool quick, const TrialSetup& model);
std::vector<RecordDef> record_defs(const std::vector<RecordSpec>& specs, bool quick, const TrialSetup& model);

// For --help: one entry per spec, "id  title: levels (unit); reflexes; space ...", wrapped.
std::string record_specs_summary(const std::vector<RecordSpec>& specs);

// {"from", "to", "step"} -> from, from + step, ... up to `to` (each rounded to 1e-6, so that
// 1.1 + 3 x 0.05 is 1.25); a negative step counts down.
std::vector<double> level_range(double from, double to, double step);

}  // namespace walker
