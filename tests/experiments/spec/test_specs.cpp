// Every thesis table has an experiment spec (experiments/data/specs/<id>.json) that the strict
// reader accepts, with one row per thesis row in the thesis's order; and the reader rejects a
// misspelt row parameter, naming its JSON path.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <set>
#include <string>

#include "core/config_reader.hpp"
#include "experiments/spec/experiment_spec.hpp"
#include "experiments/spec/findings.hpp"
#include "experiments/spec/sweep_axes.hpp"
#include "sim/measure_registry.hpp"

namespace walker {
namespace {

const std::string kSource = WALKER_SOURCE_DIR;
const std::string kTables = kSource + "/experiments/data/reference/thesis_tables.json";
const std::string kSpecs = kSource + "/experiments/data/specs";

nlohmann::json thesis_tables() { return load_json_file(kTables).at("tables"); }

std::string spec_path(const std::string& id) { return kSpecs + "/" + id + ".json"; }

bool near(double a, double b) { return std::fabs(a - b) <= 1e-6 * std::max(1.0, std::fabs(b)); }

// A thesis table column and the workbench value it sets (the brief's name mapping).
double workbench_value(const TrialSetup& s, const std::string& table_id, const std::string& key, bool* known) {
  *known = true;
  if (key == "B3") return s.number("B_ankle");
  if (key == "duration_ms") return s.number("B_knee");
  if (key == "frequency") return s.number("speed");
  if (key == "g_mps2") return s.number("gravity_mps2");
  if (key == "B" && table_id != "ankle_reflex_proportional") {
    *known = false;
    return 0.0;
  }
  if (trial_registry()->find(key)) return s.value(key);
  *known = false;
  return 0.0;
}

// A thesis gain of 0 means "that reflex is not used": the spec row must switch it off.
std::string reflex_switch_for_gain(const std::string& key) {
  if (key == "B" || key == "B3" || key == "B_ankle") return "ankle";
  if (key == "duration_ms" || key == "B_knee") return "knee";
  if (key == "B_ankle_bis") return "sagittal";
  if (key == "B_torso") return "torso";
  if (key == "B1") return "hip";
  return "";
}

ExperimentSpec spec_from_text(const std::string& text) {
  return experiment_spec_from_json(parse_json_text(text, "test.json"), "test.json");
}

std::string spec_error(const std::string& text) {
  try {
    spec_from_text(text);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(accepted)";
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
    if (s.thesis_table.empty()) {
      EXPECT_EQ(id, "speed_parameter_scaling_law") << "only the scaling law states its thesis values per row";
    } else {
      EXPECT_EQ(s.thesis_table, id);
      EXPECT_EQ(s.rows.size(), t.at("rows").size()) << "one spec row per thesis row";
    }
    if (s.kind == SpecKind::trials) {
      const auto& base = s.source.at("base");
      EXPECT_TRUE(base.contains("condition") && base.at("condition").contains("speed"))
          << "a trials spec sets its base speed explicitly";
      for (const char* model : {"readings", "scales", "controller", "physics"})
        EXPECT_FALSE(base.contains(model)) << "a thesis spec leaves the model (" << model << ") to the command";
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
// and a gain of 0 switches its reflex off. A spec that does not read fails here too.
// Every row of every thesis table, in order: a spec that does not read fails the test (it is
// never skipped), a row count that differs stops it, and a row whose values the test cannot
// compare with anything of the spec's fails too, so that nothing passes unchecked.
TEST(Specs, RowsCarryTheThesisValuesInOrder) {
  int compared = 0, tables = 0;
  for (const auto& t : thesis_tables()) {
    const std::string id = t.at("id").get<std::string>();
    SCOPED_TRACE(id);
    ExperimentSpec s;
    try {
      s = read_experiment_spec(spec_path(id));
    } catch (const std::exception& e) {
      ADD_FAILURE() << "the spec does not read: " << e.what();
      continue;
    }
    // A spec that is not the table row by row (the scaling law is checked by its findings)
    // is named here, never skipped silently.
    static const std::set<std::string> kNotRowByRow = {"speed_parameter_scaling_law"};
    if (kNotRowByRow.count(id)) {
      EXPECT_TRUE(s.thesis_table.empty()) << "a spec listed as not row by row names its table: compare it";
      ++tables;
      continue;
    }
    EXPECT_EQ(s.thesis_table, id) << "the spec must name its thesis table";
    const auto& rows = t.at("rows");
    ASSERT_EQ(rows.size(), s.rows.size()) << "one spec row per thesis row";
    ++tables;
    for (size_t i = 0; i < rows.size(); ++i) {
      const TrialSetup setup = row_setup(s, i, TrialSetup{});
      int in_row = 0;
      for (const auto& [key, value] : rows[i].items()) {
        if (!value.is_number()) continue;
        bool known = false;
        const double ours = workbench_value(setup, id, key, &known);
        if (!known) continue;
        ++in_row;
        const std::string reflex = reflex_switch_for_gain(key);
        if (!reflex.empty() && value.get<double>() == 0.0) {
          EXPECT_FALSE(setup.flag(reflex)) << "row " << i << ": " << key << " 0 = reflex off";
          continue;
        }
        EXPECT_TRUE(near(ours, value.get<double>()))
            << "row " << i << " " << key << ": spec " << ours << ", thesis " << value.get<double>();
        if (!reflex.empty()) {
          EXPECT_TRUE(setup.flag(reflex)) << "row " << i << ": " << key << " set but its reflex is off";
        }
      }
      if (t.contains("speed") && !rows[i].contains("frequency") && s.kind != SpecKind::best_frequency) {
        ++in_row;
        EXPECT_TRUE(near(setup.number("speed"), t.at("speed").get<double>())) << "row " << i << " speed";
      }
      // A row with nothing to compare must say so here, by table, not pass silently.
      static const std::set<std::string> kNothingToCompare = {"static_foot_force_sum", "backwards"};
      if (!kNothingToCompare.count(id)) {
        EXPECT_GT(in_row, 0) << "row " << i << ": no value compared";
      }
      compared += in_row;
    }
  }
  EXPECT_EQ(tables, static_cast<int>(thesis_tables().size()));
  EXPECT_GT(compared, 100) << "the comparison must actually compare";
}

TEST(Specs, EveryThesisFindingIsDeclaredOnce) {
  std::set<std::string> ids;
  int findings = 0;
  for (const auto& t : thesis_tables()) {
    const ExperimentSpec s = read_experiment_spec(spec_path(t.at("id").get<std::string>()));
    for (const auto& f : s.findings) {
      ++findings;
      EXPECT_TRUE(ids.insert(f.at("id").get<std::string>()).second) << f.at("id");
    }
  }
  EXPECT_EQ(findings, 14);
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
  const auto path = std::filesystem::temp_directory_path() / ("walker_test_specs_unknown_param_" + std::to_string(::getpid()) + ".json");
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
  const auto path = std::filesystem::temp_directory_path() / ("walker_test_specs_unknown_dof_" + std::to_string(::getpid()) + ".json");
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

TEST(Specs, SweepRangesProductsAndZips) {
  const ExperimentSpec s = spec_from_text(R"({"id": "my_sweep", "base": {"reflexes": {"ankle": true}},
    "sweep": {"product": [{"B_ankle": {"from": 0.001, "to": 1, "steps": 4, "log": true}},
                          {"zip": [{"speed": [1.0, 1.2]}, {"ankle_c": ["foot", "body"]}]}]}})");
  ASSERT_EQ(s.rows.size(), 8u);
  EXPECT_EQ(s.rows[0].values[0].second, 0.001);
  EXPECT_NEAR(s.rows[2].values[0].second, 0.01, 1e-15);
  EXPECT_EQ(s.rows[6].values[0].second, 1.0);  // the ends are exact
  EXPECT_EQ(s.rows[1].values[1].second, 1.2);  // the last node varies fastest
  EXPECT_EQ(s.rows[1].values[2], (std::pair<std::string, double>{"ankle_c", 2.0}));  // zipped with speed
  EXPECT_EQ(s.rows[1].label, "B_ankle=0.001, speed=1.2, ankle_c=body");
  EXPECT_EQ(s.swept, (std::vector<std::string>{"B_ankle", "speed", "ankle_c"}));
}

TEST(Specs, MalformedSweepsAreRejectedWithTheirPath) {
  EXPECT_NE(spec_error(R"({"id": "x", "sweep": {"zip": [{"speed": [1, 2]}, {"amplitude": [1]}]}})").find("sweep.zip"),
            std::string::npos);
  EXPECT_NE(spec_error(R"({"id": "x", "sweep": {"speed": {"from": 1, "to": 2}}})").find("steps"), std::string::npos);
  EXPECT_NE(spec_error(R"({"id": "x", "sweep": {"speed": {"from": 0, "to": 2, "steps": 3, "log": true}}})").find("log"),
            std::string::npos);
  EXPECT_NE(spec_error(R"({"id": "x", "sweep": {"speed": [1], "amplitude": [1]}})").find("exactly one key"),
            std::string::npos);
  EXPECT_NE(spec_error(R"({"id": "x", "sweep": {"sped": [1]}})").find("unknown setting"), std::string::npos);
  EXPECT_NE(spec_error(R"({"id": "x", "sweep": {"speed": [9]}})").find("out of range"), std::string::npos);
  EXPECT_NE(spec_error(R"({"id": "x", "sweep": {"ankle_c": ["feet"]}})").find("ankle_c"), std::string::npos);
  EXPECT_NE(spec_error(R"({"id": "../x", "rows": [{}]})").find("id"), std::string::npos);
}

// The committed specs keep the rules the reader enforces on every spec (issue 23).
TEST(Specs, TheThesisColumnsAndTheFindingsTablesOfTheCommittedSpecsHold) {
  const nlohmann::json tables = thesis_tables();
  std::vector<ExperimentSpec> specs;
  for (const auto& t : tables) specs.push_back(read_experiment_spec(spec_path(t.at("id").get<std::string>())));
  for (const ExperimentSpec& s : specs) EXPECT_NO_THROW(check_thesis_column(s, tables)) << s.id;
  EXPECT_NO_THROW(check_finding_tables(specs));
  // Alone, a table whose findings name others refers to tables that are not run.
  for (const ExperimentSpec& s : specs) {
    if (s.id == "speed_1.5") {
      EXPECT_THROW(check_finding_tables({s}), ConfigError);
    }
  }
}

// Specs that would mean something else than they say (issue 23).
TEST(Specs, SweepsThatWouldRunSomethingElseThanTheySayAreErrors) {
  const std::string base = R"("base": {"reflexes": {"ankle": true}}, )";
  auto sweep_error = [&](const std::string& sweep) { return spec_error(R"({"id": "x", )" + base + R"("sweep": )" + sweep + "}"); };
  EXPECT_NE(sweep_error(R"({"product": [{"B_ankle": [0.1]}, {"B_ankle": [0.2]}]})").find("'B_ankle' is swept by two nodes"),
            std::string::npos);
  EXPECT_NE(sweep_error(R"({"zip": [{"B_ankle": [0.1]}, {"product": [{"speed": [1]}, {"B_ankle": [0.2]}]}]})").find("swept by two"),
            std::string::npos);
  EXPECT_NE(sweep_error(R"({"B_ankle": {"from": 0.1, "to": 0.2, "steps": 1}})").find("steps 1"), std::string::npos);
  EXPECT_EQ(spec_from_text(R"({"id": "x", )" + base + R"("sweep": {"B_ankle": {"from": 0.1, "to": 0.1, "steps": 1}}})").rows.size(), 1u);
  EXPECT_NE(sweep_error(R"({"B_ankle": [0.0, -0.0]})").find("rows[1]"), std::string::npos);
  EXPECT_NE(sweep_error(R"({"product": [{"B_ankle": {"from": 0, "to": 1, "steps": 200}}, {"speed": {"from": 1, "to": 2, "steps": 200}}]})")
                .find("makes 40000 rows, more than the 10000"),
            std::string::npos);
  EXPECT_EQ(spec_from_text(R"({"id": "x", )" + base +
                           R"("sweep": {"product": [{"B_ankle": {"from": 0, "to": 1, "steps": 100}}, {"speed": {"from": 1, "to": 2, "steps": 100}}]}})")
                .rows.size(),
            10000u);
  EXPECT_NE(spec_error(R"({"id": ".x", "rows": [{}]})").find("id"), std::string::npos);
  EXPECT_NE(spec_error(R"({"id": "Report", "rows": [{}]})").find("reserved"), std::string::npos);
  EXPECT_NE(spec_error(R"({"id": "x", "rows": [{"label": "a|b"}]})").find("rows[0].label"), std::string::npos);
}

TEST(Specs, ValuesThatDoNothingAreErrors) {
  // A gain in a row whose reflex is off.
  EXPECT_NE(spec_error(R"({"id": "x", "rows": [{"B_ankle": 0.5}]})").find("rows[0].B_ankle"), std::string::npos);
  // A gain of another variant.
  EXPECT_NE(spec_error(R"({"id": "x", "base": {"reflexes": {"ankle": true}}, "rows": [{"B": 0.001}]})")
                .find("ankle_variant eq15"),
            std::string::npos);
  // A base gain that acts in no row; one that acts in some row is fine.
  EXPECT_NE(spec_error(R"({"id": "x", "base": {"gains": {"B1": 2000}}, "rows": [{"knee": true}]})").find("base.gains.B1"),
            std::string::npos);
  EXPECT_EQ(spec_error(R"({"id": "x", "base": {"gains": {"B1": 2000}}, "rows": [{"hip": true}, {"knee": true}]})"),
            "(accepted)");
}

TEST(Specs, LabelsAreUniqueAndFindingsReferToThem) {
  EXPECT_NE(spec_error(R"({"id": "x", "rows": [{"label": "a"}, {"label": "a", "speed": 1.1}]})").find("appears twice"),
            std::string::npos);
  EXPECT_NE(spec_error(R"({"id": "x", "rows": [{"label": "a"}],
      "findings": [{"id": "f", "claim": "c", "all": [{"walks_on": ["b"]}]}]})").find("findings[0].all[0].walks_on"),
            std::string::npos);
  EXPECT_NE(spec_error(R"({"id": "x", "rows": [{"label": "a"}],
      "findings": [{"id": "f", "claim": "c", "all": [{"walks_on": ["a"], "falls": ["a"]}]}]})").find("exactly one claim"),
            std::string::npos);
  EXPECT_EQ(spec_error(R"({"id": "x", "rows": [{"label": "a"}],
      "findings": [{"id": "f", "claim": "c", "all": [{"walks_on": ["a"]}, {"falls": [{"table": "y", "all": true}]}]}]})"),
            "(accepted)");
}

TEST(Specs, GeneratedValuesAreTheNumbersTheyPrintAs) {
  // exp/log gave 9.999999999999991e-05 for the third of 1e-5..1e-2 (a label "B=9.999999999999991e-05").
  const std::vector<double> v = range_values(1e-5, 1e-2, 7, true);
  EXPECT_EQ(v[2], 1e-4);
  EXPECT_EQ(v[4], 1e-3);
  EXPECT_EQ(v.front(), 1e-5);
  EXPECT_EQ(v.back(), 1e-2);
  EXPECT_EQ(range_values(0, 1, 11, false)[3], 0.3);  // 0.30000000000000004 before
  const ExperimentSpec s = spec_from_text(R"({"id": "x", "base": {"reflexes": {"ankle": true}, "variants": {"ankle_variant": "eq15"}},
    "sweep": {"B": {"from": 1e-5, "to": 1e-2, "steps": 7, "log": true}}})");
  EXPECT_EQ(s.rows[2].label, "B=1e-04");
  // The ends are the values as written, whatever they are.
  EXPECT_EQ(range_values(0.1234567890123456, 2, 3, false).front(), 0.1234567890123456);
}

TEST(Specs, LogRangesSnapToOneTwoFive) {
  EXPECT_EQ(snapped_125_values(1e-3, 2), (std::vector<double>{0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1, 2}));
  EXPECT_EQ(snapped_125_values(30, 3), (std::vector<double>{20, 10, 5}));  // from's end first
  EXPECT_THROW(snapped_125_values(0.6, 0.9), std::invalid_argument);
  const ExperimentSpec s = spec_from_text(R"({"id": "x", "base": {"reflexes": {"torso": true}},
    "sweep": {"B_torso": {"from": 10, "to": 100, "log": true, "snap": "1-2-5"}}})");
  ASSERT_EQ(s.rows.size(), 4u);
  EXPECT_EQ(s.rows[1].label, "B_torso=20");
  EXPECT_NE(spec_error(R"({"id": "x", "sweep": {"speed": {"from": 1, "to": 2, "snap": "1-2-5", "log": true, "steps": 3}}})")
                .find("sweep.speed.steps"),
            std::string::npos);
  EXPECT_NE(spec_error(R"({"id": "x", "sweep": {"speed": {"from": 1, "to": 2, "snap": "1-2-5"}}})").find("sweep.speed.snap"),
            std::string::npos);
}

