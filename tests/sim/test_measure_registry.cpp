// The measures: one declaration each, names that clash with nothing, each trial measure read from
// the kernel's result, and the cost of transport as its declaration says.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "sim/measure_registry.hpp"
#include "sim/trial.hpp"

namespace walker {
namespace {

TEST(MeasureRegistry, NamesAreUniqueAndClashWithNoSetting) {
  std::set<std::string> names;
  for (const Measure& m : measure_registry()) {
    EXPECT_TRUE(names.insert(m.name).second) << m.name << " declared twice";
    EXPECT_EQ(trial_registry()->find(m.name), nullptr) << m.name << " is a setting's name too";
    EXPECT_FALSE(m.unit.empty()) << m.name;
    EXPECT_FALSE(m.how.empty()) << m.name;
    EXPECT_EQ(find_measure(m.name), &m);
  }
  EXPECT_EQ(find_measure("energy"), nullptr);
  EXPECT_EQ(measure_names().size(), measure_registry().size());
}

TEST(MeasureRegistry, ATrialMeasureIsAFieldOrDerivedARowMeasureNamesItsKind) {
  for (const Measure& m : measure_registry()) {
    if (m.scope == MeasureScope::trial) {
      EXPECT_TRUE((m.field != nullptr) != (m.derive != nullptr)) << m.name << ": exactly one of field and derive";
      EXPECT_TRUE(m.spec_kind.empty()) << m.name;
    } else {
      EXPECT_EQ(m.field, nullptr) << m.name;
      EXPECT_EQ(m.derive, nullptr) << m.name;
      EXPECT_FALSE(m.repeat_column) << m.name;
      EXPECT_TRUE(m.spec_kind == "stand" || m.spec_kind == "best_frequency") << m.name;
      EXPECT_THROW(m.of(TrialResult{}), std::logic_error);
    }
  }
}

TEST(MeasureRegistry, EveryFieldIsReadFromItsOwnMember) {
  // Distinct values in every field: each measure reads its own.
  TrialResult r;
  double v = 1.0;
  for (const Measure& m : measure_registry())
    if (m.field) r.*m.field = (v += 1.0);
  std::set<double> seen;
  for (const Measure& m : measure_registry())
    if (m.field) {
      EXPECT_TRUE(seen.insert(m.of(r)).second) << m.name << " reads another's field";
    }
  EXPECT_EQ(find_measure("walk_time_s")->of(r), r.walk_time_s);
  EXPECT_EQ(find_measure("energy_J")->of(r), r.energy_J);
  EXPECT_EQ(find_measure("cost_of_transport")->of(r), r.cost_of_transport);
}

TEST(MeasureRegistry, CostOfTransportIsEnergyPerWeightAndMetre) {
  const auto gait = load_gait(std::string(WALKER_SOURCE_DIR) + "/core/data/hoap2_gait.json");
  for (const char* g : {"9.81", "4"}) {
    TrialSetup s;
    s.set_text("duration_s", "4");
    s.set_text("gravity_mps2", g);
    const TrialResult r = run_trial(hoap2_model(), gait, s);
    ASSERT_GT(std::abs(r.distance_m), 0.01) << g;
    EXPECT_GT(r.energy_J, 0.0);
    const double weight_N = hoap2_model().total_mass_kg() * s.number("gravity_mps2");
    EXPECT_DOUBLE_EQ(r.cost_of_transport, r.energy_J / (weight_N * std::abs(r.distance_m))) << g;
  }
}

}  // namespace
}  // namespace walker
