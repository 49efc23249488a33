// The fast scaling-laws plan: one chain per seed, warm-started from the speed below, stopped
// after `patience` non-walking speeds; held-out speeds alone; the same for any thread count.
#include "experiments/studies/speed_chains.hpp"

#include <gtest/gtest.h>

#include <stdexcept>


namespace walker {
namespace {

// A fake search: best = warm g + speed (or speed alone); seed 1 walks below 1.12, the others below 1.17.
GainSearchOutcome fake(double speed, std::uint64_t seed, const ParamRow& warm) {
  GainSearchOutcome o;
  o.best.values = {{"g", (warm.size() ? warm.at("g") : 0.0) + speed}};
  o.final_walks = speed < (seed == 1 ? 1.12 : 1.17);
  return o;
}

TEST(SpeedChains, ClimbPerSeedFromTheNeighbourAndStopAtPatience) {
  const std::vector<double> grid = {1.0, 1.05, 1.1, 1.15, 1.2, 1.25, 1.3};
  const auto passes = [](const GainSearchOutcome& o) { return o.final_walks; };
  const auto runs = run_speed_chains(grid, {1, 2}, {1.125}, 1, 1, fake, passes);
  // Seed 1 walks below 1.15: 1.0, 1.05, 1.1 walk, 1.15 fails. Seed 2 walks below 1.2.
  ASSERT_EQ(runs.size(), 4u + 5u + 2u);
  EXPECT_EQ(runs[0].seed, 1u);
  EXPECT_FALSE(runs[0].warm_started);
  EXPECT_TRUE(runs[1].warm_started);
  EXPECT_DOUBLE_EQ(runs[2].outcome.best.at("g"), 1.0 + 1.05 + 1.1);  // carried along the chain
  EXPECT_DOUBLE_EQ(runs[3].speed, 1.15);
  EXPECT_FALSE(runs[3].walks);
  EXPECT_EQ(runs[4].seed, 2u);
  EXPECT_DOUBLE_EQ(runs[8].speed, 1.2);
  EXPECT_TRUE(runs[9].heldout && runs[10].heldout);
  EXPECT_FALSE(runs[9].warm_started);
  EXPECT_EQ(runs[9].seed, 1u);
  EXPECT_EQ(runs[10].seed, 2u);
  // Patience 2: each chain goes one speed further.
  EXPECT_EQ(run_speed_chains(grid, {1, 2}, {}, 2, 1, fake, passes).size(), 5u + 6u);
  EXPECT_THROW(run_speed_chains(grid, {1}, {}, 0, 1, fake, passes), std::invalid_argument);
}

TEST(SpeedChains, SameRunsForAnyThreadCountAndFailuresSurface) {
  const std::vector<double> grid = {1.0, 1.05, 1.1, 1.15, 1.2};
  const auto passes = [](const GainSearchOutcome& o) { return o.final_walks; };
  const auto a = run_speed_chains(grid, {1, 2, 3}, {1.025, 1.3}, 1, 1, fake, passes);
  const auto b = run_speed_chains(grid, {1, 2, 3}, {1.025, 1.3}, 1, 4, fake, passes);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].speed, b[i].speed);
    EXPECT_EQ(a[i].seed, b[i].seed);
    EXPECT_EQ(a[i].outcome.best, b[i].outcome.best);
  }
  const SpeedOptimise throwing = [](double speed, std::uint64_t seed, const ParamRow& warm) {
    if (speed > 1.07) throw std::runtime_error("boom");
    return fake(speed, seed, warm);
  };
  EXPECT_THROW(run_speed_chains(grid, {1, 2}, {}, 1, 2, throwing, passes), std::runtime_error);
}

}  // namespace
}  // namespace walker
