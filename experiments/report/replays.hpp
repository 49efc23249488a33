#pragma once
// Replays beside the report (walker reproduce --replays): a table's telling trial recorded
// and written as a replay page (experiments/viewer/viewer_page.hpp) into <out>/replays/.
//
// Which tables: `sections` (the default) the first table of each thesis section that runs
// trials, `all` every table that runs trials, `none` none. Which trial: the row the thesis
// reports best (for walk times the longest, ∞ first; for other measures, CoP variance or
// turn radius, the smallest; ties and tables without such values: the first row), as the
// table ran it at its first start phase (its row's "setup"; best-frequency tables: at our
// best speed). Recorded at kReplayHz, which keeps a 60 s page near 2 MB.
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/gait_file.hpp"
#include "experiments/spec/experiment_spec.hpp"

namespace walker {

inline constexpr double kReplayHz = 25.0;

enum class ReplayTables { none, sections, all };
ReplayTables parse_replay_tables(const std::string& text);  // throws std::invalid_argument

// The ids of `specs` (in the thesis's order) that get a replay; thesis_tables: the "tables"
// array of thesis_tables.json, for the sections.
std::set<std::string> replay_table_ids(ReplayTables which, const std::vector<ExperimentSpec>& specs,
                                       const nlohmann::json& thesis_tables);

// The thesis's best row of a result table (run_tables' output), as above.
std::size_t thesis_best_row(const ExperimentSpec& spec, const nlohmann::ordered_json& table);

// Runs and writes the replay of `table`'s telling trial into out_dir/replays/ (replacing the
// table's earlier replays there); returns the table's "replays" entry: [{row, why, file
// (relative to out_dir), status, walk_time_s}], empty when the row has no trial to replay.
nlohmann::ordered_json write_table_replays(const ExperimentSpec& spec, const nlohmann::ordered_json& table,
                                           std::shared_ptr<const LearnedGait> gait, const std::string& out_dir,
                                           const std::string& three_js_path);

}  // namespace walker
