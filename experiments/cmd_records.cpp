// walker records: the workbench's records against the thesis's, from optimised gains.
//   highest_speed   the highest speed multiplier that walks 60 s (any thesis reflexes, hip included)
//   steepest_slope  the steepest slope climbed for 60 s (torso reflex on)
//   tightest_turn   the smallest turn radius of a 60 s walk (alpha + beta and gains optimised)
//   lowest_gravity  the lowest gravity that still walks 60 s (speed optimised per g)
// Each ladder record climbs its levels (speeds up, slopes up, gravities down), optimising at
// each level with the previous level's winner as a starting point, and stops at the first
// level (or `patience` levels in a row) whose winner does not pass. A level passes when the
// winner's final trial walks the whole final duration and, except for the turn, moves forward
// at least min_progress_mps x duration (a robot marking time or sliding back does not count);
// the turn passes with a fitted radius (|heading| > 1 rad) and an arc |heading| x radius at least
// as long. The re-evaluation at other start
// phases is reported beside each record; "robust" records also need >= 60 % of them to walk.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <type_traits>

#include "experiments/commands.hpp"
#include "experiments/common_options.hpp"
#include "experiments/setup_options.hpp"
#include "experiments/gain_objective.hpp"
#include "experiments/progress.hpp"
#include "core/gait_file.hpp"
#include "experiments/replays.hpp"
#include "experiments/study_strategy.hpp"
#include "search/level_ladder.hpp"
#include "experiments/viewer_page.hpp"
#include "search/parallel_evaluate.hpp"
#include "search/result_table.hpp"
#include "search/trial_json.hpp"

