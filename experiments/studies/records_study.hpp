#pragma once
// The records study (walker records) as library code: the ladders of record_ladder.hpp over the
// RecordDefs of the record specs (record_spec.hpp), then <out>/records.json (the records beside
// the thesis's, every level climbed) and the replay pages of each record's final trial.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiments/studies/record_ladder.hpp"

namespace walker {

struct RecordsRequest {
  RecordSettings settings;
  std::vector<RecordDef> defs;  // in the order of records.json
  TrialSetup model;             // the command line's model (its physics goes into the context)
  bool progress = true;         // on stderr
  std::string command;          // as typed, for the table
};

struct RecordsResult {
  std::vector<RecordRun> runs;  // runs[i] belongs to defs[i]
  nlohmann::ordered_json table;  // records.json (without replay links until write_records)
  std::size_t evaluations = 0, trials = 0;
  int threads = 0;
  double wall_time_s = 0.0;
};

RecordsResult run_records_study(const RecordsRequest& request, const TrialContext& ctx);

// One line per record of a records.json table, "<id>: ours <value> <unit> (thesis <value>), N levels";
// a record without a thesis value (its spec's "thesis" is optional) says "thesis none".
std::string records_summary(const nlohmann::ordered_json& table);

// Writes <out_dir>/records.json (out_dir is created; its parent must exist) and, with
// three_js_path not empty, replays/records_<id>.html of each record's final trial, linked from
// the table (result.table gains the links).
void write_records(const RecordsRequest& request, RecordsResult& result, const TrialContext& ctx,
                   const std::string& out_dir, const std::string& three_js_path);

}  // namespace walker
