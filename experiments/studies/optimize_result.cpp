#include "experiments/studies/optimize_result.hpp"

#include <memory>

#include "experiments/studies/progress.hpp"
#include "search/parallel_evaluate.hpp"
#include "search/result_table.hpp"

namespace walker {

OptimizeRun run_optimize(GainSearchSpec spec, const TrialContext& context, bool show_progress) {
  OptimizeRun run;
  run.threads = resolve_thread_count(spec.optimizer.threads);
  std::unique_ptr<Progress> progress;
  if (show_progress) {
    progress = std::make_unique<Progress>("optimize trials", planned_trials(spec));
    spec.on_trials = [&progress](std::size_t n) { progress->tick(n); };
  }
  run.outcome = run_gain_search(spec, context);
  if (progress) progress->finish();
  return run;
}

nlohmann::ordered_json optimize_result_table(const OptimizeSettings& settings, const GainSearchSpec& spec,
                                             const OptimizeRun& run, const std::string& command, bool with_history) {
  const GainSearchOutcome& o = run.outcome;
  const nlohmann::ordered_json settings_json = optimize_settings_json(settings);
  auto table = new_result_table(make_run_context(nlohmann::json::parse(settings_json.dump()), to_json(spec.base.physics()),
                                                 spec.optimizer.seed, run.threads));
  table["command"] = command;
  const nlohmann::ordered_json body = to_json(o, spec, with_history);  // named: items() must not outlive it
  for (const auto& [k, v] : body.items()) table[k] = v;
  // The winner as ready configs: walker run --config <out>#/best_setup (the first condition).
  nlohmann::ordered_json setups = nlohmann::ordered_json::array();
  for (const ConditionOutcome& c : o.per_condition) setups.push_back(c.resolved.to_json());
  table["best_setup"] = setups.at(0);
  table["best_setups"] = setups;
  return table;
}

std::string best_setup_command(const std::string& out) { return "walker run --config " + out + "#/best_setup"; }

}  // namespace walker
