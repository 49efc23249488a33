#include "experiments/studies/gain_objective.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

#include "core/number_format.hpp"
#include "search/distributed.hpp"
#include "search/parallel_evaluate.hpp"
#include "search/result_table.hpp"
#include "search/trial_json.hpp"
#include "sim/condition.hpp"
#include "sim/hoap2_model.hpp"
#include "sim/measure_registry.hpp"
#include "core/math_constants.hpp"
#include "core/json_text.hpp"

namespace walker {

namespace {


std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string item;
  std::stringstream ss(s);
  while (std::getline(ss, item, sep)) out.push_back(item);
  if (!s.empty() && s.back() == sep) out.push_back("");
  return out;
}


}  // namespace

std::string to_string(ScoreGoal g) { return g == ScoreGoal::tight_turn ? "tight_turn" : "walk"; }

ScoreGoal score_goal_from_string(const std::string& s) {
  if (s == "walk") return ScoreGoal::walk;
  if (s == "tight_turn") return ScoreGoal::tight_turn;
  throw std::invalid_argument("unknown goal '" + s + "' (expected walk or tight_turn)");
}

ScoreParts score_parts(const TrialResult& r, const Condition& c, const ScoreSettings& s) {
  ScoreParts p;
  if (r.status == TrialStatus::diverged || !(c.duration_s > 0.0)) return p;  // no usable walk
  const ScoreWeights& w = s.weights;
  const double T = c.duration_s;
  p.survival = std::isfinite(r.walk_time_s) ? std::clamp(r.walk_time_s / T, 0.0, 1.0) : 0.0;
  const double forward = c.backwards ? -r.distance_m : r.distance_m;
  p.progress = std::isfinite(forward) ? std::clamp(forward / (T * w.v_ref_mps), 0.0, 1.0) : 0.0;
  const double tilt = std::hypot(r.tilt_roll_rms_rad, r.tilt_pitch_rms_rad);
  p.regularity = std::isfinite(tilt) ? 1.0 / (1.0 + (tilt / w.tilt_ref_rad) * (tilt / w.tilt_ref_rad)) : 0.0;
  const bool walked = r.status == TrialStatus::walking;
  if (walked && std::isfinite(r.turn_radius_m) && r.turn_radius_m > 0.0)
    p.turn = w.turn_ref_m / (w.turn_ref_m + r.turn_radius_m);
  if (s.goal == ScoreGoal::walk)
    p.score = p.survival + w.distance * p.progress + w.regularity * p.survival * p.regularity;
  else
    p.score = p.survival + w.regularity * p.survival * p.regularity + w.turn * p.turn;
  return p;
}

double max_gain_score(const ScoreSettings& s) {
  const ScoreWeights& w = s.weights;
  return s.goal == ScoreGoal::walk ? 1.0 + w.distance + w.regularity : 1.0 + w.regularity + w.turn;
}

std::string score_formula(const ScoreSettings& s) {
  const ScoreWeights& w = s.weights;
  const std::string S = "S = walk_time_s/duration_s";
  const std::string R = "R = 1/(1 + (hypot(roll_rms, pitch_rms)/" + significant_text(w.tilt_ref_rad, 6) + " rad)^2)";
  if (s.goal == ScoreGoal::walk)
    return "score = S + " + significant_text(w.distance, 6) + " P + " + significant_text(w.regularity, 6) + " S R; " + S +
           ", P = clamp(forward distance/(duration_s x " + significant_text(w.v_ref_mps, 6) + " m/s), 0, 1), " + R +
           "; diverged = 0";
  return "score = S + " + significant_text(w.regularity, 6) + " S R + " + significant_text(w.turn, 6) + " [walked all of duration_s] " +
         significant_text(w.turn_ref_m, 6) + "/(" + significant_text(w.turn_ref_m, 6) + " + turn_radius_m); " + S + ", " + R +
         "; no radius (|heading| <= 1 rad) = no turn term; diverged = 0";
}

