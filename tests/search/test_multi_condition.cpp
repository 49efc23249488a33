#include "search/multi_condition.hpp"

#include <gtest/gtest.h>

#include <atomic>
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

namespace walker {
namespace {

MultiConditionOptions bounded_options(Aggregate a = Aggregate::mean) {
  MultiConditionOptions o;
  o.aggregate = a;
  o.max_condition_score = 1.0;
  o.min_condition_score = 0.0;
  return o;
}

// Scores in [0, 1]: condition k scores s_k from the row.
Evaluation scored(const ParamRow& r, std::size_t id) {
  Evaluation e;
  const std::size_t k = id % 3;
  e.score = r.at(k == 0 ? "a" : k == 1 ? "b" : "c");
  e.detail = {{"id", id}};
  return e;
}

const std::vector<ParamRow> kThree = {ParamRow{}, ParamRow{}, ParamRow{}};

TEST(BoundedMultiCondition, NeverStoppingIsExactlyTheObjective) {
  const auto plain = make_multi_condition_objective(scored, kThree, bounded_options());
  const auto bounded = make_bounded_multi_condition_objective(scored, kThree, bounded_options());
  const ParamRow g = row({{"a", 0.1}, {"b", 0.7}, {"c", 0.3}});
  const Evaluation p = plain(g, 4), never = bounded(g, 4, kNeverStop), low = bounded(g, 4, 0.2);
  EXPECT_EQ(p.score, never.score);
  EXPECT_EQ(p.detail, never.detail);
  EXPECT_EQ(p.score, low.score);  // a reachable incumbent: everything runs, in order
  EXPECT_EQ(p.detail, low.detail);
  EXPECT_EQ(low.status, "ok");
}

TEST(BoundedMultiCondition, StopsOnceTheBestCaseCannotReachTheIncumbent) {
  std::atomic<int> calls{0};
  const EvaluateFn counted = [&](const ParamRow& r, std::size_t id) {
    ++calls;
    return scored(r, id);
  };
  const auto fn = make_bounded_multi_condition_objective(counted, kThree, bounded_options());
  const ParamRow g = row({{"a", 0.1}, {"b", 0.7}, {"c", 0.3}});
  // After a: at most (0.1 + 2) / 3 = 0.7 < 0.8.
  const Evaluation e = fn(g, 4, 0.8);
  EXPECT_EQ(calls.load(), 1);
  EXPECT_TRUE(is_stopped(e));
  EXPECT_EQ(e.status.rfind("stopped after condition 0", 0), 0u);
  EXPECT_DOUBLE_EQ(e.score, 0.1 / 3.0);  // the lower bound: the others at 0
  EXPECT_LE(e.score, make_multi_condition_objective(scored, kThree, bounded_options())(g, 4).score);
  const auto& per = e.detail.at("conditions");
  ASSERT_EQ(per.size(), 3u);
  EXPECT_EQ(per[0].at("detail").at("id"), 4 * 3);  // the condition that ran: its own result and id
  EXPECT_EQ(per[1].at("status"), "not run");
  EXPECT_EQ(per[2].at("status"), "not run");
  // After a and b: at most (0.8 + 1) / 3 = 0.6 < 0.65, but after a alone 0.7 >= 0.65.
  calls = 0;
  const Evaluation f = fn(g, 4, 0.65);
  EXPECT_EQ(calls.load(), 2);
  EXPECT_DOUBLE_EQ(f.score, 0.8 / 3.0);
  // The minimum: stops as soon as one condition is below the incumbent.
  const auto mn = make_bounded_multi_condition_objective(scored, kThree, bounded_options(Aggregate::min));
  const Evaluation m = mn(g, 0, 0.2);
  EXPECT_TRUE(is_stopped(m));
  EXPECT_DOUBLE_EQ(m.score, 0.0);  // min(0.1, the floor)
  // Without finite bounds it never stops.
  const auto unbounded = make_bounded_multi_condition_objective(scored, kThree, MultiConditionOptions{});
  EXPECT_FALSE(is_stopped(unbounded(g, 0, 0.99)));
}

}  // namespace
}  // namespace walker
