// Every thesis table has an experiment spec (experiments/specs/<id>.json) that the strict
// reader accepts, with one row per thesis row in the thesis's order; and the reader rejects a
// misspelt row parameter, naming its JSON path.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>

#include "core/config_reader.hpp"
#include "experiments/experiment_spec.hpp"

namespace walker {
namespace {

const std::string kSource = WALKER_SOURCE_DIR;
const std::string kTables = kSource + "/experiments/reference/thesis_tables.json";
const std::string kSpecs = kSource + "/experiments/specs";

nlohmann::json thesis_tables() { return load_json_file(kTables).at("tables"); }

std::string spec_path(const std::string& id) { return kSpecs + "/" + id + ".json"; }

bool near(double a, double b) { return std::fabs(a - b) <= 1e-6 * std::max(1.0, std::fabs(b)); }

// A thesis table column and the workbench value it sets (the brief's name mapping).
double workbench_value(const TrialSetup& s, const std::string& table_id, const std::string& key, bool* known) {
  *known = true;
  TrialSetup c = s;  // the by-name accessors take non-const references
  if (key == "B3" || (key == "B_ankle")) return c.gains.B_ankle;
  if (key == "duration_ms") return c.gains.B_knee;
  if (key == "frequency") return c.condition.speed;
  if (key == "g_mps2") return c.condition.gravity_mps2;
  if (key == "alpha_plus_beta_rad") return c.gains.turn_alpha_rad + c.gains.turn_beta_rad;
  if (key == "hip") return c.gains.hip_on ? 1.0 : 0.0;
  if (key == "ankle") return c.gains.ankle_on ? 1.0 : 0.0;
  if (key == "knee") return c.gains.knee_on ? 1.0 : 0.0;
  if (key == "B" && table_id != "ankle_reflex_proportional") {
    *known = false;
    return 0.0;
  }
  if (const double* g = reflex_gain_by_name(c.gains, key)) return *g;
  if (const double* v = condition_value_by_name(c.condition, key)) return *v;
  *known = false;
  return 0.0;
}

// A thesis gain of 0 means "that reflex is not used": the spec row must switch it off.
const bool* reflex_switch_for_gain(const TrialSetup& s, const std::string& key) {
  if (key == "B" || key == "B3" || key == "B_ankle") return &s.gains.ankle_on;
  if (key == "duration_ms" || key == "B_knee") return &s.gains.knee_on;
  if (key == "B_ankle_bis") return &s.gains.sagittal_on;
  if (key == "B_torso") return &s.gains.torso_on;
  if (key == "B1") return &s.gains.hip_on;
  return nullptr;
}

TEST(Specs, EveryThesisTableHasAValidSpec) {
  const nlohmann::json tables = thesis_tables();
  ASSERT_EQ(tables.size(), 23u);
  for (const auto& t : tables) {
    const std::string id = t.at("id").get<std::string>();
    SCOPED_TRACE(id);
    const std::string path = spec_path(id);
    ASSERT_TRUE(std::filesystem::exists(path)) << "no spec " << path;
    ExperimentSpec s;
    try {
      s = read_experiment_spec(path);
    } catch (const std::exception& e) {
      ADD_FAILURE() << "spec rejected: " << e.what();
      continue;
    }
    EXPECT_EQ(s.id, id);
    EXPECT_FALSE(s.about.empty());
    EXPECT_GE(s.assumptions.size(), 1u);
    for (const auto& a : s.assumptions) EXPECT_FALSE(a.empty());
    EXPECT_GT(s.quick_duration_s, 0.0);
    if (s.kind == SpecKind::trials || s.kind == SpecKind::stand || s.kind == SpecKind::best_frequency) {
      EXPECT_EQ(s.rows.size(), t.at("rows").size()) << "one spec row per thesis row";
    }
    if (s.kind == SpecKind::trials) {
      const auto& base = s.source.at("base");
      EXPECT_TRUE(base.contains("condition") && base.at("condition").contains("speed"))
          << "a trials spec sets its base speed explicitly";
    }
    if (s.kind == SpecKind::best_frequency) {
      EXPECT_GE(s.frequency_grid.size(), 3u);
      EXPECT_EQ(s.measure, "best_frequency");
    }
    if (s.kind == SpecKind::stand) {
      EXPECT_EQ(s.measure, "sum_force_N");
      for (size_t i = 0; i < s.rows.size() && i < t.at("rows").size(); ++i) {
        EXPECT_EQ(s.rows[i].label, t.at("rows")[i].value("pose", "")) << "stand row " << i;
      }
    }
  }
}

// Spec row i carries thesis row i's values (so the order is the thesis's), the table's speed,
// and a gain of 0 switches its reflex off.
TEST(Specs, RowsCarryTheThesisValuesInOrder) {
  for (const auto& t : thesis_tables()) {
    const std::string id = t.at("id").get<std::string>();
    SCOPED_TRACE(id);
    ExperimentSpec s;
    try {
      s = read_experiment_spec(spec_path(id));
    } catch (const std::exception&) {
      continue;  // reported by EveryThesisTableHasAValidSpec
    }
    if (s.kind == SpecKind::stand || s.kind == SpecKind::scaling_law) continue;
    const auto& rows = t.at("rows");
    for (size_t i = 0; i < rows.size() && i < s.rows.size(); ++i) {
      const TrialSetup& setup = s.rows[i].setup;
      for (const auto& [key, value] : rows[i].items()) {
        if (!value.is_number()) continue;
        bool known = false;
        const double ours = workbench_value(setup, id, key, &known);
        if (!known) continue;
        EXPECT_TRUE(near(ours, value.get<double>()))
            << "row " << i << " " << key << ": spec " << ours << ", thesis " << value.get<double>();
        if (const bool* on = reflex_switch_for_gain(setup, key)) {
          if (value.get<double>() == 0.0) {
            EXPECT_FALSE(*on) << "row " << i << ": " << key << " 0 = reflex off";
          } else {
            EXPECT_TRUE(*on) << "row " << i << ": " << key << " set but its reflex is off";
          }
        }
      }
      if (t.contains("speed") && !rows[i].contains("frequency") && s.kind != SpecKind::best_frequency) {
        EXPECT_TRUE(near(setup.condition.speed, t.at("speed").get<double>())) << "row " << i << " speed";
      }
    }
  }
}

TEST(Specs, NoSpecWithoutATable) {
  std::set<std::string> ids;
  for (const auto& t : thesis_tables()) ids.insert(t.at("id").get<std::string>());
  for (const auto& entry : std::filesystem::directory_iterator(kSpecs)) {
    const std::string name = entry.path().filename().string();
    EXPECT_EQ(entry.path().extension(), ".json") << "unexpected file " << name;
    EXPECT_TRUE(ids.count(entry.path().stem().string())) << name << " matches no thesis table";
  }
}

TEST(Specs, UnknownRowParameterIsRejectedWithItsPath) {
  const auto path = std::filesystem::temp_directory_path() / "walker_test_specs_unknown_param.json";
  std::ofstream(path) << R"({
    "id": "speed_1.2_knee", "kind": "trials", "about": "x",
    "base": {"condition": {"speed": 1.2}, "reflexes": {"knee": true}},
    "rows": [{"B_knee": 600}, {"B_kneee": 400}],
    "measure": "walk_time_s"
  })";
  try {
    read_experiment_spec(path.string());
    ADD_FAILURE() << "a misspelt row parameter was accepted";
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("rows[1].B_kneee"), std::string::npos) << msg;
  }
  std::filesystem::remove(path);
}

TEST(Specs, UnknownPoseDofIsRejected) {
  const auto path = std::filesystem::temp_directory_path() / "walker_test_specs_unknown_dof.json";
  std::ofstream(path) << R"({
    "id": "static_foot_force_sum", "kind": "stand", "about": "x",
    "rows": [{"label": "a", "pose": {"l_hip9": 0.1}, "seconds": 1}],
    "measure": "sum_force_N"
  })";
  try {
    read_experiment_spec(path.string());
    ADD_FAILURE() << "an unknown DOF was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("rows[0].pose.l_hip9"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace walker
