#pragma once
// Runs the specs of several thesis tables as one parallel job list (so that short and
// long tables share the cores), with a resumable checkpoint, and returns one result
// table per spec with the thesis's row beside each of ours.
#include <memory>
#include <string>
#include <vector>

#include "core/gait_file.hpp"
#include "experiments/experiment_spec.hpp"
#include "sim/trial.hpp"

namespace walker {

struct TableRunOptions {
  bool quick = false;            // trials of spec.quick_duration_s, 3-point frequency grids
  int threads = 0;               // 0 = all cores
  std::string checkpoint_path;   // empty: none
  bool resume = false;
  bool show_progress = true;
  // Trials per row (trials and scaling_law kinds), at CPG start phases 2 pi k / repeats:
  // a walk time near a stability boundary is one sample of a chaotic process, so the
  // table reports the median and the share that walk on.
  int repeats = 3;
  TrialOptions trial = TrialOptions{};
};

struct TableRunOutput {
  std::vector<nlohmann::ordered_json> tables;  // one per spec, in the specs' order (no context yet)
  std::size_t jobs = 0, evaluated = 0, resumed = 0;
  double wall_time_s = 0.0;
};

// thesis_tables: the "tables" array of thesis_tables.json.
TableRunOutput run_tables(const std::vector<ExperimentSpec>& specs, const nlohmann::json& thesis_tables,
                          std::shared_ptr<const LearnedGait> gait, const TableRunOptions& options);

// Thesis's speed-parameter law (4.1): B_ankle_bis = 0.1 x^2, B_ankle = 0.1 x^3, B_knee = 500^(1/x^2).
void apply_thesis_scaling_law(TrialSetup& setup, double x);

}  // namespace walker
