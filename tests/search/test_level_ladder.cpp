// The ladder climbs in order, carries each passing level's best, stops after `patience`
// failures in a row, and with a probe optimises only the levels the carried gains fail.
#include "search/level_ladder.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace walker {
namespace {

ParamRow point(double g) {
  ParamRow r;
  r.values = {{"g", g}};
  return r;
}

TEST(LevelLadder, WarmStartsFromTheLastPassAndStopsAfterPatienceFailures) {
  std::vector<double> warm_seen;
  // Levels 0..2 pass (best = level + 1), 3 and 4 fail, 5 would pass.
  const LadderOptimise optimise = [&](std::size_t level, const ParamRow& warm) {
    warm_seen.push_back(warm.size() ? warm.at("g") : -1.0);
    return LadderStep{level < 3 || level == 5, point(static_cast<double>(level) + 1.0)};
  };
  const auto one = climb_ladder(8, 1, ParamRow{}, LadderProbe{}, optimise);
  ASSERT_EQ(one.size(), 4u);  // stops at the first failure (level 3)
  EXPECT_FALSE(one.back().passes);
  EXPECT_EQ(warm_seen, (std::vector<double>{-1.0, 1.0, 2.0, 3.0}));
  for (const LadderVisit& v : one) EXPECT_TRUE(v.optimised && !v.probed);

  warm_seen.clear();
  const auto two = climb_ladder(8, 2, ParamRow{}, LadderProbe{}, optimise);
  ASSERT_EQ(two.size(), 5u);  // 3 and 4 fail in a row
  EXPECT_EQ(warm_seen.back(), 3.0);  // a failing level does not replace the carried gains
  EXPECT_THROW(climb_ladder(3, 0, ParamRow{}, LadderProbe{}, optimise), std::invalid_argument);
}

TEST(LevelLadder, AProbeThatPassesSavesTheOptimisation) {
  std::vector<std::size_t> optimised, probed;
  // The carried gains pass up to level 2; the optimisation at 3 finds g = 10, which passes 4
  // and 5; level 6 fails both.
  const LadderProbe probe = [&](std::size_t level, const ParamRow& carried) {
    probed.push_back(level);
    const bool ok = level < 3 || (carried.at("g") == 10.0 && level < 6);
    return LadderStep{ok, carried};
  };
  const LadderOptimise optimise = [&](std::size_t level, const ParamRow& warm) {
    optimised.push_back(level);
    EXPECT_EQ(warm.at("g"), level == 3 ? 0.5 : 10.0);  // warm-started from the carried gains
    return LadderStep{level < 6, point(10.0)};
  };
  const auto visits = climb_ladder(10, 1, point(0.5), probe, optimise);
  ASSERT_EQ(visits.size(), 7u);
  EXPECT_EQ(probed, (std::vector<std::size_t>{0, 1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(optimised, (std::vector<std::size_t>{3, 6}));
  EXPECT_TRUE(visits[3].probed && visits[3].optimised && visits[3].passes);
  EXPECT_FALSE(visits[4].optimised);
  EXPECT_FALSE(visits[6].passes);
  // No start point: the first level is optimised, the probe starts from its winner.
  probed.clear();
  optimised.clear();
  const LadderOptimise first = [&](std::size_t level, const ParamRow&) {
    optimised.push_back(level);
    return LadderStep{true, point(0.5)};
  };
  climb_ladder(2, 1, ParamRow{}, probe, first);
  EXPECT_EQ(optimised, (std::vector<std::size_t>{0}));
  EXPECT_EQ(probed, (std::vector<std::size_t>{1}));
}

TEST(LevelLadder, ACheapStepIsRefinedBeforeTheLadderStops) {
  // Level 2 passes only from a thorough winner of level 1; a cheap search passes levels 0, 1.
  std::vector<std::string> calls;
  const LadderOptimise optimise = [&](std::size_t level, const ParamRow& warm) {
    calls.push_back("opt " + std::to_string(level));
    const bool from_thorough = warm.size() && warm.at("g") >= 100.0;
    return LadderStep{level < 2 || (level == 2 && from_thorough), point(static_cast<double>(level)), false};
  };
  const LadderOptimise refine = [&](std::size_t level, const ParamRow& warm) {
    calls.push_back("refine " + std::to_string(level) + " from " + std::to_string(static_cast<int>(warm.at("g"))));
    return LadderStep{true, point(100.0 + static_cast<double>(level)), true};
  };
  const auto visits = climb_ladder(5, 1, point(-1.0), LadderProbe{}, optimise, refine);
  // 0, 1 pass cheaply; 2 fails; 1 is refined from what was carried into it (0's winner); 2
  // passes from it; 3 fails, and 2's winner came from a cheap search: 2 is refined from 101.
  EXPECT_EQ(calls, (std::vector<std::string>{"opt 0", "opt 1", "opt 2", "refine 1 from 0", "opt 2", "opt 3",
                                              "refine 2 from 101", "opt 3"}));
  ASSERT_EQ(visits.size(), 8u);
  EXPECT_TRUE(visits[3].refined && visits[3].level == 1u);
  EXPECT_TRUE(visits[4].retried && visits[4].passes);
  EXPECT_FALSE(visits.back().passes);
  // A thorough step is not refined: the ladder stops at once.
  calls.clear();
  const LadderOptimise thorough = [&](std::size_t level, const ParamRow&) {
    calls.push_back("opt " + std::to_string(level));
    return LadderStep{level < 1, point(0.0), true};
  };
  EXPECT_EQ(climb_ladder(5, 1, ParamRow{}, LadderProbe{}, thorough, refine).size(), 2u);
  EXPECT_EQ(calls.size(), 2u);
}

TEST(LevelLadder, StagesRunUntilOnePasses) {
  std::vector<std::size_t> stages_run;
  const LadderOptimise o = in_stages(3, [&](std::size_t level, const ParamRow& warm, std::size_t stage) {
    stages_run.push_back(stage);
    EXPECT_EQ(warm.at("g"), 2.0);  // every stage from the same warm start
    return LadderStep{stage >= level, point(static_cast<double>(stage))};
  });
  EXPECT_TRUE(o(0, point(2.0)).passes);
  EXPECT_EQ(stages_run, (std::vector<std::size_t>{0}));
  stages_run.clear();
  const LadderStep two = o(2, point(2.0));
  EXPECT_TRUE(two.passes);
  EXPECT_EQ(two.best.at("g"), 2.0);
  EXPECT_EQ(stages_run, (std::vector<std::size_t>{0, 1, 2}));
  stages_run.clear();
  EXPECT_FALSE(o(5, point(2.0)).passes);  // the last stage's step
  EXPECT_EQ(stages_run.size(), 3u);
  EXPECT_THROW(in_stages(0, [](std::size_t, const ParamRow&, std::size_t) { return LadderStep{}; }),
               std::invalid_argument);
}

}  // namespace
}  // namespace walker
