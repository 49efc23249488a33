#pragma once
// Evaluate a list of rows in parallel with an optional resumable checkpoint:
// the one call a sweep experiment needs.
#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "search/checkpoint.hpp"
#include "search/evaluator.hpp"
#include "search/parallel_evaluate.hpp"
#include "search/shard.hpp"

namespace walker {

struct RunOptions {
  int threads = 0;               // 1..N; 0 = OpenMP default
  std::string checkpoint_path;   // empty = no checkpoint
  // Load checkpoint_path and evaluate only the rows it lacks. A missing file
  // just starts a fresh checkpoint (so scripts can always pass --resume).
  bool resume = false;
  // Without resume, an existing non-empty checkpoint is an error (it would be
  // lost) unless overwrite is set.
  bool overwrite = false;
  // With resume, evaluate again the rows checkpointed with an "error: ..." status
  // (e.g. after fixing the bug that threw).
  bool redo_errors = false;
  // Whatever identifies the run besides the rows (space, conditions, trial
  // settings...). Hashed together with the rows into the checkpoint header, so a
  // checkpoint from a different spec is refused on resume.
  nlohmann::json spec;
  // What the results depend on besides the spec, by part (build, gait, model, jobs...); it
  // enters the hash too, and a resume names the parts that differ (search/checkpoint.hpp).
  RunIdentity identity;
  // Only this slice of the rows (search/shard.hpp), into checkpoint_path; run_rows then
  // throws ShardDone instead of returning.
  Shard shard;
  // With resume: checks each record read from the checkpoint (load_checkpoint's RecordCheck);
  // a record it refuses stops the run, naming the file and line.
  RecordCheck check_record;
  // Progress over the whole run: done counts resumed rows too, total = rows.size().
  // Same threading rules as ResultCallback (serialised, on worker threads).
  ResultCallback progress;
};

struct RunResult {
  std::vector<Evaluation> results;     // results[i] belongs to rows[i]
  std::size_t evaluated = 0;           // rows evaluated by this call
  std::size_t resumed = 0;             // rows taken from the checkpoint
  std::vector<std::string> warnings;   // from loading the checkpoint
  double wall_time_s = 0.0;            // not deterministic, obviously
};

// results are bit-identical for any thread count, and the same whether the run
// went through in one go or was killed and resumed (for a pure fn).
// Throws std::invalid_argument for bad options, std::runtime_error for
// checkpoint problems (wrong spec, corrupt file, I/O); evaluation exceptions
// never escape, they become "error: ..." rows.
RunResult run_rows(const std::vector<ParamRow>& rows, const EvaluateFn& fn, const RunOptions& options = {});

// The hash written in the checkpoint header: spec_hash({"spec", "rows", "identity"}).
std::string run_spec_hash(const nlohmann::json& spec, const std::vector<ParamRow>& rows, const RunIdentity& identity = {});

}  // namespace walker