namespace walker {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kRobustShare = 0.6;

struct Settings {
  std::size_t budget = 160, finalists = 3, patience = 1;
  std::uint64_t seed = 1;
  int threads = 0;
  double search_duration_s = 30.0, final_duration_s = 60.0, min_progress_mps = 0.01;
  std::vector<double> check_phases = {0.5, 1.5, 2.5, 3.5, 4.5};
  bool quick = false;
  StudyStrategy strategy = StudyStrategy::fast;
};

struct RecordDef {
  std::string id, title, unit, level_name;  // level_name: the condition value a level sets ("" = none)
  std::vector<double> levels;               // in the order they are climbed
  bool lower_is_better = false;             // gravity: lower levels are the record
  TrialSetup base;
  std::string space;
  ScoreGoal goal = ScoreGoal::walk;
  std::size_t budget_factor = 1;            // the single-level turn gets more
  nlohmann::ordered_json thesis;            // labelled as the thesis's
  std::string reflexes;
};

std::vector<double> steps(double from, double to, double step) {
  std::vector<double> v;
  for (int i = 0;; ++i) {
    const double x = std::round((from + i * step) * 1e6) / 1e6;
    if (x > to + 1e-9) break;
    v.push_back(x);
  }
  return v;
}

std::vector<RecordDef> record_defs(const Settings& st, const TrialSetup& model) {
  std::vector<RecordDef> defs;
  const char* const gains3 = "B_ankle:0.001:3:log,B_knee:10:1000:log,B_ankle_bis:0.01:3:log";
  {
    RecordDef d;
    d.base = model;
    d.id = "highest_speed";
    d.title = "highest speed multiplier walking 60 s";
    d.unit = "x";
    d.level_name = "speed";
    d.levels = st.quick ? std::vector<double>{1.0, 1.1} : steps(1.1, 2.0, 0.05);
    for (const char* reflex : {"ankle", "knee", "sagittal", "hip"}) d.base.set(reflex, 1.0);
    d.reflexes = "ankle (eq. 17) + knee (eq. 20) + sagittal (eq. 25, CoM) + hip (eq. 22 + ankle2 companion)";
    d.space = std::string(gains3) + ",B1:100:5000:log,B2:1:1000:log";
    d.thesis = {{"value", 1.3},
                {"text", "x1.3 walks on (4.1); x1.4 walks 34 s with its best settings; x1.5 walks 15 s"}};
    defs.push_back(d);
  }
  {
    RecordDef d;
    d.base = model;
    d.id = "steepest_slope";
    d.title = "steepest slope climbed for 60 s";
    d.unit = "deg";
    d.level_name = "slope_deg";
    d.levels = st.quick ? std::vector<double>{1.0, 2.0} : steps(1.0, 15.0, 1.0);
    for (const char* reflex : {"ankle", "knee", "sagittal", "torso"}) d.base.set(reflex, 1.0);
    d.reflexes = "ankle (eq. 17) + knee (eq. 20) + sagittal (eq. 25, CoM) + torso (eq. 26, tilt)";
    d.space = std::string(gains3) + ",B_torso:50:2000:log,speed:0.8:1.4:linear,amplitude:0.6:1.0:linear";
    d.thesis = {{"value", 4.0}, {"text", "4 deg walks on (B_torso 900, amplitude 0.76); 5 deg walks 32 s (4.4)"}};
    defs.push_back(d);
  }
  {
    RecordDef d;
    d.base = model;
    d.id = "tightest_turn";
    d.title = "smallest turn radius of a 60 s walk";
    d.unit = "m";
    d.levels = {kNaN};  // one optimisation
    for (const char* reflex : {"ankle", "knee", "sagittal", "turning"}) d.base.set(reflex, 1.0);
    d.reflexes = "ankle (eq. 17) + knee (eq. 20) + sagittal (eq. 25, CoM) + turning (alpha/beta = 0.13/0.11)";
    d.space = std::string("alpha_plus_beta_rad:0.02:0.92:linear,speed:0.8:1.3:linear,") + gains3;
    d.goal = ScoreGoal::tight_turn;
    d.budget_factor = 2;
    d.thesis = {{"value", 0.65}, {"text", "0.65 m at alpha + beta = 0.17 rad, speed 1.3; smaller radii fall (4.2)"}};
    defs.push_back(d);
  }
  {
    RecordDef d;
    d.base = model;
    d.id = "lowest_gravity";
    d.title = "lowest gravity walking 60 s";
    d.unit = "m/s^2";
    d.level_name = "gravity_mps2";
    d.levels = st.quick ? std::vector<double>{9.81, 5.0}
                        : std::vector<double>{9.81, 7.0, 5.0, 4.0, 3.0, 2.5, 2.0, 1.635, 1.3, 1.0, 0.8, 0.6, 0.5, 0.4, 0.3, 0.2};
    d.lower_is_better = true;
    for (const char* reflex : {"ankle", "knee", "sagittal"}) d.base.set(reflex, 1.0);
    d.reflexes = "ankle (eq. 17) + knee (eq. 20) + sagittal (eq. 25, CoM)";
    d.space = std::string("speed:0.1:1.6:linear,") + gains3;
    d.thesis = {{"value", 1.635},
                {"text", "1.635 m/s^2 (the moon, the lowest tried) walks at frequency 0.53 (4.5)"}};
    defs.push_back(d);
  }
  return defs;
}

struct Level {
  double level = kNaN;
  GainSearchSpec spec;
  GainSearchOutcome outcome;
  bool passes = false, robust = false;
  bool probed = false;  // fast strategy: the carried gains passed as they were (no optimisation)
  bool refined = false;  // fast: this passing level re-optimised with the whole budget before a stop
  // Fast: what ran at this level before this outcome and failed (the probe's trials, the
  // budget/4 search).
  std::size_t screen_evaluations = 0, screen_trials = 0;
};

struct RecordRun {
  std::vector<Level> levels;
  double wall_time_s = 0.0;
};

bool passes(const RecordDef& d, const GainSearchOutcome& o, const Settings& st) {
  if (!o.final_walks) return false;
  for (const ConditionOutcome& c : o.per_condition) {
    const TrialResult& r = c.final_trial;
    if (d.goal == ScoreGoal::tight_turn) {
      // A circle walked, not a pivot on the spot: the arc |heading| x radius must be as long
      // as the forward distance a passing walk needs.
      if (!(std::isfinite(r.turn_radius_m) && r.turn_radius_m > 0)) return false;
      if (!(std::abs(r.heading_change_rad) * r.turn_radius_m >= st.min_progress_mps * c.resolved.number("duration_s"))) return false;
    } else if (!(r.distance_m >= st.min_progress_mps * c.resolved.number("duration_s"))) {
      return false;
    }
  }
  return true;
}

// The base setup's own values of the searched names, clamped into the space: what a fast
// ladder probes at its first level.
ParamRow base_point(const RecordDef& d) {
  const ParameterSpace space = parse_search_space(d.space);
  ParamRow p;
  for (const Dimension& dim : space.dimensions())
    p.values.push_back({dim.name, std::clamp(d.base.number(dim.name), dim.lower, dim.upper)});
  return p;
}

RecordRun run_record(const RecordDef& d, const Settings& st, const TrialContext& ctx, int threads, Progress* progress) {
  const auto t0 = std::chrono::steady_clock::now();
  RecordRun run;
  auto level_spec = [&](double level, const ParamRow& warm) {
    GainSearchSpec spec;
    spec.base = d.base;
    spec.conditions = {ParamRow{}};
    if (!d.level_name.empty()) spec.conditions[0].values.push_back({d.level_name, level});
    spec.space = parse_search_space(d.space);
    spec.score.goal = d.goal;
    spec.search_duration_s = st.search_duration_s;
    spec.final_duration_s = st.final_duration_s;
    spec.finalists = st.finalists;
    spec.check_phases_rad = st.check_phases;
    spec.optimizer.budget = st.budget * d.budget_factor;
    spec.optimizer.seed = st.seed;
    spec.optimizer.threads = threads;
    spec.early_stop = st.strategy == StudyStrategy::fast;
    if (warm.size() == spec.space.size()) spec.optimizer.initial_points = {warm};
    if (progress) spec.optimizer.on_evaluation = [progress](const HistoryEntry&) { progress->tick(); };
    return spec;
  };
  auto finish = [&](Level& L) {
    L.passes = passes(d, L.outcome, st);
    L.robust = L.passes && L.outcome.phase_walk_share() >= kRobustShare;
    LadderStep step{L.passes, L.outcome.best};
    run.levels.push_back(std::move(L));
    return step;
  };
  // Fast: a level is optimised with budget / 4 first (most of the budget local, from the
  // carried gains), and with the whole budget only if that winner fails (search/level_ladder.hpp).
  // The turn (one level, a radius to minimise) gets its whole budget at once.
  const bool staged = st.strategy == StudyStrategy::fast && !d.level_name.empty();
  std::size_t screen_evaluations = 0, screen_trials = 0;
  const StagedOptimise stage = [&](std::size_t i, const ParamRow& warm, std::size_t s) {
    Level L;
    L.level = d.levels[i];
    L.spec = level_spec(L.level, warm);
    if (staged && s == 0) {
      L.spec.optimizer.budget = std::max<std::size_t>(L.spec.optimizer.budget / 4, 1);
      L.spec.optimizer.global_fraction = 0.25;
    }
    L.outcome = run_gain_search(L.spec, ctx);
    const bool ok = passes(d, L.outcome, st);
    if (staged && s == 0 && !ok) {
      screen_evaluations = L.outcome.optimization.evaluations;
      screen_trials += L.outcome.trials_run;
      return LadderStep{false, L.outcome.best};  // the whole budget follows
    }
    L.screen_evaluations = screen_evaluations;
    L.screen_trials = screen_trials;
    screen_evaluations = screen_trials = 0;
    LadderStep step = finish(L);
    step.thorough = !(staged && s == 0);
    return step;
  };
  const LadderOptimise optimise = in_stages(staged ? 2 : 1, stage);
  // Fast: before a ladder stops on a level it entered with gains from a probe or a budget/4
  // search, the last passing level is optimised again with the whole budget and the failing
  // level retried from that winner (search/level_ladder.hpp).
  LadderOptimise refine;
  if (staged)
    refine = [&](std::size_t i, const ParamRow& warm) {
      screen_evaluations = screen_trials = 0;
      LadderStep step = stage(i, warm, 1);
      run.levels.back().refined = true;
      return step;
    };
  // Fast: a level ladder first tries the carried gains at the pass criterion's own trials
  // (search/level_ladder.hpp); the turn (one level, a radius to minimise) is always optimised.
  LadderProbe probe;
  if (st.strategy == StudyStrategy::fast && !d.level_name.empty())
    probe = [&](std::size_t i, const ParamRow& carried) {
      Level L;
      L.level = d.levels[i];
      L.spec = level_spec(L.level, carried);
      L.probed = true;
      L.outcome = evaluate_candidates(L.spec, {carried}, ctx, true);
      LadderStep step{passes(d, L.outcome, st), carried};
      if (!step.passes) {
        screen_trials += L.outcome.trials_run;  // not kept: the level's optimisation follows
        return step;
      }
      return finish(L);
    };
  const ParamRow start = probe ? base_point(d) : ParamRow{};
  climb_ladder(d.levels.size(), st.patience, start, probe, optimise, refine);
  run.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return run;
}

nlohmann::json plain(const nlohmann::ordered_json& j) { return nlohmann::json::parse(j.dump()); }

nlohmann::ordered_json level_json(const Level& L, const RecordDef& d) {
  const GainSearchOutcome& o = L.outcome;
  nlohmann::ordered_json e;
  if (!d.level_name.empty()) e[d.level_name] = L.level;
  e["passes"] = L.passes;
  e["robust"] = L.robust;
  e["best"] = o.best.to_json();
  const TrialResult& r = o.per_condition.front().final_trial;
  e["final"] = trial_summary(r);
  put_number(e, "final_score", o.best_final_score);
  e["check_walk_share"] = o.phase_walk_share();
  e["evaluations"] = o.optimization.evaluations;
  e["warm_started"] = !L.spec.optimizer.initial_points.empty();
  e["probe_passed"] = L.probed;
  e["refined"] = L.refined;
  e["trials_run"] = o.trials_run;
  if (L.screen_evaluations > 0) {
    e["screen_evaluations"] = L.screen_evaluations;  // the short search that failed first
    e["screen_trials"] = L.screen_trials;
  }
  e["wall_time_s"] = o.wall_time_s;
  return e;
}

nlohmann::ordered_json record_json(const RecordDef& d, const RecordRun& run) {
  nlohmann::ordered_json j;
  j["id"] = d.id;
  j["title"] = d.title;
  j["unit"] = d.unit;
  j["thesis"] = d.thesis;
  j["reflexes"] = d.reflexes;
  j["space"] = d.space;
  j["goal"] = to_string(d.goal);
  // The record: the furthest passing level climbed (with patience 1 every level before it
  // passed too); for the turn, the radius of its final trial.
  const Level* best = nullptr;
  const Level* robust = nullptr;
  for (const Level& L : run.levels) {
    if (L.passes) best = &L;
    if (L.robust) robust = &L;
  }
  auto value_of = [&](const Level* L) -> double {
    if (!L) return kNaN;
    if (d.goal == ScoreGoal::tight_turn) return L->outcome.per_condition.front().final_trial.turn_radius_m;
    return L->level;
  };
  nlohmann::ordered_json ours;
  put_number(ours, "value", value_of(best));
  put_number(ours, "robust_value", value_of(robust));
  ours["levels_tried"] = run.levels.size();
  if (!run.levels.empty() && !run.levels.back().passes && !d.level_name.empty())
    put_number(ours, "first_failing_level", run.levels.back().level);
  ours["criterion"] = d.goal == ScoreGoal::tight_turn
                          ? "final trial walks the whole final duration with a fitted turn radius and an arc "
                            "|heading| x radius >= min_progress_mps x duration"
                          : "final trial walks the whole final duration, forward >= min_progress_mps x duration";
  j["ours"] = ours;
  if (best) {
    const GainSearchOutcome& o = best->outcome;
    nlohmann::ordered_json b = to_json(o, best->spec, false);
    nlohmann::ordered_json rec;
    rec["params"] = o.best.to_json();
    rec["setup"] = o.per_condition.at(0).resolved.to_json();  // walker run --config records.json#/records/<i>/record/setup
    rec["final_trial"] = b["best"]["per_condition"][0]["trial"];
    rec["reevaluation"] = b["reevaluation"];
    rec["finalists"] = b["finalists"];
    rec["optimizer"] = b["optimizer"];
    j["record"] = rec;
  } else {
    j["record"] = nullptr;
  }
  nlohmann::ordered_json levels = nlohmann::ordered_json::array();
  for (const Level& L : run.levels) levels.push_back(level_json(L, d));
  j["levels"] = levels;
  j["wall_time_s"] = run.wall_time_s;
  return j;
}

}  // namespace

