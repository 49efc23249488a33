#include "search/parallel_evaluate.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <thread>

namespace walker {
namespace {

std::vector<ParamRow> make_rows(std::size_t n) {
  std::vector<ParamRow> rows(n);
  for (std::size_t i = 0; i < n; ++i) rows[i].values = {{"x", 0.1 * static_cast<double>(i)}, {"y", 1.0 / (1.0 + i)}};
  return rows;
}

// A pure function with float work whose rounding would show any mix-up, and
// times that vary so later rows often finish before earlier ones.
Evaluation slow_pure(const ParamRow& row, std::size_t index) {
  std::this_thread::sleep_for(std::chrono::milliseconds((7 * (40 - index % 40)) % 9));
  Evaluation e;
  double acc = 0.0;
  for (int k = 1; k <= 1000; ++k) acc += std::sin(row.at("x") * k) / (k + row.at("y"));
  e.score = acc;
  e.detail = {{"row_index", index}, {"x", row.at("x")}};
  return e;
}

bool bit_equal(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(ParallelEvaluate, BitIdenticalAcrossThreadCountsAndInIndexOrder) {
  const auto rows = make_rows(40);
  ParallelOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const auto r1 = parallel_evaluate(rows, slow_pure, one);
  const auto r2 = parallel_evaluate(rows, slow_pure, two);
  ASSERT_EQ(r1.size(), rows.size());
  ASSERT_EQ(r2.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_TRUE(bit_equal(r1[i].score, r2[i].score)) << i;
    EXPECT_EQ(r1[i].detail, r2[i].detail) << i;
    EXPECT_EQ(r2[i].detail.at("row_index").get<std::size_t>(), i);
    EXPECT_EQ(r2[i].status, "ok");
  }
}

TEST(ParallelEvaluate, SubsetOfIndices) {
  const auto rows = make_rows(10);
  ParallelOptions two;
  two.threads = 2;
  const auto r = parallel_evaluate(rows, {7, 2, 5}, slow_pure, two);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0].detail.at("row_index"), 7);
  EXPECT_EQ(r[1].detail.at("row_index"), 2);
  EXPECT_EQ(r[2].detail.at("row_index"), 5);
  EXPECT_THROW(parallel_evaluate(rows, {10}, slow_pure, two), std::out_of_range);
}

TEST(ParallelEvaluate, ExceptionsBecomeErrorRowsAndOthersSurvive) {
  const auto rows = make_rows(12);
  const EvaluateFn fn = [](const ParamRow& row, std::size_t i) -> Evaluation {
    if (i == 3) throw std::runtime_error("simulation diverged");
    if (i == 8) throw 42;  // not even a std::exception
    return slow_pure(row, i);
  };
  ParallelOptions two;
  two.threads = 2;
  const auto r = parallel_evaluate(rows, fn, two);
  ASSERT_EQ(r.size(), 12u);
  EXPECT_EQ(r[3].status, "error: simulation diverged");
  EXPECT_TRUE(std::isnan(r[3].score));
  EXPECT_TRUE(is_error(r[8]));
  for (std::size_t i = 0; i < r.size(); ++i)
    if (i != 3 && i != 8) {
      EXPECT_EQ(r[i].status, "ok") << i;
      EXPECT_TRUE(bit_equal(r[i].score, slow_pure(rows[i], i).score)) << i;
    }
}

TEST(ParallelEvaluate, CallbackIsSerialisedAndCountsEveryRow) {
  const auto rows = make_rows(30);
  std::atomic<int> in_callback{0};
  std::atomic<int> overlaps{0};
  std::vector<std::size_t> seen_done;
  std::vector<int> seen_rows(rows.size(), 0);
  ParallelOptions opt;
  opt.threads = 2;
  opt.on_result = [&](std::size_t index, const Evaluation&, std::size_t done, std::size_t total) {
    if (in_callback.fetch_add(1) != 0) ++overlaps;
    std::this_thread::sleep_for(std::chrono::microseconds(300));  // widen the window for an overlap
    seen_done.push_back(done);
    ++seen_rows[index];
    EXPECT_EQ(total, rows.size());
    in_callback.fetch_sub(1);
  };
  parallel_evaluate(rows, slow_pure, opt);
  EXPECT_EQ(overlaps.load(), 0);
  ASSERT_EQ(seen_done.size(), rows.size());
  for (std::size_t k = 0; k < seen_done.size(); ++k) EXPECT_EQ(seen_done[k], k + 1);
  for (int c : seen_rows) EXPECT_EQ(c, 1);
}

TEST(ParallelEvaluate, CallbackFailureIsRethrownAfterTheWorkersStop) {
  const auto rows = make_rows(20);
  ParallelOptions opt;
  opt.threads = 2;
  opt.on_result = [](std::size_t, const Evaluation&, std::size_t done, std::size_t) {
    if (done == 3) throw std::runtime_error("disk full");
  };
  EXPECT_THROW(parallel_evaluate(rows, slow_pure, opt), std::runtime_error);
}

TEST(ParallelEvaluate, RejectsNegativeThreadCount) {
  ParallelOptions opt;
  opt.threads = -1;
  EXPECT_THROW(parallel_evaluate(make_rows(2), slow_pure, opt), std::invalid_argument);
  EXPECT_GE(resolve_thread_count(0), 1);
}

}  // namespace
}  // namespace walker
