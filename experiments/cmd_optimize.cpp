// walker optimize: optimise reflex gains for a condition set (speeds, slopes, gravities,
// ...): LHS + Subplex over a search space, on the graded score of experiments/gain_objective.hpp,
// then the best distinct points re-run at the full duration and the winner re-evaluated at
// other start phases.
#include <iostream>
#include <sstream>

#include "core/config_reader.hpp"
#include "experiments/commands.hpp"
#include "experiments/common_options.hpp"
#include "experiments/setup_options.hpp"
#include "experiments/gain_objective.hpp"
#include "experiments/progress.hpp"
#include "core/gait_file.hpp"
#include "experiments/viewer_page.hpp"
#include "search/parallel_evaluate.hpp"
#include "search/result_table.hpp"

namespace walker {

namespace {

const char* const kDefaultSpace = kThreeGainSpace;

// The condition lists, by their setting names: each takes one value or a list.
const std::vector<std::string>& condition_lists() {
  static const std::vector<std::string> l = {"speed", "slope_deg", "gravity_mps2", "amplitude", "start_phase_rad"};
  return l;
}

const Setting& condition_spec(const std::string& name) { return *trial_registry()->find(name); }

std::string join(const std::vector<double>& v) {
  std::ostringstream o;
  for (std::size_t i = 0; i < v.size(); ++i) o << (i ? "," : "") << v[i];
  return o.str();
}

struct Settings {
  TrialSetup base;
  std::vector<std::pair<std::string, std::vector<double>>> lists;  // condition name -> values
  std::string space = kDefaultSpace;
  double budget = 200, seed = 1, threads = 0, finalists = 3, local_starts = 2;
  double global_fraction = 0.4;
  std::string aggregate = "mean", goal = "walk";
  double search_duration_s = 30.0, final_duration_s = 60.0;
  std::vector<double> check_phases = kCheckPhasesRad;
  bool start_from_base = false;
};

void check_list(const std::string& where, const std::string& name, const std::vector<double>& v) {
  const Setting& p = condition_spec(name);
  for (double x : v)
    if (x < p.min_value || x > p.max_value) {
      std::ostringstream m;
      m << where << ": " << x << " is outside [" << p.min_value << ", " << p.max_value << "] " << p.unit;
      throw UsageError(m.str());
    }
}

// The config file, strict: the setup sections as walker run's, "conditions": {"speed": [..],
// "slope_deg": [..], ...}, "space": "name:lo:hi:scale,..." or
// [{"name", "lower", "upper", "scale"}], and the search settings by their option names.
void read_config(const std::string& path, Settings& s) {
  ConfigReader cfg = ConfigReader::from_file(path);
  if (cfg.child("condition").has("duration_s"))
    cfg.child("condition").fail("duration_s", "set search_duration_s and final_duration_s instead");
  s.base = read_trial_setup(cfg, s.base);
  // Optional keys are declared, so that an unknown key's message lists them all.
  cfg.allow({"space"});
  ConfigReader lists = cfg.child("conditions");
  lists.allow(condition_lists());
  for (const auto& name : condition_lists()) {
    const Setting& p = condition_spec(name);
    if (!lists.has(name)) continue;
    const std::vector<double> v = lists.numbers(name, {}, p.min_value, p.max_value);
    bool replaced = false;
    for (auto& l : s.lists)
      if (l.first == name) l.second = v, replaced = true;
    if (!replaced) s.lists.push_back({name, v});
  }
  if (cfg.has("space")) {
    if (cfg.node().at("space").is_array()) {
      std::string text;
      for (ConfigReader d : cfg.children("space")) {
        std::ostringstream item;
        item.precision(17);
        item << d.string("name", "") << ":" << d.number("lower", 0, -1e300, 1e300) << ":"
             << d.number("upper", 0, -1e300, 1e300) << ":" << d.string("scale", "linear", {"linear", "log"});
        text += (text.empty() ? "" : ",") + item.str();
      }
      s.space = text;
    } else {
      s.space = cfg.string("space", kDefaultSpace);
    }
    try {
      parse_search_space(s.space);
    } catch (const std::invalid_argument& e) {
      cfg.fail("space", e.what());
    }
  }
  s.budget = cfg.integer("budget", static_cast<int>(s.budget), 1, 100000);
  s.seed = cfg.integer("seed", static_cast<int>(s.seed), 0, 2147483647);
  s.threads = cfg.integer("threads", static_cast<int>(s.threads), 0, 256);
  s.finalists = cfg.integer("finalists", static_cast<int>(s.finalists), 1, 100);
  s.local_starts = cfg.integer("local_starts", static_cast<int>(s.local_starts), 1, 64);
  s.global_fraction = cfg.number("global_fraction", s.global_fraction, 0.0, 1.0);
  s.aggregate = cfg.string("aggregate", s.aggregate, {"mean", "min"});
  s.goal = cfg.string("goal", s.goal, {"walk", "tight_turn"});
  s.search_duration_s = cfg.number("search_duration_s", s.search_duration_s, 0.1, 3600);
  s.final_duration_s = cfg.number("final_duration_s", s.final_duration_s, 0.1, 3600);
  s.check_phases = cfg.numbers("check_phases_rad", s.check_phases, -6.2832, 6.2832);
  s.start_from_base = cfg.boolean("start_from_base", s.start_from_base);
  cfg.finish();
}

}  // namespace

int cmd_optimize(const Args& argv) {
  const Settings d;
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
      OptionSpec::text("space", kDefaultSpace,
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
              "Config keys: the setup sections (as walker run), conditions {speed,\n"
              "slope_deg, gravity_mps2, amplitude, start_phase_rad: [..]}, space, budget, seed, threads,\n"
              "aggregate, goal, search_duration_s, final_duration_s, finalists, check_phases_rad,\n"
              "local_starts, global_fraction, start_from_base.",
          specs))
    return 0;

