// --strategy full|fast: the names, and a ConfigError naming the option for anything else.
#include "experiments/studies/study_strategy.hpp"

#include <gtest/gtest.h>

#include <string>

#include "core/config_reader.hpp"

namespace walker {
namespace {

TEST(StudyStrategy, NamesAndErrors) {
  EXPECT_EQ(study_strategy_from_string("full"), StudyStrategy::full);
  EXPECT_EQ(study_strategy_from_string("fast"), StudyStrategy::fast);
  EXPECT_EQ(to_string(StudyStrategy::fast), "fast");
  try {
    study_strategy_from_string("quick");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("--strategy"), std::string::npos);
  }
}

}  // namespace
}  // namespace walker
