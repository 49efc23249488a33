#include "search/multi_condition.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/number_format.hpp"
#include "search/parallel_evaluate.hpp"

namespace walker {

std::string to_string(Aggregate a) { return a == Aggregate::min ? "min" : "mean"; }

Aggregate aggregate_from_string(const std::string& s) {
  if (s == "mean") return Aggregate::mean;
  if (s == "min") return Aggregate::min;
  throw std::invalid_argument("unknown aggregate '" + s + "' (expected \"mean\" or \"min\")");
}

namespace {

void validate_multi_condition(const EvaluateFn& trial, const std::vector<ParamRow>& conditions, const MultiConditionOptions& options) {
  if (!trial) throw std::invalid_argument("multi-condition objective: no trial function given");
  if (conditions.empty()) throw std::invalid_argument("multi-condition objective: no conditions given");
  resolve_thread_count(options.threads);  // validate now rather than on every call
}

// The aggregate of the first results.size() conditions (all of them unless stopped early).
Evaluation aggregate(const std::vector<Evaluation>& results, const std::vector<ParamRow>& conditions,
                     const MultiConditionOptions& options) {
  const std::size_t K = conditions.size();
  Evaluation out;
  out.status = options.good_status;
  nlohmann::json per = nlohmann::json::array();
  double sum = 0.0, worst = 0.0;
  for (std::size_t k = 0; k < results.size(); ++k) {
    const Evaluation& r = results[k];
    nlohmann::json entry = to_json(r);
    entry["condition"] = nlohmann::json::parse(conditions[k].to_json().dump());
    per.push_back(std::move(entry));
    const std::string tag = "condition " + std::to_string(k) + ": ";
    if (is_error(r)) {
      if (!is_error(out)) out.status = "error: " + tag + r.status;
      continue;
    }
    if (r.status != options.good_status && out.status == options.good_status) out.status = tag + r.status;
    sum += r.score;  // fixed order k = 0..K-1: the same rounding every time
    // Not std::min: a NaN score must poison the minimum, as it does the mean.
    if (k == 0 || std::isnan(r.score) || r.score < worst) worst = r.score;
  }
  out.score = is_error(out) ? std::nan("")
                            : (options.aggregate == Aggregate::mean ? sum / static_cast<double>(K) : worst);
  out.detail = {{"aggregate", to_string(options.aggregate)}, {"conditions", std::move(per)}};
  return out;
}

}  // namespace

EvaluateFn make_multi_condition_objective(EvaluateFn trial, std::vector<ParamRow> conditions,
                                          MultiConditionOptions options) {
  validate_multi_condition(trial, conditions, options);
  return [trial = std::move(trial), conditions = std::move(conditions), options](const ParamRow& gains,
                                                                                std::size_t id) {
    const std::size_t K = conditions.size();
    std::vector<ParamRow> rows;
    rows.reserve(K);
    for (const ParamRow& c : conditions) rows.push_back(concat(gains, c));  // throws on a clash -> error row

    // Ids id*K + k: unique per (gain set, condition), independent of scheduling.
    const EvaluateFn per_condition = [&](const ParamRow& row, std::size_t k) { return trial(row, id * K + k); };
    ParallelOptions popt;
    popt.threads = options.threads;
    return aggregate(parallel_evaluate(rows, per_condition, popt), conditions, options);
  };
}

BoundedEvaluateFn make_bounded_multi_condition_objective(EvaluateFn trial, std::vector<ParamRow> conditions,
                                                         MultiConditionOptions options) {
  const EvaluateFn full = make_multi_condition_objective(trial, conditions, options);
  const bool can_stop = std::isfinite(options.max_condition_score) && std::isfinite(options.min_condition_score);
  return [full, trial = std::move(trial), conditions = std::move(conditions), options, can_stop](
             const ParamRow& gains, std::size_t id, double stop_below) {
    if (!can_stop || !(stop_below > kNeverStop)) return full(gains, id);
    const std::size_t K = conditions.size();
    std::vector<ParamRow> rows;
    rows.reserve(K);
    for (const ParamRow& c : conditions) rows.push_back(concat(gains, c));  // throws on a clash -> error row
    std::vector<Evaluation> results;
    double sum = 0.0, worst = 0.0;
    for (std::size_t k = 0; k < K; ++k) {
      // The same id and row as the parallel version: a condition that runs gives the same result.
      results.push_back(evaluate_guarded(trial, rows[k], id * K + k));
      const Evaluation& r = results.back();
      if (is_error(r) || !std::isfinite(r.score)) return aggregate(results, conditions, options);
      sum += r.score;
      worst = k == 0 ? r.score : std::min(worst, r.score);
      const double left = static_cast<double>(K - 1 - k);
      const double upper = options.aggregate == Aggregate::mean
                               ? (sum + left * options.max_condition_score) / static_cast<double>(K)
                               : worst;
      if (k + 1 < K && upper < stop_below) {
        Evaluation out = aggregate(results, conditions, options);
        out.score = options.aggregate == Aggregate::mean
                        ? (sum + left * options.min_condition_score) / static_cast<double>(K)
                        : std::min(worst, options.min_condition_score);
        out.status = "stopped after condition " + std::to_string(k) + ": at most " + significant_text(upper, 6) +
                     " < incumbent";
        for (std::size_t j = k + 1; j < K; ++j)
          out.detail["conditions"].push_back(
              {{"condition", nlohmann::json::parse(conditions[j].to_json().dump())}, {"status", "not run"}});
        out.detail["stopped"] = true;
        return out;
      }
    }
    return aggregate(results, conditions, options);
  };
}

}  // namespace walker