nlohmann::ordered_json to_json(const ScoreSettings& s) {
  nlohmann::ordered_json j;
  j["goal"] = to_string(s.goal);
  j["formula"] = score_formula(s);
  j["w_distance"] = s.weights.distance;
  j["w_regularity"] = s.weights.regularity;
  j["w_turn"] = s.weights.turn;
  j["v_ref_mps"] = s.weights.v_ref_mps;
  j["tilt_ref_rad"] = s.weights.tilt_ref_rad;
  j["turn_ref_m"] = s.weights.turn_ref_m;
  return j;
}

bool is_searchable_name(const std::string& name, double* min_value, double* max_value) {
  auto give = [&](double lo, double hi) {
    if (min_value) *min_value = lo;
    if (max_value) *max_value = hi;
    return true;
  };
  const Setting* s = trial_registry()->find(name);
  if (!s || s->kind != SettingKind::number || s->integer || name == "duration_s") return false;
  return give(s->min_value, s->max_value);
}

ParameterSpace parse_search_space(const std::string& text) {
  std::vector<Dimension> dims;
  std::set<std::string> seen;
  if (text.empty()) throw std::invalid_argument("the search space is empty");
  for (const std::string& item : split(text, ',')) {
    auto fail = [&](const std::string& why) { throw std::invalid_argument("item '" + item + "': " + why); };
    const std::vector<std::string> f = split(item, ':');
    if (f.size() != 3 && f.size() != 4) fail("expected name:lower:upper[:log|linear]");
    Dimension d;
    d.name = f[0];
    double lo_allowed = 0.0, hi_allowed = 0.0;
    if (!is_searchable_name(d.name, &lo_allowed, &hi_allowed))
      fail("unknown name '" + d.name + "' (a number setting of walker run --help other than duration_s)");
    if (!parse_decimal(f[1], d.lower)) fail("lower bound '" + f[1] + "' is not a finite decimal number");
    if (!parse_decimal(f[2], d.upper)) fail("upper bound '" + f[2] + "' is not a finite decimal number");
    if (f.size() == 4) {
      try {
        d.scale = scale_from_string(f[3]);
      } catch (const std::invalid_argument& e) {
        fail(e.what());
      }
    }
    if (!(d.lower < d.upper)) fail("lower must be below upper");
    if (d.lower < lo_allowed || d.upper > hi_allowed)
      fail("bounds outside the allowed range [" + significant_text(lo_allowed, 6) + ", " + significant_text(hi_allowed, 6) + "]");
    if (d.scale == Scale::log && !(d.lower > 0.0)) fail("a log scale needs lower > 0");
    if (!seen.insert(d.name).second) fail("'" + d.name + "' appears twice");
    dims.push_back(d);
  }
  return ParameterSpace(dims);
}

std::vector<double> parse_number_list(const std::string& text) {
  std::vector<double> out;
  if (text.empty()) return out;
  for (const std::string& item : split(text, ',')) {
    double v = 0.0;
    if (!parse_decimal(item, v)) throw std::invalid_argument("'" + item + "' is not a finite decimal number");
    // The same value twice would run the same trials twice and weigh them double.
    if (std::find(out.begin(), out.end(), v) != out.end()) throw std::invalid_argument("'" + item + "' given twice");
    out.push_back(v);
  }
  return out;
}

TrialSetup setup_with(const TrialSetup& base, const ParamRow& values) {
  TrialSetup s = base;
  for (const auto& [name, v] : values.values) s.set(name, v);
  return s;
}

EvaluateFn make_trial_objective(TrialSetup base, ScoreSettings score, TrialContext context) {
  if (!context.gait) throw std::invalid_argument("trial objective: no gait");
  return [base = std::move(base), score, context = std::move(context)](const ParamRow& row, std::size_t) {
    const TrialSetup s = setup_with(base, row);
    const TrialResult r = run_trial(hoap2_model(), context.gait, s);
    Evaluation e;
    e.score = gain_score(r, s.condition(), score);
    e.status = to_string(r.status);
    nlohmann::json d;
    put_number(d, "walk_time_s", r.walk_time_s);
    put_number(d, "distance_m", r.distance_m);
    put_number(d, "tilt_rms_rad", std::hypot(r.tilt_roll_rms_rad, r.tilt_pitch_rms_rad));
    put_number(d, "turn_radius_m", r.turn_radius_m);
    d["fall_cause"] = r.fall_cause;
    e.detail = std::move(d);
    return e;
  };
}

