#include "search/optimizer.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <map>
#include <mutex>
#include <numeric>
#include <random>
#include <stdexcept>

#include "search/parallel_evaluate.hpp"

namespace walker {
namespace {

// std::uniform_*_distribution differ between standard libraries; these do not.
double uniform01(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }
// Modulo bias is below n / 2^64: irrelevant here.
std::size_t uniform_below(std::mt19937_64& g, std::size_t n) { return static_cast<std::size_t>(g() % n); }

double sq_distance(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return s;
}

bool is_allowed_local(nlopt::algorithm a) {
  return a == nlopt::LN_SBPLX || a == nlopt::LN_BOBYQA || a == nlopt::LN_NELDERMEAD || a == nlopt::LN_COBYLA ||
         a == nlopt::LN_NEWUOA_BOUND;
}

bool is_allowed_global(nlopt::algorithm a) {
  return a == nlopt::GN_DIRECT || a == nlopt::GN_DIRECT_L || a == nlopt::GN_DIRECT_L_RAND ||
         a == nlopt::GN_CRS2_LM || a == nlopt::GN_ISRES || a == nlopt::GN_ESCH;
}

// Serialises the user's progress callback across threads; an exception from it
// stops the optimisation and is rethrown at the end.
struct Notifier {
  explicit Notifier(const HistoryCallback* cb) : callback(cb) {}
  const HistoryCallback* callback;
  std::mutex mutex;
  std::exception_ptr failure;
  std::atomic<bool> cancelled{false};

