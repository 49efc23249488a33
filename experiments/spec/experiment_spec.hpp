#pragma once
// An experiment spec: the rows of one table (a thesis table or a user's sweep), what was
// assumed where the thesis is silent, what to measure, and which of the thesis's findings
// rest on it. Read strictly: an invalid spec is an error before any simulation. The format
// is documented, with worked examples, in experiments/README.md.
//
//   {
//     "id": "ankle_reflex_proportional",      table id: a thesis table id or a user's own
//     "title": "...",                          optional; the report's heading
//     "kind": "trials",                        trials | stand | best_frequency
//     "about": "...", "assumptions": ["..."],
//     "base": {<setup sections, as walker run --config>},
//     "rows": [{"label": "B = 1/500", "B": 0.002}, ...],   explicit rows: setting name -> value
//     "sweep": {"product": [{"B_ankle": {"from": 0.001, "to": 2, "steps": 8, "log": true}},
//                           {"ankle_c": ["foot", "body"]}]},  generated rows (after "rows")
//     "repeats": 3,                            trials per row at start phases 2 pi k / repeats
//     "measure": "walk_time_s",
//     "thesis": {"table": "ankle_reflex_proportional", "key": "walk_time_s"},   row i vs thesis row i
//     "findings": [...],                       experiments/spec/findings.hpp
//     "frequency_grid": [0.4, ...],            best_frequency: speeds tried per row
//     "quick_duration_s": 3,                   --quick: trial length
//     "figure": {"x": "B", "series": ["ankle_c"], "log_x": true},  the figure's axes (all optional)
//     "ensemble": 8                            walker sweep: also under 8 plausible robots
//   }
// Row values are numbers, booleans for switches, strings for choices; a row may also hold
// "label", "thesis_value" (the thesis's own value where its table is not row by row), and for
// stand rows "pose": {"l_hip2": rad, ...} (thesis DOF names) and "seconds".
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/dof.hpp"
#include "sim/trial_setup.hpp"

namespace walker {

enum class SpecKind { trials, stand, best_frequency };

struct SpecRow {
  std::string label;                                   // unique in the spec (findings refer to it)
  std::vector<std::pair<std::string, double>> values;  // in file order; choices as their index
  nlohmann::json thesis_value;                         // explicit thesis value, or null
  DofArray pose_rad{};                                 // stand: pose overrides
  std::vector<bool> pose_set = std::vector<bool>(kDofCount, false);
  double stand_seconds = 5.0;
};

struct ExperimentSpec {
  std::string id;
  std::string title;
  SpecKind kind = SpecKind::trials;
  std::string about;
  std::vector<std::string> assumptions;
  nlohmann::json base;                 // setup sections as written (applied on the model)
  std::vector<SpecRow> rows;
  std::vector<std::string> swept;      // names the rows vary, in order of first appearance
  int repeats = 0;                     // 0: the command's default
  std::string measure = "walk_time_s";
  std::string thesis_table;            // "" = no thesis column
  std::string thesis_key;
  bool thesis_key_given = false;       // the key was written (else it is the measure)
  nlohmann::json findings = nlohmann::json::array();
  std::vector<double> frequency_grid;
  double quick_duration_s = 4.0;
  // "figure" as written (null: none): the swept number setting on x, the swept settings whose
  // values make the series, a log x axis; the figure's own defaults for what it leaves out
  // (experiments/report/sweep_report.hpp). Checked against the rows here, copied into the table.
  nlohmann::json figure;
  int ensemble = 0;                    // walker sweep: members of the ensemble (0 = none; --ensemble wins)
  std::string path;                    // the file
  nlohmann::json source;               // the file as read, for hashing and the result table
};

// The most rows a spec may have (explicit and generated): checked from the sweep's sizes before
// any row is made, so that a product of two long ranges is an error, not gigabytes.
inline constexpr std::size_t kMaxSpecRows = 10000;

// Ids a spec may not have: they name the files the commands write beside the tables
// (REPORT.md, records.json, fidelity.json, scaling_laws.json, physics_study.json, the
// reproduce checkpoint, ensemble.json, finding_searches.json), compared ignoring case.
const std::vector<std::string>& reserved_table_ids();

// Throws ConfigError naming the file and JSON path. Besides every key's own check it refuses
// what would mean something else than it says: a label that would break the Markdown table
// ('|', a line break), two rows that run the same trials, a setting a row of this kind never
// reads (a gain in a stand spec, a speed in a best_frequency spec, whose grid sets it).
ExperimentSpec read_experiment_spec(const std::string& path);
// The same from a parsed document (`file` names it in messages).
ExperimentSpec experiment_spec_from_json(const nlohmann::json& doc, const std::string& file);

const char* to_string(SpecKind k);

// The setup of one row: the model, then the spec's base, then the row's values. Throws
// ConfigError (naming the spec file and the row) for a value that does nothing or is refused.
TrialSetup row_setup(const ExperimentSpec& spec, std::size_t row, const TrialSetup& model);

// A spec's "base": a setup (the schema walker run --config reads) under `cfg`'s key "base", read
// strictly (unknown key: ConfigError naming the file and path) and kept as written, so that it
// applies on top of whatever model the command line gives. Experiment and record specs share it.
nlohmann::json read_spec_base(ConfigReader& cfg);
// `model`, then `base` (as read_spec_base returned it); `file` names the spec in errors.
TrialSetup apply_spec_base(const TrialSetup& model, const nlohmann::json& base, const std::string& file);

// The reflexes a spec's rows switch on, in registry order, each with its variant:
// "ankle eq17, knee eq20, sagittal, torso"; one on in some rows only says in how many ("hip (2 of
// 5 rows)"), variants that differ between rows are listed ("ankle eq15/eq17"); "none" for the CPG
// alone. For `walker reproduce --list` and the table of reflexes in experiments/README.md.
std::string spec_reflexes(const ExperimentSpec& spec);

// Measures a spec may name: every measure of sim/measure_registry.hpp.
const std::vector<std::string>& spec_measures();

// The thesis column against the thesis table it names (`thesis_tables`: the "tables" array of
// thesis_tables.json): the table must exist, have as many rows as the spec (row i is set beside
// row i) and hold the key in its rows. Throws ConfigError naming the spec file and thesis.*.
void check_thesis_column(const ExperimentSpec& spec, const nlohmann::json& thesis_tables);

}  // namespace walker
