#include "experiments/studies/table_runner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "core/output_rank.hpp"
#include "experiments/studies/progress.hpp"
#include "experiments/studies/run_identity.hpp"
#include "search/result_table.hpp"
#include "search/scaling_fit.hpp"
#include "search/sweep_runner.hpp"
#include "search/trial_json.hpp"
#include "sim/measure_registry.hpp"
#include "sim/stand.hpp"
#include "sim/trial.hpp"
#include "core/math_constants.hpp"
#include "core/statistics.hpp"
#include "core/json_text.hpp"

namespace walker {

namespace {

using ojson = nlohmann::ordered_json;

struct Job {
  int spec = 0;
  int row = 0;
  int repeat = 0;
  int grid = -1;  // best_frequency: index into the frequency grid
  bool stand = false;
  TrialSetup setup;
  DofArray pose_rad{};
  double stand_seconds = 0.0;
};


// A number from a result detail; NaN when absent or null (a non-finite value).
double number_in(const nlohmann::json& detail, const std::string& key) {
  const auto it = detail.find(key);
  return it != detail.end() && it->is_number() ? it->get<double>() : kNaN;
}

// The detail fields the tables read from a job's result; a checkpoint record without one of
// them would leave a hole in its row (e.g. no walk time).
std::vector<std::string> detail_keys(bool stand) {
  std::vector<std::string> keys;
  if (stand) {
    keys = {"sum_force_N", "weight_N", "com_z_m"};
    for (int k = 0; k < 8; ++k) keys.push_back("S" + std::to_string(k));
    return keys;
  }
  const ojson fields = to_json(TrialResult{});  // named: items() of a temporary would dangle
  for (const auto& [key, v] : fields.items())
    if (key.size() < 7 || key.compare(key.size() - 7, 7, "_status") != 0) keys.push_back(key);
  return keys;
}

// Refuses a resumed record of jobs[k] that lacks a detail field (load_checkpoint names the line).
RecordCheck record_check(const std::vector<Job>& jobs) {
  return [&jobs, trial = detail_keys(false), stand = detail_keys(true)](std::size_t k, const Evaluation& e) {
    if (is_error(e) || k >= jobs.size()) return;
    if (!e.detail.is_object()) throw std::runtime_error("row " + std::to_string(k) + ": the result has no detail object");
    for (const std::string& key : jobs[k].stand ? stand : trial)
      if (!e.detail.contains(key))
        throw std::runtime_error("row " + std::to_string(k) + ": the result lacks \"" + key + "\"");
  };
}

std::vector<double> quick_grid(const std::vector<double>& g) {
  if (g.size() <= 3) return g;
  return {g.front(), g[g.size() / 2], g.back()};
}

Evaluation evaluate(const Job& job, const Hoap2Model& model, const std::shared_ptr<const LearnedGait>& gait) {
  Evaluation e;
  if (job.stand) {
    StandOptions so;
    so.seconds = job.stand_seconds;
    so.pose_rad = job.pose_rad;
    so.gravity_mps2 = job.setup.number("gravity_mps2");
    so.slope_rad = job.setup.number("slope_deg") * M_PI / 180.0;
    const StandResult r = run_stand(model, job.setup.physics(), so);
    ojson d;
    put_number(d, "sum_force_N", r.sum_force_N);
    for (int k = 0; k < 8; ++k) put_number(d, "S" + std::to_string(k), r.sole_force_N[k]);
    put_number(d, "weight_N", r.weight_N);
    put_number(d, "com_z_m", r.com_z_m);
    e.detail = plain_json(d);
    e.score = r.sum_force_N;
    e.status = r.finite ? "standing" : "diverged";
    return e;
  }
  const TrialResult r = run_trial(model, gait, job.setup);
  e.detail = plain_json(to_json(r));
  e.score = r.walk_time_s;
  e.status = to_string(r.status);
  return e;
}

// Walk time as the thesis reports it: a number, or "inf" when still walking at the end.
ojson walk_time_cell(const Evaluation& e) {
  if (e.status == "walking") return "inf";
  return e.detail.contains("walk_time_s") ? ojson(e.detail["walk_time_s"]) : ojson(nullptr);
}

double as_number(const nlohmann::json& v, double inf_value) {
  if (v.is_number()) return v.get<double>();
  if (v.is_string() && v.get<std::string>() == "inf") return inf_value;
  return kNaN;
}

// The best frequency for one gravity: among the speeds that walk the whole trial, the one with
// the smallest tilt (roll^2 + pitch^2 RMS); if none does, the longest walk. (REPORT.md.)
std::pair<double, int> best_frequency(const std::vector<double>& grid, const std::vector<const Evaluation*>& evals) {
  int best = -1;
  double best_key = -1e300;
  for (size_t i = 0; i < grid.size(); ++i) {
    const Evaluation& e = *evals[i];
    if (is_error(e)) continue;
    double key;
    if (e.status == "walking") {
      const double roll = number_in(e.detail, "tilt_roll_rms_rad"), pitch = number_in(e.detail, "tilt_pitch_rms_rad");
      key = 1e6 - (roll * roll + pitch * pitch);
    } else {
      key = e.score;
    }
    if (key > best_key) best_key = key, best = static_cast<int>(i);
  }
  return {best >= 0 ? grid[best] : kNaN, best};
}


// The row's values as the file wrote them: numbers, booleans, choice names.
ojson values_json(const SpecRow& row) {
  ojson out = ojson::object();
  for (const auto& [name, v] : row.values) {
    const Setting& s = *trial_registry()->find(name);
    if (s.kind == SettingKind::number) out[name] = v;
    else if (s.kind == SettingKind::flag) out[name] = v != 0.0;
    else out[name] = setting_value_text(s, v);
  }
  return out;
}

// One repeat's summary: enough for medians of any result field and for a replay.
ojson repeat_json(const Evaluation& e, double start_phase_rad, const std::string& measure) {
  ojson r;
  r["start_phase_rad"] = start_phase_rad;
  r["status"] = e.status;
  r["walk_time_s"] = walk_time_cell(e);
  for (const Measure& m : measure_registry())
    if (m.repeat_column && m.name != "walk_time_s")
      r[m.name] = e.detail.contains(m.name) ? ojson(e.detail[m.name]) : ojson(nullptr);
  if (e.detail.contains("fall_cause")) r["fall_cause"] = e.detail["fall_cause"];
  if (!r.contains(measure)) r[measure] = e.detail.contains(measure) ? ojson(e.detail[measure]) : ojson(nullptr);
  return r;
}

// Every job of a run, and the sweep row each is checkpointed under.
struct JobList {
  std::vector<Job> jobs;
  std::vector<ParamRow> rows;
  void add(Job job, ParamRow row) {
    jobs.push_back(std::move(job));
    rows.push_back(std::move(row));
  }
};

ParamRow job_row(int spec, int row) {
  ParamRow pr;
  pr.values = {{"spec", static_cast<double>(spec)}, {"row", static_cast<double>(row)}};
  return pr;
}

// 1. Every row (and grid point, and repeat) of every spec as jobs.
JobList flatten(const std::vector<ExperimentSpec>& specs, const std::vector<std::vector<double>>& grids,
                const TableRunOptions& o) {
  JobList list;
  for (size_t si = 0; si < specs.size(); ++si) {
    const ExperimentSpec& s = specs[si];
    const int repeats = repeats_for(s, o);
    for (size_t ri = 0; ri < s.rows.size(); ++ri) {
      Job job;
      job.spec = static_cast<int>(si);
      job.row = static_cast<int>(ri);
      job.setup = row_setup(s, ri, o.model);
      if (o.quick) job.setup.set("duration_s", std::min(job.setup.number("duration_s"), s.quick_duration_s));
      ParamRow pr = job_row(job.spec, job.row);
      for (const auto& v : s.rows[ri].values) pr.values.push_back(v);
      if (s.kind == SpecKind::stand) {
        job.stand = true;
        job.pose_rad = walk_crouch_pose();
        for (int d = 0; d < kDofCount; ++d)
          if (s.rows[ri].pose_set[d]) job.pose_rad[d] = s.rows[ri].pose_rad[d];
        job.stand_seconds = o.quick ? std::min(1.0, s.rows[ri].stand_seconds) : s.rows[ri].stand_seconds;
        list.add(job, pr);
      } else if (s.kind == SpecKind::best_frequency) {
        for (size_t gi = 0; gi < grids[si].size(); ++gi) {
          Job g = job;
          g.grid = static_cast<int>(gi);
          g.setup.set("speed", grids[si][gi]);
          ParamRow gp = pr;
          gp.values.push_back({"speed", grids[si][gi]});
          list.add(g, gp);
        }
      } else {
        for (int k = 0; k < repeats; ++k) {
          Job rj = job;
          rj.repeat = k;
          rj.setup.set("start_phase_rad", job.setup.number("start_phase_rad") + 2.0 * M_PI * k / repeats);
          ParamRow rp = pr;
          rp.values.push_back({"start_phase_rad", rj.setup.number("start_phase_rad")});
          list.add(rj, rp);
        }
      }
    }
  }
  return list;
}

// 2b. The trials rows whose start phases disagree, again at the phases 2 pi j / F of a finer
// grid that were not run yet.
JobList fragile_jobs(const std::vector<ExperimentSpec>& specs, const std::vector<Job>& jobs,
                     const std::vector<Evaluation>& results, const TableRunOptions& o) {
  std::map<std::pair<int, int>, std::pair<int, int>> seen;  // (spec, row) -> (walking, total)
  for (size_t k = 0; k < jobs.size(); ++k) {
    if (specs[jobs[k].spec].kind != SpecKind::trials) continue;
    auto& c = seen[{jobs[k].spec, jobs[k].row}];
    c.first += results[k].status == "walking" ? 1 : 0;
    ++c.second;
  }
  JobList extra;
  for (const auto& [key, c] : seen) {
    const int repeats = repeats_for(specs[key.first], o), F = o.fragile_repeats;
    if (c.first == 0 || c.first == c.second || F <= repeats) continue;
    TrialSetup base = row_setup(specs[key.first], key.second, o.model);
    if (o.quick) base.set("duration_s", std::min(base.number("duration_s"), specs[key.first].quick_duration_s));
    const double phase0 = base.number("start_phase_rad");
    for (int j = 0; j < F; ++j) {
      if ((j * repeats) % F == 0) continue;  // 2 pi j / F is one of the phases already run
      Job x;
      x.spec = key.first;
      x.row = key.second;
      x.repeat = repeats + j;
      x.setup = base;
      x.setup.set("start_phase_rad", phase0 + 2.0 * M_PI * j / F);
      ParamRow pr = job_row(key.first, key.second);
      pr.values.push_back({"start_phase_rad", x.setup.number("start_phase_rad")});
      extra.add(std::move(x), std::move(pr));
    }
  }
  return extra;
}

// A best_frequency row: every grid speed's outcome and the best of them.
void fill_best_frequency_row(ojson& r, ojson& ours_value, const std::vector<double>& grid,
                             const std::vector<size_t>& ks, const std::vector<Evaluation>& results) {
  std::vector<const Evaluation*> evals;
  for (size_t k : ks) evals.push_back(&results[k]);
  const auto [best, best_i] = best_frequency(grid, evals);
  ours_value = best_i >= 0 ? ojson(best) : ojson(nullptr);
  ojson sweep = ojson::array();
  for (size_t gi = 0; gi < grid.size(); ++gi) {
    const Evaluation& e = *evals[gi];
    sweep.push_back({{"speed", grid[gi]}, {"status", e.status}, {"walk_time_s", walk_time_cell(e)},
                     {"tilt_roll_rms_rad", number_or_null(number_in(e.detail, "tilt_roll_rms_rad"))},
                     {"tilt_pitch_rms_rad", number_or_null(number_in(e.detail, "tilt_pitch_rms_rad"))},
                     {"distance_m", number_or_null(number_in(e.detail, "distance_m"))}});
  }
  r["sweep"] = sweep;
  r["status"] = best_i >= 0 ? evals[best_i]->status : "none";
}

// A trials row: the median of the measure over the start phases ("inf" when the median trial
// walks on), the share that walk on, and each repeat.
void fill_trials_row(ojson& r, ojson& ours_value, const ExperimentSpec& s, double trial_duration,
                     const std::vector<size_t>& ks, const std::vector<Job>& jobs, const std::vector<Evaluation>& results) {
  std::vector<double> values;
  int on = 0;
  ojson reps = ojson::array();
  for (size_t k : ks) {
    const Evaluation& e = results[k];
    const bool walking = e.status == "walking";
    on += walking ? 1 : 0;
    reps.push_back(repeat_json(e, jobs[k].setup.number("start_phase_rad"), s.measure));
    const double v = s.measure == "walk_time_s" ? (walking ? trial_duration : e.score) : number_in(e.detail, s.measure);
    if (std::isfinite(v)) values.push_back(v);
  }
  const Evaluation& e0 = results[ks.at(0)];
  r["status"] = on * 2 > static_cast<int>(ks.size()) ? "walking" : e0.status == "walking" ? "fell" : e0.status;
  r["walks_on_share"] = static_cast<double>(on) / static_cast<double>(ks.size());
  r["repeats"] = reps;
  r["result"] = e0.detail;
  if (!values.empty()) {
    const double m = median(values);
    if (s.measure == "walk_time_s" && m >= trial_duration) ours_value = "inf";
    else ours_value = m;
  }
}

// The thesis's value beside ours, and what the table's agreement is computed from.
struct Agreement {
  std::vector<double> ours_v, thesis_v;
  int both_walk_on_known = 0, agree_walk_on = 0;