  void notify(const HistoryEntry& e) {
    if (!*callback) return;
    std::lock_guard<std::mutex> lock(mutex);
    if (failure) return;
    try {
      (*callback)(e);
    } catch (...) {
      failure = std::current_exception();
      cancelled.store(true);
    }
  }
};

HistoryEntry make_entry(std::size_t index, const char* phase, int start, ParamRow params, std::vector<double> unit,
                        Evaluation e) {
  HistoryEntry h;
  h.index = index;
  h.phase = phase;
  h.local_start = start;
  h.params = std::move(params);
  h.unit = std::move(unit);
  h.score = e.score;
  h.status = std::move(e.status);
  h.detail = std::move(e.detail);
  return h;
}

// What the optimiser ranks by (and NLopt sees): failures sink to failure_score.
double rank_score(const HistoryEntry& h, double failure_score) {
  return is_usable(h.score, h.status) ? h.score : failure_score;
}

// State of one serial NLopt run (the NLopt global phase or one local start).
struct NloptRun {
  const ParameterSpace* space;
  const BoundedEvaluateFn* objective;
  const OptimizerOptions* options;
  Notifier* notifier;
  const char* phase;
  int local_start;
  std::size_t first_id;  // ids first_id, first_id + 1, ...
  std::size_t budget;    // max objective calls
  std::vector<HistoryEntry> entries;
  std::map<std::vector<double>, double> seen;  // unit point -> rank score: never pay twice
  bool budget_hit = false;
  double incumbent = kNeverStop;  // the best rank score of this run so far (early stop)
};

Evaluation evaluate_bounded(const BoundedEvaluateFn& fn, const ParamRow& row, std::size_t id, double stop_below) {
  return evaluate_guarded([&](const ParamRow& r, std::size_t i) { return fn(r, i, stop_below); }, row, id);
}

double nlopt_objective(const std::vector<double>& x, std::vector<double>& /*grad: derivative-free*/, void* data) {
  NloptRun& run = *static_cast<NloptRun*>(data);
  std::vector<double> u(x);
  for (double& v : u) v = std::clamp(v, 0.0, 1.0);
  if (auto it = run.seen.find(u); it != run.seen.end()) return it->second;
  if (run.notifier->cancelled.load()) throw nlopt::forced_stop();
  if (run.entries.size() >= run.budget) {
    run.budget_hit = true;
    throw nlopt::forced_stop();
  }
  ParamRow params = run.space->from_unit(u);
  const std::size_t id = run.first_id + run.entries.size();
  Evaluation e = evaluate_bounded(*run.objective, params, id, run.incumbent);
  run.entries.push_back(make_entry(id, run.phase, run.local_start, std::move(params), u, std::move(e)));
  run.notifier->notify(run.entries.back());
  const double r = rank_score(run.entries.back(), run.options->failure_score);
  run.incumbent = std::max(run.incumbent, r);
  run.seen.emplace(std::move(u), r);
  return r;
}

// Runs `opt` from x0 (already evaluated with rank score f0 when `known`); returns
// why it stopped. Never throws.
std::string run_nlopt(nlopt::opt& opt, NloptRun& run, std::vector<double> x0, bool known, double f0) noexcept {
  try {
    const std::size_t d = x0.size();
    opt.set_lower_bounds(std::vector<double>(d, 0.0));
    opt.set_upper_bounds(std::vector<double>(d, 1.0));
    opt.set_max_objective(nlopt_objective, &run);
    // The real cap is run.budget (objective calls); this one only bounds the
    // cheap repeat calls answered from `seen`.
    opt.set_maxeval(static_cast<int>(std::min<std::size_t>(10 * run.budget + 10, std::numeric_limits<int>::max())));
    if (known) run.seen.emplace(x0, f0), run.incumbent = std::max(run.incumbent, f0);
    double f = 0.0;
    const nlopt::result r = opt.optimize(x0, f);
    return nlopt_result_to_string(static_cast<nlopt_result>(r));
  } catch (const nlopt::forced_stop&) {
    return run.budget_hit ? "budget used up" : "cancelled";
  } catch (const nlopt::roundoff_limited&) {
    return "ROUNDOFF_LIMITED";
  } catch (const std::exception& e) {
    return std::string("error: ") + e.what();
  } catch (...) {
    return "error: unknown exception";
  }
}

void validate_optimizer_inputs(const ParameterSpace& space, const BoundedEvaluateFn& objective, const OptimizerOptions& o) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("optimize: " + what); };
  if (space.size() == 0) fail("the parameter space has no dimensions");
  if (!objective) fail("no objective given");
  if (o.budget == 0) fail("budget must be >= 1");
  if (!(o.global_fraction >= 0.0 && o.global_fraction <= 1.0)) fail("global_fraction must be in [0, 1]");
  if (o.initial_points.size() > o.budget) fail("more initial points than the budget");
  for (const ParamRow& p : o.initial_points) space.check_row(p);
  if (o.lhs_candidates == 0) fail("lhs_candidates must be >= 1");
  if (o.global == GlobalPhase::nlopt && !is_allowed_global(o.nlopt_global))
    fail(std::string("unsupported global algorithm ") + nlopt::algorithm_name(o.nlopt_global));
  if (!is_allowed_local(o.local))
    fail(std::string("unsupported local algorithm ") + nlopt::algorithm_name(o.local) +
         " (use LN_SBPLX, LN_BOBYQA, LN_NELDERMEAD, LN_COBYLA or LN_NEWUOA_BOUND)");
  if (o.local_starts == 0) fail("local_starts must be >= 1");
  if (!(o.local_initial_step > 0.0 && o.local_initial_step <= 0.5)) fail("local_initial_step must be in (0, 0.5]");
  if (!(o.local_xtol >= 0.0 && std::isfinite(o.local_xtol))) fail("local_xtol must be finite and >= 0");
  if (!(o.min_start_distance >= 0.0)) fail("min_start_distance must be >= 0");
  if (!std::isfinite(o.failure_score)) fail("failure_score must be finite");
  resolve_thread_count(o.threads);
}

}  // namespace

std::vector<std::vector<double>> latin_hypercube(std::size_t n, std::size_t d, std::size_t candidates,
                                                 std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::vector<double>> best;
  double best_spread = -1.0;
  for (std::size_t c = 0; c < std::max<std::size_t>(candidates, 1); ++c) {
    // Each dimension: one point per stratum [k/n, (k+1)/n), strata shuffled.
    std::vector<std::vector<double>> design(n, std::vector<double>(d));
    std::vector<std::size_t> perm(n);
    for (std::size_t j = 0; j < d; ++j) {
      std::iota(perm.begin(), perm.end(), std::size_t{0});
      for (std::size_t i = n; i > 1; --i) std::swap(perm[i - 1], perm[uniform_below(rng, i)]);  // Fisher-Yates
      for (std::size_t i = 0; i < n; ++i)
        design[i][j] = (static_cast<double>(perm[i]) + uniform01(rng)) / static_cast<double>(n);
    }
    // Maximin: keep the design whose closest pair is farthest apart.
    double spread = std::numeric_limits<double>::infinity();
    for (std::size_t a = 0; a < n; ++a)
      for (std::size_t b = a + 1; b < n; ++b) spread = std::min(spread, sq_distance(design[a], design[b]));
    if (spread > best_spread) {
      best_spread = spread;
      best = std::move(design);
    }
  }
  return best;
}

