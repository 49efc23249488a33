// A trial's result as JSON: its status and cause, every trial measure of the registry in its
// order (a non-finite one as null with its _status), then the counts.
#include <gtest/gtest.h>

#include <cmath>

#include "search/trial_json.hpp"
#include "sim/measure_registry.hpp"

namespace walker {
namespace {

TEST(TrialJson, TheMeasuresAreTheRegistrys) {
  TrialResult r;
  r.turn_radius_m = std::nan("");
  r.cost_of_transport = INFINITY;
  const nlohmann::ordered_json j = to_json(r);
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  std::vector<std::string> expected = {"status", "fall_cause"};
  for (const Measure& m : measure_registry()) {
    if (m.scope != MeasureScope::trial) continue;
    expected.push_back(m.name);
    if (m.name == "turn_radius_m" || m.name == "cost_of_transport") expected.push_back(m.name + "_status");
  }
  expected.push_back("steps_taken");
  expected.push_back("physics_steps");
  EXPECT_EQ(keys, expected);
  EXPECT_EQ(j["cost_of_transport_status"], "inf");
  EXPECT_TRUE(j["turn_radius_m"].is_null());
}

}  // namespace
}  // namespace walker
