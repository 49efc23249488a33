#pragma once
// The two batch experiments of the workbench, as library code (the walker commands only
// parse options and call these):
//   reproduce(): every thesis table's spec (experiments/data/specs/<table id>.json), the thesis's
//                numbers beside ours, the findings, results/REPORT.md;
//   run_sweep(): one user spec of any shape, its own table, report and figure.
// Both check every input (specs, output folder, existing checkpoint, earlier tables the report
// reads) before the first trial, and write atomically.
#include <string>
#include <vector>

#include "experiments/spec/experiment_spec.hpp"
#include "experiments/spec/findings.hpp"
#include "experiments/report/replays.hpp"
#include "experiments/studies/table_runner.hpp"
#include "experiments/viewer/viewer_page.hpp"

namespace walker {

struct BatchRequest {
  std::string gait_path = "core/data/hoap2_gait.json";
  std::string tables_path = "experiments/data/reference/thesis_tables.json";  // thesis tables (for the thesis column)
  std::string out_dir = "results";  // "": write nothing (no checkpoint, tables only in the outcome)
  TableRunOptions run;        // quick, threads, repeats, resume, model; checkpoint path is set here
  bool force = false;         // start over although a checkpoint exists
  bool keep_checkpoint = false;
  bool figures = true;
  // The ensemble (experiments/studies/ensemble.hpp): every row also under this many members
  // (0 = off; a spec's own "ensemble" key is used by sweep when this is 0).
  int ensemble = 0;
  std::string ensemble_design = "experiments/data/studies/ensemble.json";
  std::string command;        // as typed, for the report
};

struct ReproduceRequest : BatchRequest {
  std::string specs_dir = "experiments/data/specs";
  std::vector<std::string> only;  // table ids; empty = all
  ReplayTables replays = ReplayTables::sections;  // replay pages (experiments/report/replays.hpp)
  std::string three_js_path = default_three_js_path();
  bool three_js_explicit = false;  // a missing three.js is then an error, not a warning
  std::string beside_dir;          // another reproduce's output shown beside ours in the report ("" = none)
};

struct BatchOutcome {
  std::vector<ExperimentSpec> specs;
  TableRunOutput run;
  std::vector<Finding> findings;
  std::vector<std::string> written;  // files, relative to out_dir
  std::vector<nlohmann::ordered_json> tables;  // one per spec, with its context, as written
};

// The thesis table ids, in the thesis's order.
std::vector<std::string> thesis_table_ids(const nlohmann::json& thesis_tables_doc);

// The spec of each id from specs_dir; throws ConfigError for a missing or invalid spec, or a
// spec whose id is not its file name.
std::vector<ExperimentSpec> load_specs(const std::string& specs_dir, const std::vector<std::string>& ids);

BatchOutcome reproduce(const ReproduceRequest& request);

struct SweepRequest : BatchRequest {
  std::string spec_path;
  nlohmann::json spec_doc;     // not null: the spec itself, spec_path naming it in messages
  bool update_report = false;  // also refresh <out>/REPORT.md (only for thesis specs)
};

BatchOutcome run_sweep(const SweepRequest& request);

// "<checkpoint> exists: resume it with --resume, or start over with --force" unless allowed.
void check_checkpoint_policy(const std::string& path, bool resume, bool force);

}  // namespace walker