  void compare(ojson& r, const nlohmann::json& thesis_value, const ojson& ours_value, const std::string& measure,
               double trial_duration) {
    r["compare"] = {{"thesis", thesis_value}, {"ours", ours_value}};
    if (measure == "walk_time_s" && (thesis_value.is_number() || thesis_value.is_string())) {
      const bool thesis_on = thesis_value.is_string();
      const bool ours_on = ours_value.is_string();
      ++both_walk_on_known;
      agree_walk_on += thesis_on == ours_on ? 1 : 0;
      r["compare"]["agree_walks_on"] = thesis_on == ours_on;
      // Ranks: "inf" as the trial length, which is above every fall.
      thesis_v.push_back(as_number(thesis_value, 60.0));
      ours_v.push_back(as_number(plain_json(ours_value), trial_duration));
    } else {
      const double tv = as_number(thesis_value, kNaN);
      const double ov = as_number(plain_json(ours_value), kNaN);
      if (std::isfinite(tv) && std::isfinite(ov)) {
        thesis_v.push_back(tv);
        ours_v.push_back(ov);
        if (tv != 0.0) r["compare"]["ratio"] = ov / tv;
      }
    }
  }

  ojson to_json() const {
    ojson agreement;
    if (both_walk_on_known > 0) {
      agreement["walks_on_agreement_share"] = static_cast<double>(agree_walk_on) / both_walk_on_known;
      agreement["rows_compared"] = both_walk_on_known;
    }
    if (thesis_v.size() >= 3) {
      put_number(agreement, "rank_correlation", spearman(ours_v, thesis_v));
    } else {
      agreement["rank_correlation"] = nullptr;
      agreement["rank_correlation_status"] = "fewer than 3 rows";
    }
    return agreement;
  }
};

// 3. One spec's table: its rows, ours beside the thesis's.
ojson table_json(const ExperimentSpec& s, const nlohmann::json& thesis_tables, const std::vector<double>& grid,
                 const std::vector<std::vector<size_t>>& jobs_of_row, const std::vector<Job>& jobs,
                 const std::vector<Evaluation>& results, const TableRunOptions& o) {
  const nlohmann::json* thesis = nullptr;
  for (const auto& t : thesis_tables)
    if (!s.thesis_table.empty() && t.at("id") == s.thesis_table) thesis = &t;
  ojson table;
  table["id"] = s.id;
  table["title"] = s.title;
  table["section"] = thesis ? thesis->value("section", "") : "";
  table["kind"] = to_string(s.kind);
  table["about"] = s.about;
  table["assumptions"] = s.assumptions;
  table["measure"] = s.measure;
  if (!s.thesis_table.empty()) table["thesis"] = {{"table", s.thesis_table}, {"key", s.thesis_key}};
  table["quick"] = o.quick;
  table["repeats"] = s.kind == SpecKind::trials ? repeats_for(s, o) : 1;
  table["swept"] = s.swept;
  if (!s.figure.is_null()) table["figure"] = s.figure;  // the spec's choice of axes, for the figure
  table["base"] = s.base;
  ojson out_rows = ojson::array();
  Agreement agreement;
  for (size_t ri = 0; ri < s.rows.size(); ++ri) {
    const SpecRow& row = s.rows[ri];
    const std::vector<size_t>& ks = jobs_of_row[ri];
    const Job& first = jobs[ks.at(0)];
    ojson r;
    r["row"] = ri;
    r["label"] = row.label;
    r["values"] = values_json(row);
    // The exact setup of the row's first trial: walker run --config <table>#/rows/<i>/setup
    // (the other repeats differ only in start_phase_rad, listed in "repeats").
    r["setup"] = first.setup.to_json();
    const nlohmann::json thesis_row = thesis && ri < thesis->at("rows").size() ? thesis->at("rows")[ri] : nlohmann::json();
    if (thesis) r["thesis"] = thesis_row;
    const nlohmann::json thesis_value = !row.thesis_value.is_null() ? row.thesis_value
                                        : thesis_row.is_object() && thesis_row.contains(s.thesis_key) ? thesis_row[s.thesis_key]
                                                                                                     : nlohmann::json();
    ojson ours_value;
    const double trial_duration = first.setup.number("duration_s");
    r["trial_duration_s"] = trial_duration;
    if (s.kind == SpecKind::best_frequency) {
      fill_best_frequency_row(r, ours_value, grid, ks, results);
    } else if (s.kind == SpecKind::stand) {
      const Evaluation& e = results[ks.at(0)];
      r["status"] = e.status;
      r["result"] = e.detail;
      if (e.detail.contains(s.measure)) ours_value = e.detail[s.measure];
    } else {
      fill_trials_row(r, ours_value, s, trial_duration, ks, jobs, results);
    }
    agreement.compare(r, thesis_value, ours_value, s.measure, trial_duration);
    out_rows.push_back(r);
  }
  table["rows"] = out_rows;
  table["agreement"] = agreement.to_json();
  return table;
}

}  // namespace

std::vector<std::string> idle_model_settings(const std::vector<ExperimentSpec>& specs, const TrialSetup& model) {
  std::vector<TrialSetup> rows;
  for (const ExperimentSpec& s : specs)
    for (size_t i = 0; i < s.rows.size(); ++i) rows.push_back(row_setup(s, i, model));
  std::vector<std::string> idle;
  for (const Setting& st : model.registry().settings()) {
    if (!model.is_explicit(st.name)) continue;
    if (std::none_of(rows.begin(), rows.end(), [&](const TrialSetup& r) { return r.in_effect(st.name); }))
      idle.push_back(st.name);
  }
  return idle;
}

int repeats_for(const ExperimentSpec& spec, const TableRunOptions& o) {
  if (o.repeats > 0) return o.repeats;
  if (o.quick) return 1;
  return spec.repeats > 0 ? spec.repeats : 3;
}

TableRunOutput run_tables(const std::vector<ExperimentSpec>& specs, const nlohmann::json& thesis_tables,
                          std::shared_ptr<const LearnedGait> gait, const TableRunOptions& o) {
  std::vector<std::vector<double>> grids(specs.size());
  for (size_t si = 0; si < specs.size(); ++si)
    grids[si] = o.quick ? quick_grid(specs[si].frequency_grid) : specs[si].frequency_grid;
  JobList list = flatten(specs, grids, o);
  std::vector<Job>& jobs = list.jobs;

  // 2. Evaluate in parallel (deterministic results, checkpointed).
  nlohmann::json spec_id = nlohmann::json::array();
  for (const auto& s : specs) spec_id.push_back(s.source);
  std::vector<const TrialSetup*> setups;
  for (const Job& j : jobs) setups.push_back(&j.setup);
  RunOptions ro;
  ro.threads = o.threads;
  ro.checkpoint_path = o.checkpoint_path;
  ro.resume = o.resume;
  ro.overwrite = true;
  ro.shard = o.shard;
  ro.spec = {{"specs", spec_id}, {"quick", o.quick}};
  ro.identity = run_identity(*gait, setups);
  ro.check_record = record_check(jobs);
  std::unique_ptr<Progress> progress;
  if (o.show_progress) {
    progress = std::make_unique<Progress>(o.progress_label, jobs.size());
    ro.progress = [&](std::size_t, const Evaluation&, std::size_t, std::size_t) { progress->tick(); };
  }
  const Hoap2Model& model = hoap2_model();
  const EvaluateFn fn = [&](const ParamRow&, std::size_t k) { return evaluate(jobs[k], model, gait); };
  const RunResult run = run_rows(list.rows, fn, ro);
  if (progress) progress->finish();
  std::vector<Evaluation> results = run.results;
  std::size_t evaluated = run.evaluated, resumed = run.resumed;
  std::vector<std::string> warnings = run.warnings;

  // 2b. Fragile rows again, with a checkpoint of their own.
  JobList extra = o.fragile_repeats > 0 ? fragile_jobs(specs, jobs, results, o) : JobList{};
  if (!extra.jobs.empty()) {
    std::vector<const TrialSetup*> extra_setups;
    for (const Job& j : extra.jobs) extra_setups.push_back(&j.setup);
    RunOptions eo = ro;
    eo.checkpoint_path = o.checkpoint_path.empty() ? "" : o.checkpoint_path + ".fragile";
    eo.identity = run_identity(*gait, extra_setups);
    eo.check_record = record_check(extra.jobs);
    eo.progress = nullptr;
    const EvaluateFn efn = [&](const ParamRow&, std::size_t k) { return evaluate(extra.jobs[k], model, gait); };
    const RunResult more = run_rows(extra.rows, efn, eo);
    for (size_t k = 0; k < extra.jobs.size(); ++k) {
      jobs.push_back(std::move(extra.jobs[k]));
      results.push_back(more.results[k]);
    }
    evaluated += more.evaluated;
    resumed += more.resumed;
    warnings.insert(warnings.end(), more.warnings.begin(), more.warnings.end());
    if (!eo.checkpoint_path.empty() && !o.keep_checkpoints && this_process_writes()) std::remove(eo.checkpoint_path.c_str());  // complete: not needed again
  }

  // 3. One table per spec: thesis row beside ours.
  TableRunOutput out;
  out.jobs = jobs.size();
  out.evaluated = evaluated;
  out.resumed = resumed;
  out.warnings = warnings;
  out.identity = ro.identity;
  out.wall_time_s = run.wall_time_s;
  std::vector<std::vector<std::vector<size_t>>> by_row(specs.size());
  for (size_t si = 0; si < specs.size(); ++si) by_row[si].resize(specs[si].rows.size());
  for (size_t k = 0; k < jobs.size(); ++k) by_row[jobs[k].spec][jobs[k].row].push_back(k);
  for (size_t si = 0; si < specs.size(); ++si)
    out.tables.push_back(table_json(specs[si], thesis_tables, grids[si], by_row[si], jobs, results, o));
  return out;
}

}  // namespace walker