TEST(Specs, MeasuresAreTheRegistrysAndBelongToTheirKind) {
  EXPECT_EQ(spec_measures(), measure_names());
  for (const char* m : {"energy_J", "cost_of_transport", "walk_time_s"})
    EXPECT_EQ(spec_from_text(std::string(R"({"id": "x", "rows": [{}], "measure": ")") + m + R"("})").measure, m);
  EXPECT_NE(spec_error(R"({"id": "x", "rows": [{}], "measure": "sum_force_N"})").find("measure: sum_force_N is computed only in specs of kind stand"),
            std::string::npos);
  EXPECT_NE(spec_error(R"({"id": "x", "kind": "stand", "rows": [{}], "measure": "energy_J"})").find("kind trials"),
            std::string::npos);
}

TEST(Specs, TheFigureKeyIsCheckedAgainstTheRows) {
  const std::string sweep = R"("base": {"reflexes": {"ankle": true}, "variants": {"ankle_variant": "eq15"}},
    "sweep": {"product": [{"speed": [1.1, 1.2]}, {"ankle_c": ["foot", "body"]}, {"B": [1e-4, 1e-3, 1e-2]}]})";
  const ExperimentSpec s = spec_from_text(R"({"id": "x", )" + sweep + R"(, "figure": {"x": "B", "series": "speed", "log_x": true}})");
  EXPECT_EQ(s.figure.at("x"), "B");
  EXPECT_NE(spec_error(R"({"id": "x", )" + sweep + R"(, "figure": {"x": "amplitude"}})").find("figure.x: 'amplitude' is not a number setting the rows vary"),
            std::string::npos);
  EXPECT_NE(spec_error(R"({"id": "x", )" + sweep + R"(, "figure": {"x": "ankle_c"}})").find("figure.x"), std::string::npos);
  EXPECT_NE(spec_error(R"({"id": "x", )" + sweep + R"(, "figure": {"x": "B", "series": ["B"]}})").find("figure.series"),
            std::string::npos);
  EXPECT_NE(spec_error(R"({"id": "x", )" + sweep + R"(, "figure": {"y": "B"}})").find("figure.y"), std::string::npos);
  EXPECT_NE(spec_error(R"({"id": "x", "sweep": {"slope_deg": [0, 2, 4]}, "figure": {"x": "slope_deg", "log_x": true}})")
                .find("figure.log_x"),
            std::string::npos);
}

