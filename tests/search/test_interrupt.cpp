// A Ctrl-C flag stops parallel_evaluate between rows: nothing new starts, Interrupted is thrown.
#include <gtest/gtest.h>

#include <atomic>

#include "search/interrupt.hpp"
#include "search/parallel_evaluate.hpp"

using namespace walker;

namespace {

std::vector<ParamRow> rows(int n) {
  std::vector<ParamRow> out(n);
  for (int i = 0; i < n; ++i) out[i].values = {{"x", static_cast<double>(i)}};
  return out;
}

}  // namespace

TEST(Interrupt, RequestStopsTheLoopAndThrows) {
  clear_interrupt();
  std::atomic<int> calls{0};
  std::atomic<int> reported{0};
  ParallelOptions o;
  o.threads = 1;
  o.on_result = [&](std::size_t, const Evaluation&, std::size_t, std::size_t) { ++reported; };
  // The third row asks to stop: it finishes and is reported, no later row starts.
  const EvaluateFn fn = [&](const ParamRow&, std::size_t k) {
    ++calls;
    if (k == 2) request_interrupt();
    Evaluation e;
    e.score = 1.0;
    return e;
  };
  EXPECT_THROW(parallel_evaluate(rows(10), fn, o), Interrupted);
  EXPECT_EQ(calls.load(), 3);
  EXPECT_EQ(reported.load(), 3);
  clear_interrupt();
  EXPECT_FALSE(interrupt_requested());
  const EvaluateFn plain = [](const ParamRow&, std::size_t) { return Evaluation{}; };
  EXPECT_EQ(parallel_evaluate(rows(4), plain, o).size(), 4u);
}

TEST(Interrupt, NestedStopIsNotAnErrorRow) {
  clear_interrupt();
  const EvaluateFn fn = [](const ParamRow&, std::size_t) -> Evaluation { throw Interrupted{}; };
  EXPECT_EQ(evaluate_guarded(fn, rows(1)[0], 0).status, kInterruptedStatus);
}