int cmd_records(const Args& argv) {
  const Settings d;
  std::vector<OptionSpec> specs = {
      OptionSpec::text("out", "results", "results folder: <out>/records.json"),
      OptionSpec::text("gait", default_gait_path(), "learned gait file"),
      OptionSpec::text("only", "", "comma-separated record ids (highest_speed, steepest_slope, lowest_gravity, tightest_turn)"),
      OptionSpec::number({"budget", "1", static_cast<double>(d.budget), 1, 100000, "evaluations per level (x2 for the turn)"}),
      OptionSpec::number({"seed", "1", static_cast<double>(d.seed), 0, 2147483647, "optimiser seed"}),
      OptionSpec::number({"threads", "1", 0, 0, 256, "worker threads (0 = all cores); no effect on results"}),
      OptionSpec::number({"patience", "1", static_cast<double>(d.patience), 1, 20, "failing levels in a row before a ladder stops"}),
      OptionSpec::number({"search_duration_s", "s", d.search_duration_s, 0.1, 3600, "trial length during the search"}),
      OptionSpec::number({"final_duration_s", "s", d.final_duration_s, 0.1, 3600, "trial length of finalists and checks"}),
      OptionSpec::number({"finalists", "1", static_cast<double>(d.finalists), 1, 100, "best distinct points re-run at final length"}),
      OptionSpec::number({"min_progress_mps", "m/s", d.min_progress_mps, 0, 1, "least forward distance per second of a passing walk"}),
      OptionSpec::text("check_phases_rad", "0.5,1.5,2.5,3.5,4.5", "start phases of the re-evaluation [rad]"),
      OptionSpec::text("strategy", "fast", "fast: probe the carried gains before optimising a level, stop search "
                                           "evaluations that cannot beat the incumbent; full: optimise every level "
                                           "(experiments/FAST_STUDIES.md)"),
      OptionSpec::flag("quick", "smoke version: budget 6, 2 levels per ladder, 3 s / 4 s trials, 2 check phases, no progress minimum"),
      OptionSpec::flag("quiet", "no progress on stderr"),
      OptionSpec::text("replays", "all", "replay pages of each record's final trial in <out>/replays/: all or none"),
      OptionSpec::text("three_js", default_three_js_path(), "three.js inlined into the replay pages (Debian libjs-three)")};
  specs = concat(specs, setup_options(model_sections()));
  const CliArgs args(argv, specs);
  if (print_help_if_asked(
          args, "walker records [options]",
          "Records against the thesis, from gains optimised with walker optimize's objective:\n"
          "  highest_speed   speeds 1.1, 1.15, ... 2.0; ankle + knee + sagittal + hip; space B_ankle,\n"
          "                  B_knee, B_ankle_bis, B1, B2\n"
          "  steepest_slope  1, 2, ... 15 deg; ankle + knee + sagittal + torso; space the three gains,\n"
          "                  B_torso, speed 0.8-1.4, amplitude 0.6-1.0\n"
          "  lowest_gravity  9.81, 7, 5, 4, 3, 2.5, 2, 1.635, 1.3, 1, 0.8 ... 0.2 m/s^2; ankle + knee +\n"
          "                  sagittal; space speed 0.1-1.6 and the three gains\n"
          "  tightest_turn   one optimisation (2 x budget), goal tight_turn; ankle + knee + sagittal +\n"
          "                  turning; space alpha_plus_beta_rad 0.02-0.92 (alpha <= 0.5), speed 0.8-1.3, the three gains\n"
          "A ladder climbs its levels, each warm-started from the last passing winner, and stops after\n"
          "`patience` failing levels. A level passes when the winner's final trial walks all of\n"
          "final_duration_s and moves forward >= min_progress_mps x duration (the turn: a fitted radius\n"
          "and an arc |heading| x radius at least that long).\n"
          "--strategy fast (the default) first tries the carried gains (at the first level, the base\n"
          "setup's) at a level's final and check trials and optimises only a level they fail, first with\n"
          "budget/4 evaluations, with the whole budget only if that winner fails; search evaluations stop\n"
          "once they cannot beat the incumbent. --strategy full optimises every level with the budget.\n"
          "The ladders run side by side (one per thread); results do not depend on --threads.",
          specs))
    return 0;

  Settings st;
  st.quick = args.flag("quick");
  st.strategy = study_strategy_from_string(args.text("strategy"));
  if (st.quick) {
    st.budget = 6;
    st.finalists = 1;
    st.search_duration_s = 3.0;
    st.final_duration_s = 4.0;
    st.check_phases = {0.5, 2.5};
    st.min_progress_mps = 0.0;  // 4 s trials barely start stepping
  }
  auto num = [&](const char* n, auto& field) {
    if (args.has(n)) field = static_cast<std::decay_t<decltype(field)>>(args.number(n));
  };
  num("budget", st.budget);
  num("seed", st.seed);
  num("threads", st.threads);
  num("patience", st.patience);
  num("search_duration_s", st.search_duration_s);
  num("final_duration_s", st.final_duration_s);
  num("finalists", st.finalists);
  num("min_progress_mps", st.min_progress_mps);
  if (args.has("check_phases_rad")) {
    try {
      st.check_phases = parse_number_list(args.text("check_phases_rad"));
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--check_phases_rad: ") + e.what());
    }
  }
  TrialSetup model;
  apply_setup_options(args, model, model_sections());
  std::vector<RecordDef> defs = record_defs(st, model);
  if (!args.text("only").empty()) {
    std::vector<RecordDef> chosen;
    std::string item;
    std::stringstream ss(args.text("only"));
    while (std::getline(ss, item, ',')) {
      auto it = std::find_if(defs.begin(), defs.end(), [&](const RecordDef& r) { return r.id == item; });
      if (it == defs.end()) throw UsageError("--only: unknown record '" + item + "'");
      chosen.push_back(*it);
    }
    defs = chosen;
  }

  if (args.text("replays") != "all" && args.text("replays") != "none") throw UsageError("--replays: all or none");
  bool replays = args.text("replays") == "all";
  if (replays) {
    try {
      load_three_js(args.text("three_js"));  // before the ladders, not after them
    } catch (const UsageError& e) {
      if (args.has("replays") || args.has("three_js")) throw;
      std::cerr << "walker records: no replay pages: " << e.what() << "\n";
      replays = false;
    }
  }

  TrialContext ctx;
  ctx.gait = load_gait(args.text("gait"));
  const int threads = resolve_thread_count(st.threads);
  // Ladders side by side, one per thread; spare threads go to each ladder's optimiser.
  const int outer = std::min<int>(threads, static_cast<int>(defs.size()));
  const int inner = std::max(1, threads / std::max(outer, 1));
  const auto t0 = std::chrono::steady_clock::now();

  std::unique_ptr<Progress> progress;
  if (!args.flag("quiet")) {
    std::size_t total = 0;
    for (const RecordDef& r : defs) total += r.levels.size() * st.budget * r.budget_factor;
    progress = std::make_unique<Progress>("records (at most)", total);
  }
  std::vector<RecordRun> runs(defs.size());
  std::exception_ptr failure;
  // The ladders expected to climb furthest first (probes: gravity walks down to 1-2 m/s^2, slopes
  // to a few degrees, speeds to ~1.2; the turn is one level), so no thread is left alone with a
  // long one at the end. Only the wall time depends on this order.
  // Fast: the probed ladders are short, the turn's single optimisation is the longest job.
  const bool turn_first = st.strategy == StudyStrategy::fast;
  auto priority = [turn_first](const std::string& id) {
    if (turn_first && id == "tightest_turn") return -1;
    return id == "lowest_gravity" ? 0 : id == "steepest_slope" ? 1 : id == "highest_speed" ? 2 : 3;
  };
  std::vector<std::size_t> order(defs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return priority(defs[a].id) < priority(defs[b].id); });
