#pragma once
// One gain set scored over K conditions (speeds, slopes, gravities...): the
// conditions are evaluated in parallel and their scores aggregated. This is how
// an optimisation whose NLopt phase is serial still uses every core.
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "search/bounded_objective.hpp"
#include "search/evaluator.hpp"

namespace walker {

enum class Aggregate {
  mean,  // average performance over the conditions
  min,   // worst case: a gain set is only as good as its worst condition
};

std::string to_string(Aggregate a);             // "mean" | "min"
Aggregate aggregate_from_string(const std::string& s);

struct MultiConditionOptions {
  Aggregate aggregate = Aggregate::mean;
  int threads = 0;  // for the conditions of one gain set; 0 = OpenMP default
  std::string good_status = "ok";  // the status of a result without trouble ("walking" for trials)
  // Bounds of one condition's score, for the early stop of the bounded objective below
  // (e.g. 1.1 and 0 for the gain score of experiments/studies/gain_objective.hpp).
  double max_condition_score = std::numeric_limits<double>::infinity();
  double min_condition_score = -std::numeric_limits<double>::infinity();
};

// Returns an objective of the gains alone. For a gain row g with id i it calls
//   trial(concat(g, conditions[k]), i * K + k)        for k = 0..K-1
// (so `trial` sees gains and condition values in one row, and ids stay unique and
// deterministic), in parallel, then aggregates in condition order:
//   - if any condition's result is an error -> status "error: condition k: ...",
//     score NaN;
//   - otherwise score = mean or min of the K scores; status options.good_status when
//     all are, else "condition k: <status>" for the first that is not.
// detail = {"aggregate": "mean", "conditions": [{"condition", "score", "status",
// "detail"}, ...]}. A name in both the gains and a condition is an error row.
// Nested inside another OpenMP region (e.g. parallel local starts), the
// conditions run on one thread unless nested parallelism is enabled; results
// are the same either way.
EvaluateFn make_multi_condition_objective(EvaluateFn trial, std::vector<ParamRow> conditions,
                                          MultiConditionOptions options = {});

// The same objective, able to stop early (search/bounded_objective.hpp). With stop_below =
// -infinity, or without finite max/min_condition_score, it is exactly the objective above.
// Otherwise the conditions run one after another, in order (so where it stops does not
// depend on the thread count), and after condition k it stops when even the best case
// cannot reach stop_below:
//   mean: (sum_{j<=k} s_j + (K-1-k) max_condition_score) / K < stop_below
//   min:  min_{j<=k} s_j < stop_below
// A stopped row has status "stopped after condition k: <bound>", as score the lower bound
//   mean: (sum_{j<=k} s_j + (K-1-k) min_condition_score) / K,  min: min(min_{j<=k} s_j, min_condition_score)
// and, in detail.conditions, {"condition", "status": "not run"} for the conditions skipped.
// An error in a condition stops the row as an error row (as above). The completed
// conditions' results are never changed.
BoundedEvaluateFn make_bounded_multi_condition_objective(EvaluateFn trial, std::vector<ParamRow> conditions,
                                                         MultiConditionOptions options = {});

}  // namespace walker
