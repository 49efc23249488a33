#include "experiments/studies/record_ladder.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>

#include "search/level_ladder.hpp"

namespace walker {

namespace {

// The base setup's own values of the searched names, clamped into the space: what a fast
// ladder probes at its first level.
ParamRow base_point(const RecordDef& d) {
  const ParameterSpace space = parse_search_space(d.space);
  ParamRow p;
  for (const Dimension& dim : space.dimensions())
    p.values.push_back({dim.name, std::clamp(d.base.number(dim.name), dim.lower, dim.upper)});
  return p;
}

}  // namespace

RecordSettings quick_record_settings() {
  RecordSettings st;
  st.quick = true;
  st.budget = 6;
  st.finalists = 1;
  st.search_duration_s = 3.0;
  st.final_duration_s = 4.0;
  st.check_phases = {0.5, 2.5};
  st.min_progress_mps = 0.0;  // 4 s trials barely start stepping
  return st;
}

bool record_passes(const RecordDef& d, const GainSearchOutcome& o, const RecordSettings& st) {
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

RecordRun run_record(const RecordDef& d, const RecordSettings& st, const TrialContext& ctx, int threads, Progress* progress) {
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
  auto finish = [&](RecordLevel& L) {
    L.passes = record_passes(d, L.outcome, st);
    L.robust = L.passes && L.outcome.phase_walk_share() >= kRecordRobustShare;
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
    RecordLevel L;
    L.level = d.levels[i];
    L.spec = level_spec(L.level, warm);
    if (staged && s == 0) {
      L.spec.optimizer.budget = std::max<std::size_t>(L.spec.optimizer.budget / 4, 1);
      L.spec.optimizer.global_fraction = 0.25;
    }
    L.outcome = run_gain_search(L.spec, ctx);
    const bool ok = record_passes(d, L.outcome, st);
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
      RecordLevel L;
      L.level = d.levels[i];
      L.spec = level_spec(L.level, carried);
      L.probed = true;
      L.outcome = evaluate_candidates(L.spec, {carried}, ctx, true);
      LadderStep step{record_passes(d, L.outcome, st), carried};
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

std::vector<RecordRun> run_records(const std::vector<RecordDef>& defs, const RecordSettings& st,
                                   const TrialContext& ctx, int threads, Progress* progress) {
  // Ladders side by side, one per thread; spare threads go to each ladder's optimiser.
  const int outer = std::min<int>(threads, static_cast<int>(defs.size()));
  const int inner = std::max(1, threads / std::max(outer, 1));
  std::vector<RecordRun> runs(defs.size());
  std::exception_ptr failure;
  // The ladders expected to climb furthest first (their specs' start_rank: gravity walks down to
  // 1-2 m/s^2, slopes to a few degrees, speeds to ~1.2; the turn is one level), so no thread is
  // left alone with a long one at the end. Only the wall time depends on this order.
  // Fast: the probed ladders are short, a single optimisation (the turn) is the longest job.
  const bool single_first = st.strategy == StudyStrategy::fast;
  auto priority = [single_first](const RecordDef& d) {
    if (single_first && d.level_name.empty()) return std::numeric_limits<int>::min();
    return d.start_rank;
  };
  std::vector<std::size_t> order(defs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return priority(defs[a]) < priority(defs[b]); });
#pragma omp parallel for schedule(dynamic, 1) num_threads(outer)
  for (std::ptrdiff_t k = 0; k < static_cast<std::ptrdiff_t>(defs.size()); ++k) {
    const std::size_t i = order[static_cast<std::size_t>(k)];
    try {
      runs[i] = run_record(defs[i], st, ctx, inner, progress);
    } catch (...) {
#pragma omp critical(walker_records)
      if (!failure) failure = std::current_exception();
    }
  }
  if (failure) std::rethrow_exception(failure);
  return runs;
}

}  // namespace walker