EvaluateFn make_gain_objective(const TrialSetup& base, const std::vector<ParamRow>& conditions,
                               const ScoreSettings& score, Aggregate aggregate, const TrialContext& context,
                               int threads) {
  MultiConditionOptions m;
  m.aggregate = aggregate;
  m.threads = threads;
  m.good_status = to_string(TrialStatus::walking);
  return make_multi_condition_objective(make_trial_objective(base, score, context), conditions, m);
}

std::vector<ParamRow> condition_product(const std::vector<std::pair<std::string, std::vector<double>>>& lists) {
  std::vector<ParamRow> rows(1);
  for (const auto& [name, values] : lists) {
    if (values.empty()) continue;
    std::vector<ParamRow> next;
    for (const ParamRow& r : rows)
      for (double v : values) {
        ParamRow n = r;
        n.values.push_back({name, v});
        next.push_back(std::move(n));
      }
    rows = std::move(next);
  }
  return rows;
}

// A TrialResult through the MPI layer and back, exactly: every measure the kernel fills
// (sim/measure_registry.hpp) as JSON (shortest round trip; NaN as null), the rest as they are.
// No recording (run_trials records none).
nlohmann::json trial_to_wire(const TrialResult& r) {
  nlohmann::json j = {{"status", static_cast<int>(r.status)}, {"fall_cause", r.fall_cause},
                      {"steps_taken", r.steps_taken}, {"physics_steps", r.physics_steps}};
  for (const Measure& m : measure_registry())
    if (m.field) j[m.name] = std::isnan(r.*m.field) ? nlohmann::json() : nlohmann::json(r.*m.field);
  return j;
}

TrialResult trial_from_wire(const nlohmann::json& j) {
  TrialResult r;
  r.status = static_cast<TrialStatus>(j.at("status").get<int>());
  r.fall_cause = j.at("fall_cause").get<std::string>();
  for (const Measure& m : measure_registry())
    if (m.field) r.*m.field = j.at(m.name).is_null() ? std::nan("") : j.at(m.name).get<double>();
  r.steps_taken = j.at("steps_taken").get<int>();
  r.physics_steps = j.at("physics_steps").get<long>();
  return r;
}


std::vector<TrialResult> run_trials(const std::vector<TrialSetup>& setups, const TrialContext& context,
                                    int threads, const std::function<void(std::size_t)>& on_done) {
  if (distributed_active() && !inside_distributed_row() && !omp_in_parallel()) {
    // Under mpirun the finalists and re-evaluations spread over the ranks like any batch.
    std::vector<ParamRow> rows(setups.size());
    const EvaluateFn fn = [&](const ParamRow&, std::size_t i) {
      Evaluation e;
      e.score = 0.0;
      e.detail = trial_to_wire(run_trial(hoap2_model(), context.gait, setups[i]));
      return e;
    };
    const std::vector<Evaluation> results = parallel_evaluate(rows, fn, ParallelOptions{threads, nullptr});
    std::vector<TrialResult> out;
    for (const Evaluation& e : results) {
      if (is_error(e)) throw std::runtime_error(e.status.substr(std::min<std::size_t>(7, e.status.size())));
      out.push_back(trial_from_wire(e.detail));
    }
    if (on_done) on_done(out.size());
    return out;
  }
  std::vector<TrialResult> out(setups.size());
  std::exception_ptr failure;
  const int n = resolve_thread_count(threads);
#pragma omp parallel for schedule(dynamic, 1) num_threads(n)
  for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(setups.size()); ++i) {
    try {
      const TrialSetup& s = setups[static_cast<std::size_t>(i)];
      out[static_cast<std::size_t>(i)] = run_trial(hoap2_model(), context.gait, s);
      if (on_done) on_done(1);
    } catch (...) {
#pragma omp critical(walker_run_trials)
      if (!failure) failure = std::current_exception();
    }
  }
  if (failure) std::rethrow_exception(failure);
  return out;
}