#pragma omp parallel for schedule(dynamic, 1) num_threads(outer)
  for (std::ptrdiff_t k = 0; k < static_cast<std::ptrdiff_t>(defs.size()); ++k) {
    const std::size_t i = order[static_cast<std::size_t>(k)];
    try {
      runs[i] = run_record(defs[i], st, ctx, inner, progress.get());
    } catch (...) {
#pragma omp critical(walker_records)
      if (!failure) failure = std::current_exception();
    }
  }
  if (failure) std::rethrow_exception(failure);
  if (progress) progress->finish();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  nlohmann::ordered_json settings;
  settings["strategy"] = to_string(st.strategy);
  settings["budget_per_level"] = st.budget;
  settings["seed"] = st.seed;
  settings["patience"] = st.patience;
  settings["finalists"] = st.finalists;
  settings["search_duration_s"] = st.search_duration_s;
  settings["final_duration_s"] = st.final_duration_s;
  settings["min_progress_mps"] = st.min_progress_mps;
  settings["check_phases_rad"] = st.check_phases;
  settings["robust_share"] = kRobustShare;
  settings["objective"] = {{"walk", score_formula(ScoreSettings{})},
                           {"tight_turn", score_formula(ScoreSettings{ScoreGoal::tight_turn, {}})}};
  settings["quick"] = st.quick;
  auto table = new_result_table(make_run_context(nlohmann::json::parse(settings.dump()), to_json(model.physics()),
                                                 st.seed, threads));
  std::string command = "walker records";
  for (const auto& a : argv) command += " " + a;
  table["command"] = command;
  table["settings"] = settings;
  nlohmann::ordered_json recs = nlohmann::ordered_json::array();
  std::size_t evaluations = 0, trials = 0;
  for (std::size_t i = 0; i < defs.size(); ++i) {
    recs.push_back(record_json(defs[i], runs[i]));
    for (const Level& L : runs[i].levels)
      evaluations += L.outcome.optimization.evaluations + L.screen_evaluations,
          trials += L.outcome.trials_run + L.screen_trials;
  }
  const std::string out = args.text("out");
  if (replays) {
    // The record's final trial, replayed (the kernel is deterministic: the same trial).
    for (std::size_t i = 0; i < defs.size(); ++i) {
      const Level* best = nullptr;
      for (const Level& L : runs[i].levels)
        if (L.passes) best = &L;
      if (!best || !recs[i]["record"].is_object()) continue;
      const ConditionOutcome& c = best->outcome.per_condition.front();
      const std::string file = "replays/records_" + defs[i].id + ".html";
      write_trial_replay(out + "/" + file, "walker records: " + defs[i].title + " (" + command + ")", c.resolved, ctx.gait,
                         kReplayHz, args.text("three_js"));
      recs[i]["record"]["replay"] = file;
    }
  }
  table["records"] = recs;
  table["timing"] = {{"wall_time_s", wall}, {"evaluations", evaluations}, {"trials", trials}, {"threads", threads}};
  std::filesystem::create_directories(out);
  write_result_table(out + "/records.json", table);

  for (const auto& r : recs) {
    std::cout << r["id"].get<std::string>() << ": ours ";
    const auto& v = r["ours"]["value"];
    std::cout << (v.is_null() ? std::string("none") : v.dump()) << " " << r["unit"].get<std::string>() << " (thesis "
              << r["thesis"]["value"].dump() << "), " << r["levels"].size() << " levels\n";
  }
  std::cout << "records: " << evaluations << " evaluations, " << trials << " trials in " << wall << " s on " << threads
            << " threads; wrote " << out << "/records.json\n";
  return 0;
}

}  // namespace walker
