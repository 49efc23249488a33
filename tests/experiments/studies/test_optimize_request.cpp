// What `walker optimize` is asked: the config file read strictly, condition lists checked by
// their settings' ranges, and the search built from the settings with every cross-check.
#include <gtest/gtest.h>

#include <fstream>

#include "core/config_reader.hpp"
#include "core/usage_error.hpp"
#include "experiments/studies/optimize_request.hpp"
#include "tests/temp_dir_test.hpp"

namespace walker {
namespace {

class OptimizeRequest : public testing::TempDirTest {
 protected:
  std::string config(const std::string& text) {
    const std::string path = (dir / "optimize.json").string();
    std::ofstream(path) << text;
    return path;
  }
};

template <typename F>
std::string usage_message(F f) {
  try {
    f();
  } catch (const UsageError& e) {
    return e.what();
  }
  return "(no UsageError)";
}

TEST_F(OptimizeRequest, DefaultsAreSectionThreesSpeedAndTheThreeGainSpace) {
  const OptimizeSettings s;
  ASSERT_EQ(s.lists.size(), 1u);
  EXPECT_EQ(s.lists[0].first, "speed");
  EXPECT_EQ(s.lists[0].second, std::vector<double>({1.1}));
  EXPECT_EQ(s.space, kThreeGainSpace);
}

TEST_F(OptimizeRequest, ConfigReplacesListsAndSearchSettings) {
  OptimizeSettings s;
  read_optimize_config(config(R"({"reflexes": {"ankle": true, "knee": true, "sagittal": true},
      "conditions": {"speed": [1.2, 1.3], "slope_deg": [2]}, "budget": 12, "goal": "walk",
      "space": [{"name": "B_ankle", "lower": 0.01, "upper": 1, "scale": "log"}]})"), s);
  ASSERT_EQ(s.lists.size(), 2u);
  EXPECT_EQ(s.lists[0].second, std::vector<double>({1.2, 1.3}));
  EXPECT_EQ(s.lists[1].first, "slope_deg");
  EXPECT_EQ(s.budget, 12);
  EXPECT_EQ(s.space, "B_ankle:0.01:1:log");
  const GainSearchSpec spec = make_gain_search_spec(s);
  EXPECT_EQ(spec.conditions.size(), 2u);
  EXPECT_EQ(spec.optimizer.budget, 12u);
  ASSERT_EQ(spec.space.dimensions().size(), 1u);
  EXPECT_EQ(spec.space.dimensions()[0].name, "B_ankle");
}

TEST_F(OptimizeRequest, ConfigIsStrict) {
  OptimizeSettings s;
  EXPECT_THROW(read_optimize_config(config(R"({"budgett": 3})"), s), ConfigError);
  EXPECT_THROW(read_optimize_config(config(R"({"conditions": {"speed": [9]}})"), s), ConfigError);
  EXPECT_THROW(read_optimize_config(config(R"({"condition": {"duration_s": 5}})"), s), ConfigError);
  EXPECT_THROW(read_optimize_config(config(R"({"space": "B_nothing:0:1"})"), s), ConfigError);
}

TEST_F(OptimizeRequest, ConditionValuesAreCheckedByTheirSettingsRange) {
  OptimizeSettings s;
  EXPECT_NE(usage_message([&] { set_condition_list(s, "speed", {1.1, 99}, "--speed"); }).find("--speed: 99 is outside"),
            std::string::npos);
  EXPECT_NE(usage_message([&] { set_condition_list(s, "slope_deg", {}, "--slope_deg"); }).find("empty list"),
            std::string::npos);
  set_condition_list(s, "speed", {1.2}, "--speed");
  EXPECT_EQ(s.lists.size(), 1u);
  EXPECT_EQ(s.lists[0].second, std::vector<double>({1.2}));
  EXPECT_NO_THROW(check_condition_values("start_phase_rad", {0.5, 1.5}, "--check_phases_rad"));
  EXPECT_THROW(check_condition_values("start_phase_rad", {40}, "--check_phases_rad"), UsageError);
}

TEST_F(OptimizeRequest, SearchCrossChecksNameTheOption) {
  OptimizeSettings s;
  s.base.set("ankle", 1.0);
  s.space = "B_ankle:0.01:1:log";
  EXPECT_NO_THROW(make_gain_search_spec(s));
  s.space = "B_knee:10:100";  // the knee reflex is off
  EXPECT_NE(usage_message([&] { make_gain_search_spec(s); }).find("--space: searching B_knee does nothing"),
            std::string::npos);
  s.space = "speed:1:1.2";
  EXPECT_NE(usage_message([&] { make_gain_search_spec(s); }).find("searched and also given as a condition list"),
            std::string::npos);
  s.space = "B_ankle:0.01:1:log";
  s.aggregate = "median";
  EXPECT_NE(usage_message([&] { make_gain_search_spec(s); }).find("--aggregate"), std::string::npos);
  s.aggregate = "mean";
  s.goal = "run";
  EXPECT_NE(usage_message([&] { make_gain_search_spec(s); }).find("--goal"), std::string::npos);
}

TEST_F(OptimizeRequest, StartFromBaseClampsTheFixedGainsIntoTheSpace) {
  OptimizeSettings s;
  s.base.set("ankle", 1.0);
  s.base.set("B_ankle", 5.0);
  s.space = "B_ankle:0.01:1:log";
  s.start_from_base = true;
  const GainSearchSpec spec = make_gain_search_spec(s);
  ASSERT_EQ(spec.optimizer.initial_points.size(), 1u);
  EXPECT_EQ(spec.optimizer.initial_points[0].at("B_ankle"), 1.0);
}

TEST_F(OptimizeRequest, SettingsJsonNamesEverySetting) {
  OptimizeSettings s;
  const auto j = optimize_settings_json(s);
  for (const char* k : {"base", "condition_lists", "space", "budget", "aggregate", "goal", "search_duration_s",
                        "final_duration_s", "finalists", "check_phases_rad", "local_starts", "global_fraction",
                        "start_from_base"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["condition_lists"]["speed"].dump(), "[1.1]");
}

}  // namespace
}  // namespace walker