namespace {

void validate_spec(const GainSearchSpec& spec) {
  if (spec.conditions.empty()) throw std::invalid_argument("gain search: no conditions");
  if (!(spec.search_duration_s > 0.0) || !(spec.final_duration_s > 0.0))
    throw std::invalid_argument("gain search: durations must be > 0");
  for (const ParamRow& c : spec.conditions)
    for (const auto& [name, v] : c.values) {
      const Setting* cs = trial_registry()->find(name);
      if (!cs || cs->section != "condition" || name == "duration_s")
        throw std::invalid_argument("gain search: '" + name + "' is not a condition value");
      for (const Dimension& d : spec.space.dimensions())
        if (d.name == name) throw std::invalid_argument("'" + name + "' is both searched and set by a condition");
    }
}

ParamRow condition_without_phase(const ParamRow& c) {
  ParamRow r;
  for (const auto& nv : c.values)
    if (nv.first != "start_phase_rad") r.values.push_back(nv);
  return r;
}

// The conditions that differ in more than their start phase: each is re-evaluated once.
std::size_t condition_groups(const std::vector<ParamRow>& conditions) {
  std::vector<ParamRow> seen;
  for (const ParamRow& c : conditions) {
    const ParamRow g = condition_without_phase(c);
    if (std::find(seen.begin(), seen.end(), g) == seen.end()) seen.push_back(g);
  }
  return seen.size();
}

void report_trials(const GainSearchSpec& spec, std::size_t n) {
  if (spec.on_trials && n > 0) spec.on_trials(n);
}

// Steps 2 and 3 of a gain search: out.finalists (params, history index, search score) are
// run at the final duration; the winner is re-evaluated at the check phases.
void finish_gain_search(const GainSearchSpec& spec, const TrialContext& context, bool check_only_if_walks,
                        GainSearchOutcome& out) {
  TrialSetup final_base = spec.base;
  final_base.set("duration_s", spec.final_duration_s);
  const std::size_t K = spec.conditions.size(), P = spec.check_phases_rad.size();
  std::vector<TrialSetup> setups;
  for (const Finalist& f : out.finalists)
    for (const ParamRow& c : spec.conditions) setups.push_back(setup_with(setup_with(final_base, f.params), c));
  const std::vector<TrialResult> finals = run_trials(setups, context, spec.optimizer.threads, spec.on_trials);
  // Fewer distinct points than finalists asked for: their planned trials are done too.
  const std::size_t planned_finals = std::max<std::size_t>(spec.finalists, 1) * K;
  report_trials(spec, planned_finals > setups.size() ? planned_finals - setups.size() : 0);
  out.trials_run += finals.size();
  for (std::size_t fi = 0; fi < out.finalists.size(); ++fi) {
    Finalist& f = out.finalists[fi];
    double sum = 0.0, worst = 0.0;
    for (std::size_t k = 0; k < K; ++k) {
      const TrialResult& r = finals[fi * K + k];
      const double sc = gain_score(r, setups[fi * K + k].condition(), spec.score);
      f.final_trials.push_back(r);
      sum += sc;
      worst = k == 0 ? sc : std::min(worst, sc);
    }
    f.final_score = spec.aggregate == Aggregate::mean ? sum / static_cast<double>(K) : worst;
    if (f.final_score > out.finalists[out.winner].final_score) out.winner = fi;
  }
  const Finalist& w = out.finalists[out.winner];
  out.best = w.params;
  out.best_search_score = w.search_score;
  out.best_final_score = w.final_score;
  const TrialSetup best_setup = setup_with(final_base, w.params);
  out.best_setup = best_setup;
  bool winner_walks = true;
  for (const TrialResult& r : w.final_trials) winner_walks = winner_walks && r.status == TrialStatus::walking;

  // --- 3. Re-evaluation of the winner at other start phases (not used to choose it), once
  // per group of conditions that differ in more than their start phase.
  const auto without_phase = condition_without_phase;
  std::vector<std::size_t> group_first;  // the first condition of each group
  std::vector<bool> checked_here(K, false);
  for (std::size_t k = 0; k < K; ++k) {
    bool seen = false;
    for (std::size_t f : group_first) seen = seen || without_phase(spec.conditions[f]) == without_phase(spec.conditions[k]);
    if (!seen) group_first.push_back(k), checked_here[k] = true;
  }
  const bool check = winner_walks || !check_only_if_walks;
  std::vector<TrialSetup> checks;
  if (check)
    for (std::size_t k : group_first)
      for (double ph : spec.check_phases_rad) {
        TrialSetup s = setup_with(best_setup, spec.conditions[k]);
        s.set("start_phase_rad", ph);
        checks.push_back(s);
      }
  const std::vector<TrialResult> checked = run_trials(checks, context, spec.optimizer.threads, spec.on_trials);
  report_trials(spec, check ? 0 : group_first.size() * P);
  out.trials_run += checked.size();
  out.final_walks = true;
  std::size_t next = 0;  // into `checked`
  for (std::size_t k = 0; k < K; ++k) {
    ConditionOutcome co;
    co.condition = spec.conditions[k];
    co.check_condition = without_phase(spec.conditions[k]);
    co.resolved = setups[out.winner * K + k];
    co.final_trial = w.final_trials[k];
    co.final_score = gain_score(co.final_trial, co.resolved.condition(), spec.score);
    out.final_walks = out.final_walks && co.final_trial.status == TrialStatus::walking;
    if (checked_here[k] && check)
      for (std::size_t p = 0; p < P; ++p, ++next) {
        const TrialResult& r = checked[next];
        co.phase_trials.push_back(r);
        co.phase_scores.push_back(gain_score(r, checks[next].condition(), spec.score));
        out.phase_walks += r.status == TrialStatus::walking ? 1 : 0;
        ++out.phase_trial_count;
      }
    out.per_condition.push_back(std::move(co));
  }
}

}  // namespace

