// walker records: the workbench's records against the thesis's, from optimised gains. The
// records are specs (experiments/records/<id>.json, experiments/record_spec.hpp); the ladders,
// their pass criterion and the strategies are experiments/record_ladder.hpp; this file reads
// the options and writes <out>/records.json and the replay pages.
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
#include "experiments/record_ladder.hpp"
#include "experiments/record_spec.hpp"
#include "core/data_paths.hpp"
#include "experiments/progress.hpp"
#include "core/gait_file.hpp"
#include "experiments/replays.hpp"
#include "experiments/study_strategy.hpp"
#include "experiments/viewer_page.hpp"
#include "search/parallel_evaluate.hpp"
#include "search/result_table.hpp"
#include "search/trial_json.hpp"

namespace walker {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();


nlohmann::ordered_json level_json(const RecordLevel& L, const RecordDef& d) {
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
  const RecordLevel* best = nullptr;
  const RecordLevel* robust = nullptr;
  for (const RecordLevel& L : run.levels) {
    if (L.passes) best = &L;
    if (L.robust) robust = &L;
  }
  auto value_of = [&](const RecordLevel* L) -> double {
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
  for (const RecordLevel& L : run.levels) levels.push_back(level_json(L, d));
  j["levels"] = levels;
  j["wall_time_s"] = run.wall_time_s;
  return j;
}

}  // namespace

int cmd_records(const Args& argv) {
  const RecordSettings d;
  std::vector<OptionSpec> specs = {
      OptionSpec::text("out", "results", "results folder: <out>/records.json"),
      OptionSpec::text("gait", default_gait_path(), "learned gait file"),
      OptionSpec::text("records", "experiments/records", "folder of record specs, <id>.json each (experiments/README.md)"),
      OptionSpec::text("only", "", "comma-separated record ids (of --records: highest_speed, steepest_slope, tightest_turn, lowest_gravity)"),
      OptionSpec::whole({"budget", "1", static_cast<double>(d.budget), 1, 100000, "evaluations per level (x2 for the turn)"}),
      OptionSpec::whole({"seed", "1", static_cast<double>(d.seed), 0, 2147483647, "optimiser seed"}),
      OptionSpec::whole({"threads", "1", 0, 0, 256, "worker threads (0 = all cores); no effect on results"}),
      OptionSpec::whole({"patience", "1", static_cast<double>(d.patience), 1, 20, "failing levels in a row before a ladder stops"}),
      OptionSpec::number({"search_duration_s", "s", d.search_duration_s, 0.1, 3600, "trial length during the search"}),
      OptionSpec::number({"final_duration_s", "s", d.final_duration_s, 0.1, 3600, "trial length of finalists and checks"}),
      OptionSpec::whole({"finalists", "1", static_cast<double>(d.finalists), 1, 100, "best distinct points re-run at final length"}),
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
          "Records against the thesis, from gains optimised with walker optimize's objective. Each\n"
          "record is a spec, --records/<id>.json (experiments/README.md, \"Record specs\"); the four of\n"
          "experiments/records:\n"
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

  const std::string out = args.text("out");
  require_out_folder(out, "--out");  // before the ladders, not after them
  RecordSettings st;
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
  std::vector<RecordDef> defs = record_defs(load_record_specs(resolve_data_path(args.text("records"))), st.quick, model);
  if (args.has("only")) {
    std::vector<RecordDef> chosen;
    for (const std::string& item : split_only_ids(args.text("only"))) {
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
  const auto t0 = std::chrono::steady_clock::now();
  std::unique_ptr<Progress> progress;
  if (!args.flag("quiet")) {
    std::size_t total = 0;
    for (const RecordDef& r : defs) total += r.levels.size() * st.budget * r.budget_factor;
    progress = std::make_unique<Progress>("records (at most)", total);
  }
  const std::vector<RecordRun> runs = run_records(defs, st, ctx, threads, progress.get());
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
  settings["robust_share"] = kRecordRobustShare;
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
    for (const RecordLevel& L : runs[i].levels)
      evaluations += L.outcome.optimization.evaluations + L.screen_evaluations,
          trials += L.outcome.trials_run + L.screen_trials;
  }
  make_out_folder(out, "--out");
  if (replays) {
    std::filesystem::create_directory(out + "/replays");  // inside the output folder, which exists
    // The record's final trial, replayed (the kernel is deterministic: the same trial).
    for (std::size_t i = 0; i < defs.size(); ++i) {
      const RecordLevel* best = nullptr;
      for (const RecordLevel& L : runs[i].levels)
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