namespace {

OptimizationResult optimize_impl(const ParameterSpace& space, const BoundedEvaluateFn& objective,
                                 const OptimizerOptions& options, bool early_stop) {
  validate_optimizer_inputs(space, objective, options);
  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t d = space.size();
  const int threads = resolve_thread_count(options.threads);
  Notifier notifier(&options.on_evaluation);

  const double share = options.global_fraction * static_cast<double>(options.budget);
  std::size_t n_global = static_cast<std::size_t>(std::llround(share));
  n_global = std::min(options.budget, std::max({n_global, options.initial_points.size(), std::size_t{1}}));

  // --- Global phase, batch part: initial points, then (LHS) the design. -------
  std::vector<ParamRow> batch = options.initial_points;
  std::vector<std::vector<double>> batch_unit;
  for (const ParamRow& p : batch) batch_unit.push_back(space.to_unit(p));
  if (options.global == GlobalPhase::latin_hypercube) {
    for (auto& u : latin_hypercube(n_global - batch.size(), d, options.lhs_candidates, options.seed)) {
      batch.push_back(space.from_unit(u));
      batch_unit.push_back(std::move(u));
    }
  }
  const std::size_t n_initial = options.initial_points.size();
  auto batch_phase = [&](std::size_t i) { return i < n_initial ? "initial" : "global"; };

  ParallelOptions popt;
  popt.threads = threads;
  popt.on_result = [&](std::size_t i, const Evaluation& e, std::size_t, std::size_t) {
    notifier.notify(make_entry(i, batch_phase(i), -1, batch[i], batch_unit[i], e));
    if (notifier.failure) std::rethrow_exception(notifier.failure);  // parallel_evaluate stops and rethrows
  };
  std::vector<Evaluation> batch_results;
  if (!early_stop || n_initial == 0) {
    batch_results = parallel_evaluate(
        batch, [&](const ParamRow& r, std::size_t i) { return objective(r, i, kNeverStop); }, popt);
  } else {
    // The initial points first: their best is the incumbent of the rest of the batch.
    std::vector<std::size_t> first(n_initial), rest(batch.size() - n_initial);
    std::iota(first.begin(), first.end(), std::size_t{0});
    std::iota(rest.begin(), rest.end(), n_initial);
    batch_results = parallel_evaluate(
        batch, first, [&](const ParamRow& r, std::size_t i) { return objective(r, i, kNeverStop); }, popt);
    double incumbent = kNeverStop;
    for (const Evaluation& e : batch_results)
      if (is_usable(e)) incumbent = std::max(incumbent, e.score);
    for (Evaluation& e : parallel_evaluate(
             batch, rest, [&](const ParamRow& r, std::size_t i) { return objective(r, i, incumbent); }, popt))
      batch_results.push_back(std::move(e));
  }

  std::vector<HistoryEntry> history;
  for (std::size_t i = 0; i < batch.size(); ++i)
    history.push_back(make_entry(i, batch_phase(i), -1, batch[i], batch_unit[i], std::move(batch_results[i])));

  // --- Global phase, NLopt part (serial). --------------------------------------
  if (options.global == GlobalPhase::nlopt && n_global > history.size() && !notifier.cancelled.load()) {
    NloptRun run{&space, &objective, &options, &notifier, "global", -1, history.size(), n_global - history.size(),
                 {}, {}, false, kNeverStop};
    std::vector<double> x0(d, 0.5);
    double f0 = 0.0;
    bool known = false;
    for (const HistoryEntry& h : history)  // start from the best initial point, if any
      if (!known || rank_score(h, options.failure_score) > f0) {
        x0 = h.unit;
        f0 = rank_score(h, options.failure_score);
        known = true;
      }
    nlopt::opt opt(options.nlopt_global, static_cast<unsigned>(d));
    nlopt::srand(options.seed);  // NLopt's RNG: see the determinism note in the header
    run_nlopt(opt, run, x0, known, f0);
    for (HistoryEntry& h : run.entries) history.push_back(std::move(h));
  }

  OptimizationResult result;
  result.global_evaluations = history.size();

  // --- Local phase: best distinct global points, fixed budget each. ------------
  std::vector<std::size_t> order(history.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return rank_score(history[a], options.failure_score) > rank_score(history[b], options.failure_score);
  });
  const std::size_t local_budget = options.budget - history.size();
  std::vector<std::size_t> starts;
  const double min_sq = options.min_start_distance * options.min_start_distance;
  for (std::size_t i : order) {
    if (starts.size() >= std::min(options.local_starts, local_budget)) break;
    bool far = true;
    for (std::size_t s : starts) far = far && sq_distance(history[i].unit, history[s].unit) >= min_sq;
    if (far) starts.push_back(i);
  }
  if (notifier.cancelled.load()) starts.clear();