GainSearchOutcome run_gain_search(const GainSearchSpec& spec, const TrialContext& context) {
  const auto t0 = std::chrono::steady_clock::now();
  validate_spec(spec);

  GainSearchOutcome out;
  // --- 1. The search, at the (cheaper) search duration.
  TrialSetup search_base = spec.base;
  search_base.set("duration_s", spec.search_duration_s);
  OptimizerOptions optimizer = spec.optimizer;
  if (spec.on_trials) {
    const std::size_t K = spec.conditions.size();
    optimizer.on_evaluation = [&spec, K, user = spec.optimizer.on_evaluation](const HistoryEntry& h) {
      if (user) user(h);
      spec.on_trials(K);
    };
  }
  if (spec.early_stop) {
    MultiConditionOptions m;
    m.aggregate = spec.aggregate;
    m.threads = spec.optimizer.threads;
    m.good_status = to_string(TrialStatus::walking);
    m.max_condition_score = max_gain_score(spec.score);
    m.min_condition_score = 0.0;
    const BoundedEvaluateFn objective = make_bounded_multi_condition_objective(
        make_trial_objective(search_base, spec.score, context), spec.conditions, m);
    out.optimization = optimize(spec.space, objective, optimizer);
  } else {
    const EvaluateFn objective =
        make_gain_objective(search_base, spec.conditions, spec.score, spec.aggregate, context, spec.optimizer.threads);
    out.optimization = optimize(spec.space, objective, optimizer);
  }
  const OptimizationResult& opt = out.optimization;
  // A search that ends before its budget: the evaluations it did not need are done too.
  const std::size_t budget = spec.optimizer.budget;
  if (opt.history.size() < budget) report_trials(spec, (budget - opt.history.size()) * spec.conditions.size());
  // Trials that ran: a stopped evaluation skipped the conditions it marks "not run".
  for (const HistoryEntry& h : opt.history) {
    std::size_t ran = spec.conditions.size();
    if (h.detail.is_object() && h.detail.contains("conditions"))
      for (const auto& c : h.detail.at("conditions")) ran -= c.value("status", std::string()) == "not run" ? 1 : 0;
    out.trials_run += ran;
  }

  // --- 2. Finalists: the best distinct points, re-run at the final duration.
  std::vector<std::size_t> order(opt.history.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  auto rank = [&](std::size_t i) {
    const HistoryEntry& h = opt.history[i];
    return is_usable(h.score, h.status) ? h.score : -std::numeric_limits<double>::infinity();
  };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return rank(a) > rank(b); });
  for (std::size_t i : order) {
    if (out.finalists.size() >= std::max<std::size_t>(spec.finalists, 1)) break;
    const HistoryEntry& h = opt.history[i];
    bool dup = false;
    for (const Finalist& f : out.finalists) dup = dup || f.params == h.params;
    if (dup) continue;
    Finalist f;
    f.params = h.params;
    f.history_index = h.index;
    f.search_score = h.score;
    out.finalists.push_back(std::move(f));
  }
  finish_gain_search(spec, context, false, out);
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

