#pragma once
// One `walker optimize` run as library code (the command and the Python module share it): the
// search with its progress over every stage, and the result it writes: the run context of its
// settings, the search (gain_objective.hpp's to_json) and the winner as ready setups,
// "best_setup" (its first condition) and "best_setups" (one per condition), so that
// `walker run --config <out>#/best_setup` runs the winner's final trial again.
#include <string>

#include <nlohmann/json.hpp>

#include "experiments/studies/gain_objective.hpp"
#include "experiments/studies/optimize_request.hpp"

namespace walker {

struct OptimizeRun {
  GainSearchOutcome outcome;
  int threads = 1;  // as resolved (0 = all cores)
};

// Runs the search; with show_progress a progress line on stderr counts the trials of every
// stage (search, finalists, re-evaluation) against planned_trials(spec).
OptimizeRun run_optimize(GainSearchSpec spec, const TrialContext& context, bool show_progress);

// What walker optimize writes (before its replay entry). `command` is the command line.
nlohmann::ordered_json optimize_result_table(const OptimizeSettings& settings, const GainSearchSpec& spec,
                                             const OptimizeRun& run, const std::string& command, bool with_history);

// "walker run --config <out>#/best_setup": where the winner's ready setup is.
std::string best_setup_command(const std::string& out);

}  // namespace walker
