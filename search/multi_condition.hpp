#pragma once
// One gain set scored over K conditions (speeds, slopes, gravities...): the
// conditions are evaluated in parallel and their scores aggregated. This is how
// an optimisation whose NLopt phase is serial still uses every core.
#include <cstddef>
#include <string>
#include <vector>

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

}  // namespace walker
