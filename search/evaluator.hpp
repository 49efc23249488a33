#pragma once
// The objective the search layer calls: one parameter row in, one Evaluation out.
// The real one will run a walker trial; tests use synthetic functions.
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <string>

#include <nlohmann/json.hpp>

#include "search/parameter_space.hpp"
#include "search/result_table.hpp"

namespace walker {

struct Evaluation {
  // Higher is better (the optimiser maximises). NaN when there is no score.
  double score = std::numeric_limits<double>::quiet_NaN();
  // Anything worth keeping per row (walk time, distance, fall reason...). Keep
  // numbers finite (JSON has no NaN/inf; see put_number in search/result_table.hpp).
  nlohmann::json detail;
  // "ok" for a normal result. Other statuses are allowed for normal domain
  // outcomes that still carry a valid score (e.g. "fell"). "error: <what>" marks
  // a failed evaluation (an exception); its score is not used.
  std::string status = "ok";
};

inline bool is_error(const std::string& status) { return status.rfind("error", 0) == 0; }
inline bool is_error(const Evaluation& e) { return is_error(e.status); }

// A score the optimiser may rank: finite and not from a failed evaluation.
inline bool is_usable(double score, const std::string& status) { return !is_error(status) && std::isfinite(score); }
inline bool is_usable(const Evaluation& e) { return is_usable(e.score, e.status); }

// {"score": .., "status": .., "detail": ..} and back (throws nlohmann::json
// exceptions on a malformed object).
inline nlohmann::json to_json(const Evaluation& e) {
  nlohmann::json j = {{"status", e.status}, {"detail", e.detail}};
  put_number(j, "score", e.score);
  return j;
}

inline Evaluation evaluation_from_json(const nlohmann::json& j) {
  Evaluation e;
  e.score = get_number(j, "score");
  e.status = j.at("status").get<std::string>();
  e.detail = j.at("detail");  // to_json always writes it (null when empty)
  return e;
}

// The objective. It MUST be a pure function of its inputs:
//  - the result depends only on (row, row_index) - no hidden state, no clock, no
//    shared RNG; if it needs randomness, seed it from the row and/or row_index;
//  - it is called concurrently from several threads, so anything it shares must
//    be read-only (or properly synchronised and without influence on results).
// That is what makes sweeps and optimisations bit-identical whatever the thread
// count and run order. row_index is the row's position in a sweep, or a unique,
// deterministic evaluation id in an optimisation. Throwing is allowed: the
// caller turns the exception into an "error: ..." Evaluation.
using EvaluateFn = std::function<Evaluation(const ParamRow& row, std::size_t row_index)>;

}  // namespace walker
