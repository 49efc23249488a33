#include "search/optimizer.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <map>
#include <mutex>
#include <stdexcept>

namespace walker {
namespace {

// x linear, y log (optimum at 10^0.7), z linear: exercises both mappings.
ParameterSpace make_space() {
  return ParameterSpace(
      {{"x", -2.0, 3.0, Scale::linear}, {"y", 0.01, 100.0, Scale::log}, {"z", 0.0, 1.0, Scale::linear}});
}

struct Counters {
  std::atomic<int> calls{0};
  std::atomic<int> out_of_bounds{0};
};

// Counts calls and records any parameter outside the space's bounds.
EvaluateFn watched(const ParameterSpace& space, Counters& c, std::function<double(double, double, double)> f) {
  return [&space, &c, f](const ParamRow& row, std::size_t) {
    ++c.calls;
    for (const Dimension& d : space.dimensions()) {
      const double v = row.at(d.name);
      if (!(v >= d.lower && v <= d.upper)) ++c.out_of_bounds;
    }
    Evaluation e;
    e.score = f(row.at("x"), row.at("y"), row.at("z"));
    return e;
  };
}

double quadratic(double x, double y, double z) {
  const double ly = std::log10(y);
  return -((x - 1.3) * (x - 1.3) + (ly - 0.7) * (ly - 0.7) + 4.0 * (z - 0.25) * (z - 0.25));
}

// Flat steps around the optimum, like gain sets that all fall at the same time.
double staircase(double x, double y, double z) { return std::floor(10.0 * quadratic(x, y, z)) / 10.0; }

bool same_history(const OptimizationResult& a, const OptimizationResult& b) {
  if (a.history.size() != b.history.size()) return false;
  for (std::size_t i = 0; i < a.history.size(); ++i) {
    const HistoryEntry &p = a.history[i], &q = b.history[i];
    if (p.index != q.index || p.phase != q.phase || p.local_start != q.local_start || p.params != q.params ||
        std::memcmp(&p.score, &q.score, sizeof p.score) != 0 || p.status != q.status)
      return false;
  }
  return true;
}

TEST(Optimizer, FindsShiftedQuadraticOptimumWithinBoundsAndBudget) {
  const ParameterSpace space = make_space();
  Counters c;
  OptimizerOptions o;
  o.budget = 200;
  o.threads = 2;
  const OptimizationResult r = optimize(space, watched(space, c, quadratic), o);
  EXPECT_TRUE(r.found);
  EXPECT_NEAR(r.best_params.at("x"), 1.3, 1e-2);
  EXPECT_NEAR(std::log10(r.best_params.at("y")), 0.7, 1e-2);
  EXPECT_NEAR(r.best_params.at("z"), 0.25, 1e-2);
  EXPECT_GT(r.best_score, -1e-3);
  EXPECT_EQ(c.out_of_bounds.load(), 0);
  EXPECT_LE(r.evaluations, o.budget);
  EXPECT_EQ(r.evaluations, static_cast<std::size_t>(c.calls.load()));
  EXPECT_EQ(r.history.size(), r.evaluations);
  EXPECT_EQ(r.global_evaluations, 80u);  // 40 % of 200
  EXPECT_EQ(r.local_stop_reasons.size(), 2u);
  for (const HistoryEntry& h : r.history)
    for (double u : h.unit) {
      EXPECT_GE(u, 0.0);
      EXPECT_LE(u, 1.0);
    }
}

TEST(Optimizer, SameSeedGivesIdenticalHistoryForAnyThreadCount) {
  const ParameterSpace space = make_space();
  Counters c;
  OptimizerOptions o;
  o.budget = 120;
  o.seed = 7;
  o.threads = 1;
  const auto a = optimize(space, watched(space, c, staircase), o);
  o.threads = 2;
  const auto b = optimize(space, watched(space, c, staircase), o);
  EXPECT_TRUE(same_history(a, b));
  EXPECT_EQ(a.best_index, b.best_index);
  o.seed = 8;
  const auto d = optimize(space, watched(space, c, staircase), o);
  EXPECT_FALSE(same_history(a, d));  // the seed does change the design
}

TEST(Optimizer, BudgetIsAHardCapEvenWhenNothingConverges) {
  const ParameterSpace space = make_space();
  Counters c;
  OptimizerOptions o;
  o.budget = 57;  // odd split on purpose
  o.local_xtol = 0.0;
  o.threads = 2;
  // Deterministic "noise" keeps the local searches busy until the budget runs out.
  const auto noisy = [](double x, double y, double z) {
    return quadratic(x, y, z) + 1e-3 * std::sin(1e4 * x + 3e3 * y + 7e3 * z);
  };
  const auto r = optimize(space, watched(space, c, noisy), o);
  EXPECT_EQ(r.evaluations, 57u);
  EXPECT_EQ(c.calls.load(), 57);
  EXPECT_EQ(c.out_of_bounds.load(), 0);
}

TEST(Optimizer, PlateausAndFailuresAreHandled) {
  const ParameterSpace space = make_space();
  Counters c;
  OptimizerOptions o;
  o.budget = 150;
  o.threads = 2;
  const EvaluateFn inner = watched(space, c, staircase);
  // Left of x = 0 the "simulation" throws: those rows must rank last, not crash.
  const EvaluateFn fn = [&](const ParamRow& row, std::size_t i) {
    if (row.at("x") < 0.0) throw std::runtime_error("exploded");
    return inner(row, i);
  };
  const auto r = optimize(space, fn, o);
  EXPECT_TRUE(r.found);
  EXPECT_EQ(r.best_status, "ok");
  EXPECT_GE(r.best_score, -0.1);  // the top step: floor(10 q)/10 = -0.1 for q in (-0.1, 0)
  std::size_t errors = 0;
  for (const HistoryEntry& h : r.history) errors += is_error(h.status) ? 1 : 0;
  EXPECT_GT(errors, 0u);
  EXPECT_LE(r.evaluations, o.budget);
}

TEST(Optimizer, InitialPointsComeFirstAndNloptGlobalPhaseWorks) {
  const ParameterSpace space = make_space();
  Counters c;
  OptimizerOptions o;
  o.budget = 100;
  o.global = GlobalPhase::nlopt;
  o.nlopt_global = nlopt::GN_DIRECT_L;
  o.initial_points = {space.make_row({1.0, 1.0, 0.5})};
  o.threads = 2;
  const auto a = optimize(space, watched(space, c, quadratic), o);
  ASSERT_FALSE(a.history.empty());
  EXPECT_EQ(a.history[0].phase, "initial");
  EXPECT_EQ(a.history[0].params, o.initial_points[0]);
  EXPECT_EQ(a.history[1].phase, "global");
  EXPECT_LE(a.evaluations, o.budget);
  EXPECT_EQ(c.out_of_bounds.load(), 0);
  EXPECT_GT(a.best_score, -1e-2);
  const auto b = optimize(space, watched(space, c, quadratic), o);
  EXPECT_TRUE(same_history(a, b));
}

TEST(Optimizer, StochasticNloptGlobalPhaseIsReproducibleFromTheSeed) {
  const ParameterSpace space = make_space();
  Counters c;
  OptimizerOptions o;
  o.budget = 80;
  o.global = GlobalPhase::nlopt;
  o.nlopt_global = nlopt::GN_CRS2_LM;
  o.seed = 3;
  const auto a = optimize(space, watched(space, c, quadratic), o);
  nlopt::srand(12345);  // someone else reseeding NLopt in between must not matter
  const auto b = optimize(space, watched(space, c, quadratic), o);
  EXPECT_TRUE(same_history(a, b));
  o.seed = 4;
  EXPECT_FALSE(same_history(a, optimize(space, watched(space, c, quadratic), o)));
  EXPECT_EQ(c.out_of_bounds.load(), 0);
}

TEST(Optimizer, AllFailuresDoNotCrash) {
  const ParameterSpace space = make_space();
  OptimizerOptions o;
  o.budget = 30;
  o.threads = 2;
  const auto r = optimize(space, [](const ParamRow&, std::size_t) -> Evaluation { throw std::runtime_error("no"); }, o);
  EXPECT_FALSE(r.found);
  EXPECT_LE(r.evaluations, 30u);
  EXPECT_TRUE(is_error(r.best_status));
  const nlohmann::json j = to_json(r);
  EXPECT_EQ(j.at("best_score_status"), "nan");
  EXPECT_EQ(j.at("history").size(), r.evaluations);
  EXPECT_EQ(j.at("history").at(0).at("score_status"), "nan");
}

TEST(Optimizer, RejectsBadOptions) {
  const ParameterSpace space = make_space();
  const EvaluateFn fn = [](const ParamRow&, std::size_t) { return Evaluation{}; };
  OptimizerOptions o;
  o.budget = 0;
  EXPECT_THROW(optimize(space, fn, o), std::invalid_argument);
  o = {};
  o.local = nlopt::LN_PRAXIS;  // uses NLopt's RNG: not reproducible, refused
  EXPECT_THROW(optimize(space, fn, o), std::invalid_argument);
  o = {};
  o.initial_points = {space.make_row({0, 1, 0})};
  o.initial_points[0].values[0].second = 10.0;  // out of bounds
  EXPECT_THROW(optimize(space, fn, o), std::invalid_argument);
}

// Early stop: the bounded overload passes a deterministic incumbent and keeps what a stopped
// evaluation returns.
struct Incumbents {
  std::mutex mutex;
  std::map<std::size_t, double> stop_below;  // id -> the incumbent it was given
};

// quadratic() shifted into [0, 1]-ish; "stops" (returns a lower bound, half the score minus 1)
// whenever the score is below the incumbent, as a bounded objective may.
BoundedEvaluateFn stopping(Incumbents& seen) {
  return [&seen](const ParamRow& row, std::size_t id, double stop_below) {
    {
      std::lock_guard<std::mutex> lock(seen.mutex);
      seen.stop_below[id] = stop_below;
    }
    Evaluation e;
    e.score = quadratic(row.at("x"), row.at("y"), row.at("z"));
    if (e.score < stop_below) {
      e.score = e.score / 2.0 - 1.0;
      e.status = "stopped: below the incumbent";
    }
    return e;
  };
}

TEST(Optimizer, NeverStoppingBoundedObjectiveGivesTheSameHistory) {
  const ParameterSpace space = make_space();
  Counters c;
  OptimizerOptions o;
  o.budget = 60;
  o.seed = 5;
  o.initial_points = {space.from_unit({0.5, 0.5, 0.5})};
  const EvaluateFn plain = watched(space, c, staircase);
  const auto a = optimize(space, plain, o);
  const auto b = optimize(space, never_stopping(plain), o);
  EXPECT_TRUE(same_history(a, b));
}

TEST(Optimizer, EarlyStopIsDeterministicAndUsesEachRunsOwnIncumbent) {
  const ParameterSpace space = make_space();
  OptimizerOptions o;
  o.budget = 80;
  o.seed = 11;
  o.initial_points = {space.from_unit({0.9, 0.1, 0.9}), space.from_unit({0.55, 0.6, 0.3})};
  o.threads = 1;
  Incumbents s1, s2;
  const auto a = optimize(space, stopping(s1), o);
  o.threads = 3;
  const auto b = optimize(space, stopping(s2), o);
  EXPECT_TRUE(same_history(a, b));
  EXPECT_EQ(s1.stop_below, s2.stop_below);

  const double best_initial = std::max(a.history[0].score, a.history[1].score);
  std::size_t stopped = 0;
  std::map<int, double> running;  // local start -> best score so far
  for (const HistoryEntry& h : a.history) {
    const double given = s1.stop_below.at(h.index);
    if (h.phase == "initial") {
      EXPECT_EQ(given, kNeverStop);
    }
    if (h.phase == "global") {
      EXPECT_EQ(given, best_initial);
    }
    if (h.phase == "local") {
      // The start point is the run's first incumbent; then its best so far.
      if (running.count(h.local_start)) {
        EXPECT_EQ(given, running[h.local_start]);
      }
      running[h.local_start] = std::max(given, h.score);
    }
    if (is_stopped(h.status)) {
      ++stopped;
      EXPECT_LT(h.score, given);  // a stopped point ranks below its incumbent
    }
  }
  EXPECT_GT(stopped, 0u);
  EXPECT_FALSE(is_stopped(a.best_status));
  EXPECT_NEAR(a.best_params.at("x"), 1.3, 0.3);  // still finds the optimum
}

TEST(LatinHypercube, OnePointPerStratumAndDeterministic) {
  const auto a = latin_hypercube(10, 3, 4, 99);
  ASSERT_EQ(a.size(), 10u);
  for (std::size_t j = 0; j < 3; ++j) {
    std::vector<int> per_stratum(10, 0);
    for (const auto& p : a) ++per_stratum[static_cast<std::size_t>(p[j] * 10.0)];
    for (int k : per_stratum) EXPECT_EQ(k, 1);
  }
  EXPECT_EQ(a, latin_hypercube(10, 3, 4, 99));
  EXPECT_NE(a, latin_hypercube(10, 3, 4, 100));
}

}  // namespace
}  // namespace walker
