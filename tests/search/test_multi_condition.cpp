#include "search/multi_condition.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace walker {
namespace {

ParamRow row(std::vector<std::pair<std::string, double>> v) {
  ParamRow r;
  r.values = std::move(v);
  return r;
}

const std::vector<ParamRow> kConditions = {row({{"speed", 0.1}}), row({{"speed", 0.2}}), row({{"speed", 0.4}})};

// score = gain * speed; records the id it was called with.
Evaluation trial(const ParamRow& r, std::size_t id) {
  Evaluation e;
  e.score = r.at("B_ankle") * r.at("speed");
  e.detail = {{"id", id}};
  if (r.at("speed") > 0.3 && r.at("B_ankle") > 5) e.status = "fell";
  return e;
}

TEST(MultiCondition, MeanAndMinInConditionOrder) {
  MultiConditionOptions mean_opt, min_opt;
  min_opt.aggregate = Aggregate::min;
  const auto mean = make_multi_condition_objective(trial, kConditions, mean_opt)(row({{"B_ankle", 2.0}}), 5);
  const auto min = make_multi_condition_objective(trial, kConditions, min_opt)(row({{"B_ankle", 2.0}}), 5);
  EXPECT_DOUBLE_EQ(mean.score, (0.2 + 0.4 + 0.8) / 3.0);
  EXPECT_DOUBLE_EQ(min.score, 0.2);
  EXPECT_EQ(mean.status, "ok");
  const auto& per = mean.detail.at("conditions");
  ASSERT_EQ(per.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(per[k].at("detail").at("id"), 5 * 3 + k);  // id * K + k
    EXPECT_EQ(per[k].at("condition").at("speed"), kConditions[k].at("speed"));
  }
}

TEST(MultiCondition, SameResultForAnyThreadCount) {
  MultiConditionOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const auto a = make_multi_condition_objective(trial, kConditions, one)(row({{"B_ankle", 1.0 / 3.0}}), 0);
  const auto b = make_multi_condition_objective(trial, kConditions, two)(row({{"B_ankle", 1.0 / 3.0}}), 0);
  EXPECT_EQ(a.score, b.score);
  EXPECT_EQ(a.detail, b.detail);
}

TEST(MultiCondition, StatusesAndErrors) {
  const auto fn = make_multi_condition_objective(trial, kConditions);
  const auto fell = fn(row({{"B_ankle", 10.0}}), 0);
  EXPECT_EQ(fell.status, "condition 2: fell");  // a domain outcome: the score still counts
  EXPECT_NEAR(fell.score, (1.0 + 2.0 + 4.0) / 3.0, 1e-12);

  const EvaluateFn throwing = [](const ParamRow& r, std::size_t id) {
    if (r.at("speed") == 0.2) throw std::runtime_error("diverged");
    return trial(r, id);
  };
  const auto err = make_multi_condition_objective(throwing, kConditions)(row({{"B_ankle", 1.0}}), 0);
  EXPECT_EQ(err.status, "error: condition 1: error: diverged");
  EXPECT_TRUE(std::isnan(err.score));
  const auto& failed = err.detail.at("conditions").at(1);
  EXPECT_TRUE(failed.at("score").is_null());  // JSON-safe: no raw NaN in the detail
  EXPECT_EQ(failed.at("score_status"), "nan");

  // The gains may not set a condition's parameter.
  EXPECT_THROW(fn(row({{"B_ankle", 1.0}, {"speed", 1.0}}), 0), std::invalid_argument);
  EXPECT_THROW(make_multi_condition_objective(trial, {}), std::invalid_argument);
}

}  // namespace
}  // namespace walker
