// walker optimize: optimise reflex gains for a condition set (speeds, slopes, gravities,
// ...): LHS + Subplex over a search space, on the graded score of experiments/studies/gain_objective.hpp,
// then the best distinct points re-run at the full duration and the winner re-evaluated at
// other start phases.
#include <iostream>
#include <sstream>

#include "experiments/cli/commands.hpp"
#include "experiments/cli/common_options.hpp"
#include "experiments/cli/setup_options.hpp"
#include "experiments/studies/gain_objective.hpp"
#include "experiments/studies/optimize_request.hpp"
#include "experiments/studies/optimize_result.hpp"
#include "core/gait_file.hpp"
#include "experiments/viewer/viewer_page.hpp"
#include "search/parallel_evaluate.hpp"
#include "search/result_table.hpp"

namespace walker {

namespace {

std::string join(const std::vector<double>& v) {
  std::ostringstream o;
  for (std::size_t i = 0; i < v.size(); ++i) o << (i ? "," : "") << v[i];
  return o.str();
}

std::vector<double> number_list_option(const CliArgs& args, const std::string& opt) {
  try {
    return parse_number_list(args.text(opt));
  } catch (const std::invalid_argument& e) {
    throw UsageError("--" + opt + ": " + e.what());
  }
}

}  // namespace

int cmd_optimize(const Args& argv) {
  const OptimizeSettings d;
  std::vector<OptionSpec> specs = {
      OptionSpec::text("config", "", "JSON settings (keys as these options; see the summary); options override it"),
      OptionSpec::text("gait", default_gait_path(), "learned gait file"),
      OptionSpec::text("out", "optimize.json", "output JSON file"),
      OptionSpec::text("replay", "OUT_replay.html", "replay page of the winner's final trial (first condition); none: no page"),
      OptionSpec::text("three_js", default_three_js_path(), "three.js inlined into the replay page (Debian libjs-three)"),
      OptionSpec::text("speed", "1.1", "condition set: speed multipliers, e.g. 1.2,1.25"),
      OptionSpec::text("slope_deg", "", "condition set: slopes [deg]"),
      OptionSpec::text("gravity_mps2", "", "condition set: gravities [m/s^2]"),
      OptionSpec::text("amplitude", "", "condition set: amplitude multipliers"),
      OptionSpec::text("start_phase_rad", "", "condition set: CPG start phases [rad]"),
      OptionSpec::setting(*trial_registry()->find("backwards")),
      OptionSpec::text("space", kThreeGainSpace,
                       "search space name:lower:upper[:log|linear],...; names: gains, alpha_plus_beta_rad, amplitude, speed"),
      OptionSpec::whole({"budget", "1", d.budget, 1, 100000, "objective evaluations (each runs every condition)"}),
      OptionSpec::whole({"seed", "1", d.seed, 0, 2147483647, "LHS seed; same seed -> same history"}),
      OptionSpec::whole({"threads", "1", d.threads, 0, 256, "worker threads (0 = all cores); no effect on results"}),
      OptionSpec::text("aggregate", d.aggregate, "mean or min of the scores over the conditions"),
      OptionSpec::text("goal", d.goal, "walk, or tight_turn (adds the turn-radius term)"),
      OptionSpec::number({"search_duration_s", "s", d.search_duration_s, 0.1, 3600, "trial length during the search"}),
      OptionSpec::number({"final_duration_s", "s", d.final_duration_s, 0.1, 3600, "trial length of the finalists and re-evaluation"}),
      OptionSpec::whole({"finalists", "1", d.finalists, 1, 100, "best distinct points re-run at final_duration_s"}),
      OptionSpec::text("check_phases_rad", join(d.check_phases), "start phases of the re-evaluation [rad]"),
      OptionSpec::whole({"local_starts", "1", d.local_starts, 1, 64, "Subplex starts after the LHS phase"}),
      OptionSpec::number({"global_fraction", "1", d.global_fraction, 0, 1, "share of the budget for the LHS phase"}),
      OptionSpec::flag("start_from_base", "evaluate the fixed gains (clamped into the space) first"),
      OptionSpec::flag("no_history", "leave the per-evaluation history out of the output"),
      OptionSpec::flag("quiet", "no progress on stderr")};
  std::vector<std::string> fixed_sections;
  for (const auto& sec : trial_registry()->sections())
    if (sec != "condition") fixed_sections.push_back(sec);
  specs = concat(specs, setup_options(fixed_sections));
  const CliArgs args(argv, specs);
  const ScoreSettings score_doc;
  if (print_help_if_asked(
          args, "walker optimize [options]",
          "Optimise reflex gains over a condition set (the cartesian product of the given lists;\n"
          "by default speed 1.1, flat, 9.81 m/s^2). Search: LHS then Subplex\n"
          "(search/optimizer.hpp), deterministic for a seed whatever --threads. Trials run\n"
          "search_duration_s during the search; the best `finalists` distinct points are re-run\n"
          "at final_duration_s, the best of them wins and is re-evaluated at check_phases_rad.\n"
          "Objective (higher is better), per trial:\n  " +
              score_formula(score_doc) +
              "\n  goal tight_turn: " + score_formula(ScoreSettings{ScoreGoal::tight_turn, {}}) +
              "\nthen the mean (or min) over the conditions.\n"
              "Writes --out: the search, its history and the winner's ready setup, best_setup (its first\n"
              "condition; walker run --config OUT#/best_setup runs it again) and best_setups (one per\n"
              "condition). Progress counts the trials of every stage: search, finalists, re-evaluation.\n"
              "Config keys: the setup sections (as walker run), conditions {speed,\n"
              "slope_deg, gravity_mps2, amplitude, start_phase_rad: [..]}, space, budget, seed, threads,\n"
              "aggregate, goal, search_duration_s, final_duration_s, finalists, check_phases_rad,\n"
              "local_starts, global_fraction, start_from_base.",
          specs))
    return 0;

  require_output_file(args.text("out"), "--out");
  OptimizeSettings s;
  if (!args.text("config").empty()) read_optimize_config(args.text("config"), s);
  try {
    for (const auto& name : optimize_condition_lists())
      if (args.has(name)) set_condition_list(s, name, number_list_option(args, name), "--" + name);
    apply_setup_options(args, s.base, fixed_sections);
    if (args.flag("backwards")) s.base.set("backwards", 1.0);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  const std::vector<std::pair<const char*, double*>> numbers = {
      {"budget", &s.budget},           {"seed", &s.seed},
      {"threads", &s.threads},         {"finalists", &s.finalists},
      {"local_starts", &s.local_starts}, {"global_fraction", &s.global_fraction},
      {"search_duration_s", &s.search_duration_s}, {"final_duration_s", &s.final_duration_s}};
  for (const auto& [n, field] : numbers)
    if (args.has(n)) *field = args.number(n);
  if (args.has("space")) s.space = args.text("space");
  if (args.has("aggregate")) s.aggregate = args.text("aggregate");
  if (args.has("goal")) s.goal = args.text("goal");
  if (args.has("check_phases_rad")) {
    s.check_phases = number_list_option(args, "check_phases_rad");
    check_condition_values("start_phase_rad", s.check_phases, "--check_phases_rad");
  }
  if (args.flag("start_from_base")) s.start_from_base = true;
  GainSearchSpec spec = make_gain_search_spec(s);

  std::string replay = args.text("replay");
  if (!args.has("replay")) {
    const std::string o = args.text("out");
    replay = (o.size() > 5 && o.compare(o.size() - 5, 5, ".json") == 0 ? o.substr(0, o.size() - 5) : o) + "_replay.html";
  }
  if (replay == "none") replay.clear();
  if (!replay.empty()) require_output_file(replay, "--replay");
  require_distinct_paths({{"--out", args.text("out")}, {"--replay", replay}},
                         {{"--config", args.text("config")}, {"--gait", args.text("gait")},
                          {"--three_js", replay.empty() ? "" : args.text("three_js")}});
  if (!replay.empty()) {
    try {
      load_three_js(args.text("three_js"));  // before the search, not after it
    } catch (const UsageError& e) {
      if (args.has("replay") || args.has("three_js")) throw;
      std::cerr << "walker optimize: no replay page: " << e.what() << "\n";
      replay.clear();
    }
  }

  TrialContext ctx;
  ctx.gait = load_gait(args.text("gait"));
  std::string command = "walker optimize";
  for (const auto& a : argv) command += " " + a;
  const OptimizeRun run = run_optimize(spec, ctx, !args.flag("quiet"));
  const GainSearchOutcome& o = run.outcome;
  const int threads = run.threads;
  auto table = optimize_result_table(s, spec, run, command, !args.flag("no_history"));
  if (!replay.empty() && !o.per_condition.empty()) {
    const ConditionOutcome& c = o.per_condition.front();
    const TrialResult r = write_trial_replay(replay, command + ": the winner, first condition", c.resolved, ctx.gait, 50.0,
                                             args.text("three_js"));
    table["replay"] = {{"file", replay}, {"condition", c.condition.to_json()}, {"status", to_string(r.status)},
                       {"walk_time_s", r.walk_time_s}};
    if (r.walk_time_s != c.final_trial.walk_time_s || r.status != c.final_trial.status)
      std::cerr << "walker optimize: warning: the replay differs from the winner's final trial\n";
  }
  write_result_table(args.text("out"), table);

  std::cout << "best " << o.best.to_json().dump() << ": search score " << o.best_search_score << ", final score "
            << o.best_final_score << "; final walk times";
  for (const ConditionOutcome& c : o.per_condition) std::cout << " " << c.final_trial.walk_time_s;
  std::cout << " s; re-evaluation: " << o.phase_walks << "/" << o.phase_trial_count << " walk on; "
            << o.optimization.evaluations << " evaluations (" << o.trials_run << " trials) in " << o.wall_time_s
            << " s on " << threads << " threads; wrote " << args.text("out") << (replay.empty() ? "" : " and " + replay)
            << "\nthe winner, ready to run: " << best_setup_command(args.text("out")) << "\n";
  return 0;
}

}  // namespace walker
