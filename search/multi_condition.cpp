#include "search/multi_condition.hpp"

#include <cmath>
#include <stdexcept>

#include "search/parallel_evaluate.hpp"

namespace walker {

std::string to_string(Aggregate a) { return a == Aggregate::min ? "min" : "mean"; }

Aggregate aggregate_from_string(const std::string& s) {
  if (s == "mean") return Aggregate::mean;
  if (s == "min") return Aggregate::min;
  throw std::invalid_argument("unknown aggregate '" + s + "' (expected \"mean\" or \"min\")");
}

EvaluateFn make_multi_condition_objective(EvaluateFn trial, std::vector<ParamRow> conditions,
                                          MultiConditionOptions options) {
  if (!trial) throw std::invalid_argument("multi-condition objective: no trial function given");
  if (conditions.empty()) throw std::invalid_argument("multi-condition objective: no conditions given");
  resolve_thread_count(options.threads);  // validate now rather than on every call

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
    const std::vector<Evaluation> results = parallel_evaluate(rows, per_condition, popt);

    Evaluation out;
    out.status = options.good_status;
    nlohmann::json per = nlohmann::json::array();
    double sum = 0.0, worst = 0.0;
    for (std::size_t k = 0; k < K; ++k) {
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
  };
}

}  // namespace walker