  const std::size_t n_starts = starts.size();
  std::vector<NloptRun> runs;
  std::size_t next_id = history.size();
  for (std::size_t s = 0; s < n_starts; ++s) {
    const std::size_t b = local_budget / n_starts + (s < local_budget % n_starts ? 1 : 0);
    runs.push_back({&space, &objective, &options, &notifier, "local", static_cast<int>(s), next_id, b, {}, {}, false,
                    kNeverStop});
    next_id += b;
  }
  result.local_stop_reasons.resize(n_starts);
  const int local_threads = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(threads),
                                                                    std::max<std::size_t>(n_starts, 1)));
  // Each start is serial and deterministic on its own; running them side by side
  // changes only the wall time.
#pragma omp parallel for schedule(dynamic, 1) num_threads(local_threads)
  for (std::ptrdiff_t s = 0; s < static_cast<std::ptrdiff_t>(n_starts); ++s) {
    const HistoryEntry& start = history[starts[static_cast<std::size_t>(s)]];
    std::string reason;
    try {
      nlopt::opt opt(options.local, static_cast<unsigned>(d));
      opt.set_xtol_abs(options.local_xtol);
      opt.set_initial_step(options.local_initial_step);
      reason = run_nlopt(opt, runs[static_cast<std::size_t>(s)], start.unit, true,
                         rank_score(start, options.failure_score));
    } catch (const std::exception& e) {  // e.g. bad_alloc creating the optimiser
      reason = std::string("error: ") + e.what();
    }
    result.local_stop_reasons[static_cast<std::size_t>(s)] = reason;
  }
  for (NloptRun& run : runs)
    for (HistoryEntry& h : run.entries) history.push_back(std::move(h));
  if (notifier.failure) std::rethrow_exception(notifier.failure);

  // --- Best: highest rank score, the earliest on ties. ---------------------------
  std::size_t best = 0;
  for (std::size_t i = 1; i < history.size(); ++i)
    if (rank_score(history[i], options.failure_score) > rank_score(history[best], options.failure_score)) best = i;
  for (const HistoryEntry& h : history) result.found = result.found || is_usable(h.score, h.status);
  if (!history.empty()) {
    result.best_params = history[best].params;
    result.best_unit = history[best].unit;
    result.best_score = history[best].score;
    result.best_status = history[best].status;
    result.best_index = history[best].index;
  }
  result.evaluations = history.size();
  result.history = std::move(history);
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace

OptimizationResult optimize(const ParameterSpace& space, const EvaluateFn& objective,
                            const OptimizerOptions& options) {
  return optimize_impl(space, objective ? never_stopping(objective) : BoundedEvaluateFn{}, options, false);
}

OptimizationResult optimize(const ParameterSpace& space, const BoundedEvaluateFn& objective,
                            const OptimizerOptions& options) {
  return optimize_impl(space, objective, options, true);
}

nlohmann::json to_json(const OptimizationResult& r) {
  nlohmann::json history = nlohmann::json::array();
  for (const HistoryEntry& h : r.history) {
    nlohmann::json e = {{"index", h.index},
                        {"phase", h.phase},
                        {"local_start", h.local_start},
                        {"params", nlohmann::json::parse(h.params.to_json().dump())},
                        {"status", h.status},
                        {"detail", h.detail}};
    put_number(e, "score", h.score);
    history.push_back(std::move(e));
  }
  nlohmann::json out = {{"found", r.found},
                        {"best_params", nlohmann::json::parse(r.best_params.to_json().dump())},
                        {"best_status", r.best_status},
                        {"best_index", r.best_index},
                        {"evaluations", r.evaluations},
                        {"global_evaluations", r.global_evaluations},
                        {"local_stop_reasons", r.local_stop_reasons},
                        {"wall_time_s", r.wall_time_s},
                        {"history", std::move(history)}};
  put_number(out, "best_score", r.best_score);
  return out;
}

}  // namespace walker