TEST(Specs, TheReadmeListsEveryTablesReflexes) {
  // experiments/README.md, "The thesis tables' reflexes": one line per thesis table, as the specs say.
  std::ifstream in(kSource + "/experiments/README.md");
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::size_t at = text.find("### The thesis tables' reflexes");
  ASSERT_NE(at, std::string::npos);
  std::map<std::string, std::string> listed;
  const std::size_t end = text.find("\n#", at + 1);  // the section ends at the next heading
  std::istringstream lines(text.substr(at, end == std::string::npos ? std::string::npos : end - at));
  std::string line;
  const std::regex row(R"(^\| `([^`]+)` \| (.+) \|$)");
  std::smatch m;
  while (std::getline(lines, line))
    if (std::regex_match(line, m, row)) listed[m[1].str()] = m[2].str();
  std::size_t tables = 0;
  for (const auto& t : thesis_tables()) {
    const std::string id = t.at("id").get<std::string>();
    ++tables;
    ASSERT_TRUE(listed.count(id)) << id << " is not in the README's list";
    EXPECT_EQ(listed[id], spec_reflexes(read_experiment_spec(spec_path(id)))) << id;
  }
  EXPECT_EQ(listed.size(), tables);
  EXPECT_EQ(listed["slope"], "ankle eq17, knee eq20, sagittal, torso");
}

}  // namespace
}  // namespace walker
