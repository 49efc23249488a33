#pragma once
// An objective that may stop early once its result can no longer reach a threshold.
//
// Why: a search only needs to know whether a point beats its incumbent. A point scored over
// several conditions (start phases, speeds) whose first conditions already fell can often
// be ranked below the incumbent before the rest run: with every remaining condition at its
// highest possible score the aggregate still stays below it. Skipping those conditions saves
// trials without changing any trial that does run.
//
// Contract (BoundedEvaluateFn(row, row_index, stop_below)):
//  - the same purity rules as EvaluateFn (search/evaluator.hpp); stop_below is an input, so the
//    caller must choose it deterministically (the optimiser does: see search/optimizer.hpp);
//  - stop_below = -infinity: never stop; the result is exactly the EvaluateFn's;
//  - a stopped evaluation has status starting with "stopped" and, as its score, a LOWER BOUND
//    of the score the full evaluation would have had, and that bound is below stop_below;
//    its detail says which parts ran. It is never passed off as a completed result.
#include <cstddef>
#include <functional>
#include <limits>
#include <string>

#include "search/evaluator.hpp"

namespace walker {

using BoundedEvaluateFn =
    std::function<Evaluation(const ParamRow& row, std::size_t row_index, double stop_below)>;

constexpr double kNeverStop = -std::numeric_limits<double>::infinity();

inline bool is_stopped(const std::string& status) { return status.rfind("stopped", 0) == 0; }
inline bool is_stopped(const Evaluation& e) { return is_stopped(e.status); }

// An EvaluateFn seen as a BoundedEvaluateFn that never stops.
inline BoundedEvaluateFn never_stopping(EvaluateFn fn) {
  return [fn = std::move(fn)](const ParamRow& row, std::size_t id, double) { return fn(row, id); };
}

}  // namespace walker