std::size_t planned_trials(const GainSearchSpec& spec) {
  const std::size_t K = spec.conditions.size();
  return spec.optimizer.budget * K + std::max<std::size_t>(spec.finalists, 1) * K +
         condition_groups(spec.conditions) * spec.check_phases_rad.size();
}

GainSearchOutcome evaluate_candidates(const GainSearchSpec& spec, const std::vector<ParamRow>& candidates,
                                      const TrialContext& context, bool check_only_if_walks) {
  const auto t0 = std::chrono::steady_clock::now();
  validate_spec(spec);
  if (candidates.empty()) throw std::invalid_argument("evaluate_candidates: no candidates");
  GainSearchOutcome out;
  for (const ParamRow& c : candidates) {
    spec.space.check_row(c);
    Finalist f;
    f.params = c;
    f.search_score = kNaN;  // not searched
    out.finalists.push_back(std::move(f));
  }
  finish_gain_search(spec, context, check_only_if_walks, out);
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

nlohmann::ordered_json trial_summary(const TrialResult& r) {
  nlohmann::ordered_json j;
  j["status"] = to_string(r.status);
  put_number(j, "walk_time_s", r.walk_time_s);
  put_number(j, "distance_m", r.distance_m);
  put_number(j, "turn_radius_m", r.turn_radius_m);
  put_number(j, "tilt_roll_rms_rad", r.tilt_roll_rms_rad);
  put_number(j, "tilt_pitch_rms_rad", r.tilt_pitch_rms_rad);
  if (r.status == TrialStatus::fell) j["fall_cause"] = r.fall_cause;
  return j;
}

nlohmann::ordered_json history_json(const OptimizationResult& r) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (const HistoryEntry& h : r.history) {
    nlohmann::ordered_json e;
    e["index"] = h.index;
    e["phase"] = h.phase;
    e["local_start"] = h.local_start;
    e["params"] = h.params.to_json();
    put_number(e, "score", h.score);
    e["status"] = h.status;
    nlohmann::ordered_json walk = nlohmann::ordered_json::array();
    if (h.detail.is_object() && h.detail.contains("conditions"))
      for (const auto& c : h.detail.at("conditions")) {
        const auto& d = c.value("detail", nlohmann::json());
        walk.push_back(d.is_object() && d.contains("walk_time_s") ? nlohmann::ordered_json(d.at("walk_time_s"))
                                                                   : nlohmann::ordered_json(nullptr));
      }
    e["walk_time_s"] = std::move(walk);
    rows.push_back(std::move(e));
  }
  return rows;
}