  require_writable_parent(args.text("out"), "--out");
  Settings s;
  s.lists.push_back({"speed", {1.1}});  // section 3's speed unless told otherwise
  if (!args.text("config").empty()) read_config(args.text("config"), s);
  try {
    for (const auto& name : condition_lists()) {
      const std::string& opt = name;
      if (!args.has(opt)) continue;
      std::vector<double> v;
      try {
        v = parse_number_list(args.text(opt));
      } catch (const std::invalid_argument& e) {
        throw UsageError("--" + opt + ": " + e.what());
      }
      if (v.empty()) throw UsageError("--" + opt + ": empty list");
      check_list("--" + opt, name, v);
      bool replaced = false;
      for (auto& l : s.lists)
        if (l.first == name) l.second = v, replaced = true;
      if (!replaced) s.lists.push_back({name, v});
    }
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
    try {
      s.check_phases = parse_number_list(args.text("check_phases_rad"));
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--check_phases_rad: ") + e.what());
    }
    check_list("--check_phases_rad", "start_phase_rad", s.check_phases);
  }
  if (args.flag("start_from_base")) s.start_from_base = true;

  GainSearchSpec spec;
  spec.base = s.base;
  try {
    spec.space = parse_search_space(s.space);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--space: ") + e.what());
  }
  try {
    spec.aggregate = aggregate_from_string(s.aggregate);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--aggregate: ") + e.what());
  }
  try {
    spec.score.goal = score_goal_from_string(s.goal);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--goal: ") + e.what());
  }
  for (const auto& [name, values] : s.lists)
    for (const Dimension& dim : spec.space.dimensions())
      if (dim.name == name) throw UsageError("--space: '" + name + "' is searched and also given as a condition list");
  // Searching a setting that acts on nothing would score every point the same.
  for (const Dimension& dim : spec.space.dimensions())
    if (!s.base.in_effect(dim.name)) throw UsageError("--space: searching " + dim.name + " does nothing: " + why_ineffective(s.base, dim.name));
  require_effective(s.base);
  spec.conditions = condition_product(s.lists);
  spec.search_duration_s = s.search_duration_s;
  spec.final_duration_s = s.final_duration_s;
  spec.finalists = static_cast<std::size_t>(s.finalists);
  spec.check_phases_rad = s.check_phases;
  spec.optimizer.budget = static_cast<std::size_t>(s.budget);
  spec.optimizer.seed = static_cast<std::uint64_t>(s.seed);
  spec.optimizer.threads = static_cast<int>(s.threads);
  spec.optimizer.local_starts = static_cast<std::size_t>(s.local_starts);
  spec.optimizer.global_fraction = s.global_fraction;
  if (s.start_from_base) {
    std::vector<double> v;
    for (const Dimension& dim : spec.space.dimensions()) {
      v.push_back(std::clamp(s.base.number(dim.name), dim.lower, dim.upper));
    }
    spec.optimizer.initial_points = {spec.space.make_row(v)};
  }

  std::string replay = args.text("replay");
  if (!args.has("replay")) {
    const std::string o = args.text("out");
    replay = (o.size() > 5 && o.compare(o.size() - 5, 5, ".json") == 0 ? o.substr(0, o.size() - 5) : o) + "_replay.html";
  }
  if (replay == "none") replay.clear();
  if (!replay.empty()) require_writable_parent(replay, "--replay");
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
  const int threads = resolve_thread_count(spec.optimizer.threads);

  std::unique_ptr<Progress> progress;
  if (!args.flag("quiet")) {
    progress = std::make_unique<Progress>("optimize", spec.optimizer.budget);
    spec.optimizer.on_evaluation = [&](const HistoryEntry&) { progress->tick(); };
  }
  const GainSearchOutcome o = run_gain_search(spec, ctx);
  if (progress) progress->finish();

  nlohmann::ordered_json settings;
  settings["base"] = spec.base.to_json();
  nlohmann::ordered_json lists;
  for (const auto& [name, values] : s.lists) lists[name] = values;
  settings["condition_lists"] = lists;
  settings["space"] = s.space;
  settings["budget"] = s.budget;
  settings["aggregate"] = s.aggregate;
  settings["goal"] = s.goal;
  settings["search_duration_s"] = s.search_duration_s;
  settings["final_duration_s"] = s.final_duration_s;
  settings["finalists"] = s.finalists;
  settings["check_phases_rad"] = s.check_phases;
  settings["local_starts"] = s.local_starts;
  settings["global_fraction"] = s.global_fraction;
  settings["start_from_base"] = s.start_from_base;
  auto table = new_result_table(make_run_context(nlohmann::json::parse(settings.dump()), to_json(spec.base.physics()),
                                                 spec.optimizer.seed, threads));
  std::string command = "walker optimize";
  for (const auto& a : argv) command += " " + a;
  table["command"] = command;
  const nlohmann::ordered_json body = to_json(o, spec, !args.flag("no_history"));  // named: items() must not outlive it
  for (const auto& [k, v] : body.items()) table[k] = v;
  // The winner as ready configs: walker run --config <out>#/best_setup (the first condition).
  nlohmann::ordered_json setups = nlohmann::ordered_json::array();
  for (const ConditionOutcome& c : o.per_condition) setups.push_back(c.resolved.to_json());
  table["best_setup"] = setups.at(0);
  table["best_setups"] = setups;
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
            << " s on " << threads << " threads; wrote " << args.text("out") << (replay.empty() ? "" : " and " + replay) << "\n";
  return 0;
}

}  // namespace walker
