#include "experiments/studies/records_study.hpp"

#include <chrono>
#include <filesystem>
#include <limits>
#include <memory>

#include "core/output_folder.hpp"
#include "experiments/studies/progress.hpp"
#include "experiments/report/replays.hpp"
#include "experiments/viewer/viewer_page.hpp"
#include "search/parallel_evaluate.hpp"
#include "search/result_table.hpp"
#include "search/trial_json.hpp"
#include "core/math_constants.hpp"

namespace walker {

namespace {



nlohmann::ordered_json level_json(const RecordLevel& L, const RecordDef& d) {
  const GainSearchOutcome& o = L.outcome;
  nlohmann::ordered_json e;
  if (!d.level_name.empty()) e[d.level_name] = L.level;  // first: the report finds the level setting here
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

RecordsResult run_records_study(const RecordsRequest& request, const TrialContext& ctx) {
  const RecordSettings& st = request.settings;
  const std::vector<RecordDef>& defs = request.defs;
  RecordsResult result;
  const int threads = resolve_thread_count(st.threads);
  const auto t0 = std::chrono::steady_clock::now();
  std::unique_ptr<Progress> progress;
  if (request.progress) {
    std::size_t total = 0;
    for (const RecordDef& r : defs) total += r.levels.size() * st.budget * r.budget_factor;
    progress = std::make_unique<Progress>("records (at most)", total);
  }
  result.runs = run_records(defs, st, ctx, threads, progress.get());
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
  auto table = new_result_table(make_run_context(nlohmann::json::parse(settings.dump()),
                                                 to_json(request.model.physics()), st.seed, threads));
  table["command"] = request.command;
  table["settings"] = settings;
  nlohmann::ordered_json recs = nlohmann::ordered_json::array();
  std::size_t evaluations = 0, trials = 0;
  for (std::size_t i = 0; i < defs.size(); ++i) {
    recs.push_back(record_json(defs[i], result.runs[i]));
    for (const RecordLevel& L : result.runs[i].levels)
      evaluations += L.outcome.optimization.evaluations + L.screen_evaluations,
          trials += L.outcome.trials_run + L.screen_trials;
  }
  table["records"] = recs;
  table["timing"] = {{"wall_time_s", wall}, {"evaluations", evaluations}, {"trials", trials}, {"threads", threads}};
  result.table = std::move(table);
  result.evaluations = evaluations;
  result.trials = trials;
  result.threads = threads;
  result.wall_time_s = wall;
  return result;
}

std::string records_summary(const nlohmann::ordered_json& table) {
  std::string out;
  for (const auto& r : table.value("records", nlohmann::ordered_json::array())) {
    const auto& v = r["ours"]["value"];
    const nlohmann::ordered_json thesis = r.value("thesis", nlohmann::ordered_json());
    const bool has_thesis = thesis.is_object() && thesis.contains("value") && !thesis["value"].is_null();
    out += r["id"].get<std::string>() + ": ours " + (v.is_null() ? std::string("none") : v.dump()) + " " +
           r.value("unit", std::string()) + " (thesis " + (has_thesis ? thesis["value"].dump() : std::string("none")) + "), " +
           std::to_string(r.value("levels", nlohmann::ordered_json::array()).size()) + " levels\n";
  }
  return out;
}

void write_records(const RecordsRequest& request, RecordsResult& result, const TrialContext& ctx,
                   const std::string& out_dir, const std::string& three_js_path) {
  make_out_folder(out_dir, "--out");
  if (!three_js_path.empty()) {
    make_out_subfolder(out_dir + "/replays", "--out");  // inside the output folder, which exists
    // The record's final trial, replayed (the kernel is deterministic: the same trial).
    nlohmann::ordered_json& recs = result.table["records"];
    for (std::size_t i = 0; i < request.defs.size(); ++i) {
      const RecordDef& d = request.defs[i];
      const RecordLevel* best = nullptr;
      for (const RecordLevel& L : result.runs[i].levels)
        if (L.passes) best = &L;
      if (!best || !recs[i]["record"].is_object()) continue;
      const ConditionOutcome& c = best->outcome.per_condition.front();
      const std::string file = "replays/records_" + d.id + ".html";
      write_trial_replay(out_dir + "/" + file, "walker records: " + d.title + " (" + request.command + ")", c.resolved,
                         ctx.gait, kReplayHz, three_js_path);
      recs[i]["record"]["replay"] = file;
    }
  }
  write_result_table(out_dir + "/records.json", result.table);
}

}  // namespace walker