nlohmann::ordered_json to_json(const GainSearchOutcome& o, const GainSearchSpec& spec, bool with_history) {
  nlohmann::ordered_json j;
  j["space"] = plain_json(nlohmann::ordered_json(spec.space.to_json()));
  nlohmann::ordered_json conds = nlohmann::ordered_json::array();
  for (const ParamRow& c : spec.conditions) conds.push_back(c.to_json());
  j["conditions"] = std::move(conds);
  j["base"] = spec.base.to_json();
  nlohmann::ordered_json obj = to_json(spec.score);
  obj["aggregate"] = to_string(spec.aggregate);
  obj["search_duration_s"] = spec.search_duration_s;
  obj["final_duration_s"] = spec.final_duration_s;
  j["objective"] = std::move(obj);

  const OptimizationResult& r = o.optimization;
  nlohmann::ordered_json opt;
  opt["budget"] = spec.optimizer.budget;
  opt["seed"] = spec.optimizer.seed;
  opt["global_fraction"] = spec.optimizer.global_fraction;
  opt["local_starts"] = spec.optimizer.local_starts;
  opt["initial_points"] = spec.optimizer.initial_points.size();
  opt["evaluations"] = r.evaluations;
  opt["global_evaluations"] = r.global_evaluations;
  opt["local_stop_reasons"] = r.local_stop_reasons;
  opt["best_index"] = r.best_index;
  put_number(opt, "best_score", r.best_score);
  opt["best_params"] = r.best_params.to_json();
  // First evaluation whose every condition walked the whole search duration (null: none).
  nlohmann::ordered_json first_walk = nullptr;
  for (std::size_t i = 0; i < r.history.size(); ++i)
    if (r.history[i].status == to_string(TrialStatus::walking)) {
      first_walk = i + 1;
      break;
    }
  opt["evaluations_to_first_full_walk"] = first_walk;
  opt["trials_run"] = o.trials_run;
  opt["wall_time_s"] = o.wall_time_s;
  j["optimizer"] = std::move(opt);

  nlohmann::ordered_json fins = nlohmann::ordered_json::array();
  for (const Finalist& f : o.finalists) {
    nlohmann::ordered_json e;
    e["params"] = f.params.to_json();
    e["history_index"] = f.history_index;
    put_number(e, "search_score", f.search_score);
    put_number(e, "final_score", f.final_score);
    nlohmann::ordered_json wt = nlohmann::ordered_json::array();
    for (const TrialResult& t : f.final_trials) wt.push_back(t.walk_time_s);
    e["final_walk_time_s"] = std::move(wt);
    fins.push_back(std::move(e));
  }
  j["finalists"] = std::move(fins);

  nlohmann::ordered_json best;
  // No "setup" here: base + params alone lacks the conditions (speed 1.0 where the search ran at
  // 1.2); the winner's setup per condition is per_condition[i].setup (walker optimize also writes
  // the first as #/best_setup).
  best["params"] = o.best.to_json();
  put_number(best, "search_score", o.best_search_score);
  put_number(best, "final_score", o.best_final_score);
  best["final_walks"] = o.final_walks;
  nlohmann::ordered_json per = nlohmann::ordered_json::array();
  for (const ConditionOutcome& c : o.per_condition) {
    nlohmann::ordered_json e;
    e["condition"] = c.condition.to_json();
    e["setup"] = c.resolved.to_json();
    put_number(e, "score", c.final_score);
    e["trial"] = to_json(c.final_trial);
    per.push_back(std::move(e));
  }
  best["per_condition"] = std::move(per);
  j["best"] = std::move(best);

  nlohmann::ordered_json re;
  re["start_phases_rad"] = spec.check_phases_rad;
  re["duration_s"] = spec.final_duration_s;
  nlohmann::ordered_json rper = nlohmann::ordered_json::array();
  for (const ConditionOutcome& c : o.per_condition) {
    if (c.phase_trials.empty()) continue;  // checked with an earlier condition of its group
    nlohmann::ordered_json e;
    e["condition"] = c.check_condition.to_json();
    nlohmann::ordered_json trials = nlohmann::ordered_json::array();
    std::size_t walks = 0;
    for (std::size_t p = 0; p < c.phase_trials.size(); ++p) {
      nlohmann::ordered_json t = trial_summary(c.phase_trials[p]);
      t["start_phase_rad"] = spec.check_phases_rad[p];
      put_number(t, "score", c.phase_scores[p]);
      walks += c.phase_trials[p].status == TrialStatus::walking ? 1 : 0;
      trials.push_back(std::move(t));
    }
    e["trials"] = std::move(trials);
    e["walk_share"] = c.phase_trials.empty() ? 0.0 : static_cast<double>(walks) / static_cast<double>(c.phase_trials.size());
    rper.push_back(std::move(e));
  }
  re["per_condition"] = std::move(rper);
  re["walks"] = o.phase_walks;
  re["trials"] = o.phase_trial_count;
  re["walk_share"] = o.phase_walk_share();
  j["reevaluation"] = std::move(re);
  if (with_history) j["history"] = history_json(r);
  return j;
}

}  // namespace walker
