// The sanity conditions on a model, stated without the thesis's tables: the hip reflex's
// "reverse" sense topples the x1.0 walk that the open loop keeps, and grows the roll it answers;
// "restore" keeps the walk and shrinks it.
#include <gtest/gtest.h>

#include "experiments/studies/sanity.hpp"

namespace walker {
namespace {

std::shared_ptr<const LearnedGait> gait() {
  static const auto g = load_gait(std::string(WALKER_SOURCE_DIR) + "/core/data/hoap2_gait.json");
  return g;
}

SanityDesign hip_only(double tilt_ratio_max = 1.1) {
  SanityDesign d;
  d.text = "test";
  d.repeats = 3;
  d.tilt_ratio_max = tilt_ratio_max;
  d.reflexes = {{"hip", "roll"}};
  return d;
}

TrialSetup hip_sense(const char* sense) {
  TrialSetup s;
  s.set_text("hip_sense", sense);
  return s;
}

TEST(Sanity, ReverseHipTopplesTheWalkThatStands) {
  const SanityVerdict v = check_sanity(hip_only(), hip_sense("reverse"), gait(), 2, 9.0);
  EXPECT_FALSE(v.passed);
  ASSERT_FALSE(v.failures.empty());
  EXPECT_NE(v.failures[0].find("hip: falls at 3 of the 3 phases"), std::string::npos) << v.failures[0];
  EXPECT_EQ(v.trials, 6u);
}

TEST(Sanity, RestoreHipKeepsTheWalkAndShrinksTheRoll) {
  const SanityVerdict v = check_sanity(hip_only(), hip_sense("restore"), gait(), 2, 9.0);
  EXPECT_TRUE(v.passed) << (v.failures.empty() ? "" : v.failures[0]);
  EXPECT_LT(v.detail["reflexes"]["hip"]["tilt_rms_ratio"].get<double>(), 1.0);
}

TEST(Sanity, ReverseHipGrowsTheRollBeforeItFalls) {
  // Over 4 s both walk: the tilt condition alone decides.
  const SanityVerdict v = check_sanity(hip_only(), hip_sense("reverse"), gait(), 2, 4.0);
  EXPECT_FALSE(v.passed);
  ASSERT_FALSE(v.failures.empty());
  EXPECT_NE(v.failures[0].find("grows the roll sway"), std::string::npos) << v.failures[0];
  EXPECT_GT(v.detail["reflexes"]["hip"]["tilt_rms_ratio"].get<double>(), 1.1);
}

}  // namespace
}  // namespace walker
