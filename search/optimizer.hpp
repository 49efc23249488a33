#pragma once
// Maximise a score over a ParameterSpace: a global phase, then local refinement.
//
// Why this design. The real objective is a walker trial: expensive (0.1-1 s),
// noisy-ish (small gain changes flip a fall into a walk), and full of flat
// plateaus (every gain set that falls at once scores the same). The budget is a
// few hundred evaluations on 2 cores. So:
//
//  1. Global phase, default a Latin hypercube (LHS) design in the unit cube:
//     n = global_fraction * budget points (default 40%), the best of
//     `lhs_candidates` seeded designs by the maximin distance criterion. It needs
//     no ordering or gradient information (plateaus and noise cannot mislead
//     it), covers every dimension evenly, and - unlike NLopt's serial global
//     methods - its points are independent, so they are evaluated in parallel
//     on all cores. `initial_points` (e.g. the thesis gains) are evaluated in
//     the same batch and count against its budget.
//     Alternative: global = nlopt with GN_DIRECT_L (deterministic, good on
//     smooth landscapes but serial and easily drawn into noise) or a stochastic
//     NLopt method (GN_CRS2_LM, GN_ISRES), seeded with nlopt::srand(seed).
//  2. Local phase: NLopt from the best `local_starts` global points (default 2,
//     at least min_start_distance apart in the unit cube, so two starts do not
//     refine the same basin), the remaining budget split evenly between them.
//     The starts run concurrently (one per thread), each with a fixed budget,
//     so the result does not depend on which finishes first. Default local
//     method LN_SBPLX (Subplex): derivative-free and, comparing values only, more
//     robust to noise and plateaus than the quadratic models of LN_BOBYQA (which
//     is more frugal on smooth objectives - choose it for those).
//     A point already evaluated in a start (its start point, first of all) is not
//     evaluated again.
//
// Budget: `budget` is a hard cap on objective calls; a local start that
// converges early (xtol) leaves its remainder unused, so fewer may be used.
// Failed evaluations (status "error: ..." or a non-finite score) are kept in
// the history as they were but ranked, and shown to NLopt, as failure_score.
//
// Early stop (the BoundedEvaluateFn overload, search/bounded_objective.hpp): each call gets
// an incumbent to beat, chosen so that it does not depend on thread timing: in the global
// batch, the best usable score of the initial points (evaluated first, as their own batch;
// -infinity without any); in an NLopt run (global or one local start), the best score that
// run has seen so far, its start point's included (each run is serial). A stopped
// evaluation keeps its status ("stopped ...") and its lower-bound score in the history and
// is ranked, and shown to NLopt, by that bound: it is below the incumbent either way.
//
// Determinism: with a pure objective, the same options (seed included) give a
// bit-identical history and result for any thread count. LHS uses its own
// seeded generator (std::mt19937_64 with hand-written conversions, not the
// implementation-defined std distributions); the allowed local methods use no
// randomness. Limits: a stochastic NLopt global method draws from NLopt's RNG,
// which nlopt::srand(seed) seeds right before the run; that RNG is global to the
// calling thread (thread-local in the Debian build, process-global in NLopt
// builds without thread-local storage), so another NLopt run in the same thread
// - or in any thread for a non-TLS build - at the same time breaks the
// reproducibility. Results are reproducible for the same binary and libraries;
// a different compiler, libm or NLopt version may change the last bits.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlopt.hpp>
#include <nlohmann/json.hpp>

#include "search/bounded_objective.hpp"
#include "search/evaluator.hpp"
#include "search/parameter_space.hpp"

namespace walker {

enum class GlobalPhase { latin_hypercube, nlopt };

struct HistoryEntry {
  std::size_t index = 0;    // the row_index given to the objective: unique, ascending in
                            // history order; skips the unused ids of a start that stopped early
  std::string phase;        // "initial", "global" or "local"
  int local_start = -1;     // 0.. for "local", -1 otherwise
  ParamRow params;
  std::vector<double> unit; // the same point in the unit cube
  double score = 0.0;       // as returned (NaN for errors)
  std::string status;
  nlohmann::json detail;
};

// Called after each evaluation; serialised, on worker threads, in completion order
// (see ResultCallback in parallel_evaluate.hpp). For progress only.
using HistoryCallback = std::function<void(const HistoryEntry& entry)>;

struct OptimizerOptions {
  std::size_t budget = 300;           // max objective calls, all phases together
  double global_fraction = 0.4;       // share of the budget for the global phase (>= 1 evaluation)
  GlobalPhase global = GlobalPhase::latin_hypercube;
  nlopt::algorithm nlopt_global = nlopt::GN_DIRECT_L;  // used when global == nlopt
  std::size_t lhs_candidates = 16;    // LHS designs drawn; the most spread-out one is used
  std::vector<ParamRow> initial_points;  // evaluated first, within the global budget

  // LN_SBPLX, LN_BOBYQA, LN_NELDERMEAD, LN_COBYLA or LN_NEWUOA_BOUND (deterministic ones).
  nlopt::algorithm local = nlopt::LN_SBPLX;
  std::size_t local_starts = 2;
  double local_initial_step = 0.1;    // unit-cube step of the first local moves, in (0, 0.5]
  double local_xtol = 1e-3;           // stop a start when steps are below this (unit cube)
  double min_start_distance = 0.1;    // unit-cube distance between local start points

  std::uint64_t seed = 1;             // LHS design and stochastic NLopt global methods
  int threads = 0;                    // LHS batch and concurrent local starts; 0 = OpenMP default
  double failure_score = -1e9;        // stands in for failed evaluations; below any real score
  HistoryCallback on_evaluation;      // optional
};

struct OptimizationResult {
  bool found = false;          // at least one usable evaluation (else best_* is the first entry)
  ParamRow best_params;
  std::vector<double> best_unit;
  double best_score = 0.0;
  std::string best_status;
  std::size_t best_index = 0;  // HistoryEntry::index of the best (ties: the earliest)
  std::vector<HistoryEntry> history;  // global phase first, then local start 0, 1, ...
  std::size_t evaluations = 0;        // == history.size() <= budget
  std::size_t global_evaluations = 0;
  std::vector<std::string> local_stop_reasons;  // one per local start
  double wall_time_s = 0.0;
};

// Throws std::invalid_argument for bad options; evaluation exceptions never
// escape (they become "error: ..." entries).
OptimizationResult optimize(const ParameterSpace& space, const EvaluateFn& objective,
                            const OptimizerOptions& options = {});
// The same with an objective that may stop early below the incumbent (see above).
OptimizationResult optimize(const ParameterSpace& space, const BoundedEvaluateFn& objective,
                            const OptimizerOptions& options = {});

// n points of a Latin hypercube in [0,1]^d, the most spread-out (maximin) of
// `candidates` designs drawn from `seed`. Deterministic for a given seed.
std::vector<std::vector<double>> latin_hypercube(std::size_t n, std::size_t d, std::size_t candidates,
                                                 std::uint64_t seed);

// Summary and full history, for result tables. Non-finite scores follow the
// put_number convention (null + "<key>_status"); `detail` is copied as given.
nlohmann::json to_json(const OptimizationResult& result);

}  // namespace walker
