#pragma once
// Runs the specs of several tables (thesis tables or a user's sweep) as one parallel job
// list, so that short and long tables share the cores, with a resumable checkpoint keyed on
// everything the results depend on; returns one result table per spec, the thesis's row
// beside each of ours where the spec names a thesis table.
#include <memory>
#include <string>
#include <vector>

#include "core/gait_file.hpp"
#include "experiments/spec/experiment_spec.hpp"
#include "search/checkpoint.hpp"
#include "search/shard.hpp"
#include "sim/trial_setup.hpp"

namespace walker {

struct TableRunOptions {
  bool quick = false;            // trials of spec.quick_duration_s, 3-point frequency grids
  int threads = 0;               // 0 = all cores
  std::string checkpoint_path;   // empty: none
  bool resume = false;
  bool show_progress = true;
  std::string progress_label = "reproduce";
  // Trials per row at CPG start phases 2 pi k / repeats: a walk time near a stability boundary
  // is one sample of a chaotic process, so a table reports the median and the share that walk
  // on. 0: the spec's own "repeats", else 3 (1 with quick).
  int repeats = 0;
  // Rows whose start phases disagree (some walk on, some fall) are run again at this many
  // phases in all (2 pi j / fragile_repeats; those already run are not repeated). 0 = never.
  int fragile_repeats = 0;
  // Only this slice of the first job list (search/shard.hpp): the run stops with ShardDone
  // once it is in the checkpoint (the fragile rows, which need every slice, come at the merge).
  Shard shard;
  // Keep the fragile rows' checkpoint (<checkpoint>.fragile) after a complete run, as
  // --keep_checkpoint keeps the main one (their per-trial wall times feed scheduling studies).
  bool keep_checkpoints = false;
  // The model every row runs on (readings, scales, controller, physics); rows are applied on it.
  TrialSetup model;
};

struct TableRunOutput {
  std::vector<nlohmann::ordered_json> tables;  // one per spec, in the specs' order (no context yet)
  std::size_t jobs = 0, evaluated = 0, resumed = 0;
  std::vector<std::string> warnings;           // from the checkpoint
  RunIdentity identity;                        // what the checkpoint was keyed on
  double wall_time_s = 0.0;
};

// thesis_tables: the "tables" array of thesis_tables.json (may be empty for user sweeps).
// Throws ConfigError for a row that cannot run, std::runtime_error for checkpoint problems.
TableRunOutput run_tables(const std::vector<ExperimentSpec>& specs, const nlohmann::json& thesis_tables,
                          std::shared_ptr<const LearnedGait> gait, const TableRunOptions& options);

// The model settings given explicitly that act in no row of these specs (e.g. a reading of a
// reflex that every row leaves off): inputs that would do nothing.
std::vector<std::string> idle_model_settings(const std::vector<ExperimentSpec>& specs, const TrialSetup& model);

// The repeats a spec runs with under these options.
int repeats_for(const ExperimentSpec& spec, const TableRunOptions& options);

}  // namespace walker
