// The record specs (experiments/data/records/<id>.json) read back into exactly the definitions that
// were written in C++ before the records became specs (kept below, frozen, as the reference),
// and a malformed record spec is an error naming its file and JSON path.
#include "experiments/studies/record_spec.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "core/config_reader.hpp"

namespace walker {
namespace {

const std::string kRecords = std::string(WALKER_SOURCE_DIR) + "/experiments/data/records";

// The four records as experiments/studies/record_ladder.cpp defined them in C++ (commit 7885289).
std::vector<RecordDef> cpp_record_defs(bool quick, const TrialSetup& model) {
  auto steps = [](double from, double to, double step) {
    std::vector<double> v;
    for (int i = 0;; ++i) {
      const double x = std::round((from + i * step) * 1e6) / 1e6;
      if (x > to + 1e-9) break;
      v.push_back(x);
    }
    return v;
  };
  std::vector<RecordDef> defs;
  const char* const gains3 = "B_ankle:0.001:3:log,B_knee:10:1000:log,B_ankle_bis:0.01:3:log";
  {
    RecordDef d;
    d.base = model;
    d.id = "highest_speed";
    d.title = "highest speed multiplier walking 60 s";
    d.unit = "x";
    d.level_name = "speed";
    d.levels = quick ? std::vector<double>{1.0, 1.1} : steps(1.1, 2.0, 0.05);
    for (const char* reflex : {"ankle", "knee", "sagittal", "hip"}) d.base.set(reflex, 1.0);
    d.reflexes = "ankle (eq. 17) + knee (eq. 20) + sagittal (eq. 25, CoM) + hip (eq. 22 + ankle2 companion)";
    d.space = std::string(gains3) + ",B1:100:5000:log,B2:1:1000:log";
    d.thesis = {{"value", 1.3},
                {"text", "x1.3 walks on (4.1); x1.4 walks 34 s with its best settings; x1.5 walks 15 s"}};
    defs.push_back(d);
  }
  {
    RecordDef d;
    d.base = model;
    d.id = "steepest_slope";
    d.title = "steepest slope climbed for 60 s";
    d.unit = "deg";
    d.level_name = "slope_deg";
    d.levels = quick ? std::vector<double>{1.0, 2.0} : steps(1.0, 15.0, 1.0);
    for (const char* reflex : {"ankle", "knee", "sagittal", "torso"}) d.base.set(reflex, 1.0);
    d.reflexes = "ankle (eq. 17) + knee (eq. 20) + sagittal (eq. 25, CoM) + torso (eq. 26, tilt)";
    d.space = std::string(gains3) + ",B_torso:50:2000:log,speed:0.8:1.4:linear,amplitude:0.6:1.0:linear";
    d.thesis = {{"value", 4.0}, {"text", "4 deg walks on (B_torso 900, amplitude 0.76); 5 deg walks 32 s (4.4)"}};
    defs.push_back(d);
  }
  {
    RecordDef d;
    d.base = model;
    d.id = "tightest_turn";
    d.title = "smallest turn radius of a 60 s walk";
    d.unit = "m";
    d.levels = {std::numeric_limits<double>::quiet_NaN()};
    for (const char* reflex : {"ankle", "knee", "sagittal", "turning"}) d.base.set(reflex, 1.0);
    d.reflexes = "ankle (eq. 17) + knee (eq. 20) + sagittal (eq. 25, CoM) + turning (alpha/beta = 0.13/0.11)";
    d.space = std::string("alpha_plus_beta_rad:0.02:0.92:linear,speed:0.8:1.3:linear,") + gains3;
    d.goal = ScoreGoal::tight_turn;
    d.budget_factor = 2;
    d.thesis = {{"value", 0.65}, {"text", "0.65 m at alpha + beta = 0.17 rad, speed 1.3; smaller radii fall (4.2)"}};
    defs.push_back(d);
  }
  {
    RecordDef d;
    d.base = model;
    d.id = "lowest_gravity";
    d.title = "lowest gravity walking 60 s";
    d.unit = "m/s^2";
    d.level_name = "gravity_mps2";
    d.levels = quick ? std::vector<double>{9.81, 5.0}
                     : std::vector<double>{9.81, 7.0, 5.0, 4.0, 3.0, 2.5, 2.0, 1.635, 1.3, 1.0, 0.8, 0.6, 0.5, 0.4, 0.3, 0.2};
    d.lower_is_better = true;
    for (const char* reflex : {"ankle", "knee", "sagittal"}) d.base.set(reflex, 1.0);
    d.reflexes = "ankle (eq. 17) + knee (eq. 20) + sagittal (eq. 25, CoM)";
    d.space = std::string("speed:0.1:1.6:linear,") + gains3;
    d.thesis = {{"value", 1.635},
                {"text", "1.635 m/s^2 (the moon, the lowest tried) walks at frequency 0.53 (4.5)"}};
    defs.push_back(d);
  }
  return defs;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_same(const RecordDef& a, const RecordDef& b) {
  SCOPED_TRACE(b.id);
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.title, b.title);
  EXPECT_EQ(a.unit, b.unit);
  EXPECT_EQ(a.level_name, b.level_name);
  ASSERT_EQ(a.levels.size(), b.levels.size());
  for (std::size_t i = 0; i < a.levels.size(); ++i)
    EXPECT_TRUE(same_bits(a.levels[i], b.levels[i])) << "level " << i << ": " << a.levels[i] << " vs " << b.levels[i];
  EXPECT_EQ(a.lower_is_better, b.lower_is_better);
  EXPECT_EQ(a.base, b.base);
  for (const Setting& s : trial_registry()->settings()) EXPECT_EQ(a.base.is_explicit(s.name), b.base.is_explicit(s.name)) << s.name;
  EXPECT_EQ(a.base.to_json().dump(), b.base.to_json().dump());
  EXPECT_EQ(a.space, b.space);
  EXPECT_EQ(a.goal, b.goal);
  EXPECT_EQ(a.budget_factor, b.budget_factor);
  EXPECT_EQ(a.thesis.dump(), b.thesis.dump());
  EXPECT_EQ(a.reflexes, b.reflexes);
}

TEST(RecordSpec, FilesReadBackIntoTheCppDefinitions) {
  const std::vector<RecordSpec> specs = load_record_specs(kRecords);
  TrialSetup model;  // a command line's model under the base: --physics, a gain, a variant
  model.set_text("physics", "converged");
  model.set("B_knee", 250.0);
  model.set_text("ankle_variant", "eq17");
  for (const TrialSetup& m : {TrialSetup{}, model})
    for (bool quick : {true, false}) {
      const std::vector<RecordDef> files = record_defs(specs, quick, m), cpp = cpp_record_defs(quick, m);
      ASSERT_EQ(files.size(), cpp.size());
      for (std::size_t i = 0; i < cpp.size(); ++i) expect_same(files[i], cpp[i]);
    }
  // The start order the C++ scheduler had by id: gravity, slope, speed, then the turn.
  const std::vector<RecordDef> defs = record_defs(specs, true, TrialSetup{});
  std::vector<int> ranks;
  for (const RecordDef& d : defs) ranks.push_back(d.start_rank);
  EXPECT_EQ(ranks, (std::vector<int>{2, 1, 3, 0}));
}

TEST(RecordSpec, LevelRanges) {
  const std::vector<double> up = level_range(1.1, 2.0, 0.05);
  ASSERT_EQ(up.size(), 19u);
  EXPECT_EQ(up[3], 1.25);
  EXPECT_EQ(up.back(), 2.0);
  EXPECT_EQ(level_range(9.0, 1.0, -2.0), (std::vector<double>{9, 7, 5, 3, 1}));
}

std::string error_of(const std::string& text) {
  try {
    record_spec_from_json(parse_json_text(text, "my_record.json"), "my_record.json");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(RecordSpec, MalformedSpecNamesFileAndKey) {
  const std::string ok = R"("id": "my_record", "space": "B_ankle:0.01:1:log", "base": {"reflexes": {"ankle": true}})";
  EXPECT_EQ(error_of("{" + ok + "}"), "(no error)");
  EXPECT_NE(error_of("{" + ok + R"(, "levles": [1])" + "}").find("my_record.json: levles: unknown key"), std::string::npos)
      << error_of("{" + ok + R"(, "levles": [1])" + "}");
  EXPECT_NE(error_of(R"({"id": "my_record", "space": "B_ankle:0.01:1:log", "base": {"reflexes": {"ankel": true}}})")
                .find("my_record.json: base.reflexes.ankel"),
            std::string::npos);
  EXPECT_NE(error_of("{" + ok + R"(, "thesis": {"value": 1, "txt": "x"}})").find("my_record.json: thesis.txt: unknown key"),
            std::string::npos);
  // A searched gain whose reflex is off, a level the setting refuses, levels without a setting.
  EXPECT_NE(error_of(R"({"id": "my_record", "space": "B_knee:10:100:log"})").find("my_record.json: space: B_knee does nothing"),
            std::string::npos);
  EXPECT_NE(error_of("{" + ok + R"(, "level_setting": "gravity_mps2", "levels": [9.81, -1]})").find("my_record.json: levels:"),
            std::string::npos);
  EXPECT_NE(error_of("{" + ok + R"(, "levels": {"from": 1, "to": 2, "step": 0.5}})").find("my_record.json: levels: levels need"),
            std::string::npos);
  EXPECT_NE(error_of("{" + ok + R"(, "level_setting": "speed", "levels": {"from": 1, "to": 2, "step": -1}})")
                .find("my_record.json: levels.step:"),
            std::string::npos);
  EXPECT_NE(error_of("{" + ok + R"(, "goal": "far"})").find("my_record.json: goal:"), std::string::npos);
}

TEST(RecordSpec, FolderNeedsMatchingFileNames) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("walker_test_record_spec_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "a.json") << R"({"id": "b", "space": "speed:0.5:1.5"})";
  try {
    load_record_specs(dir.string());
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("a.json: id: expected 'a'"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

// `walker records --help` lists the records from their specs: each id once at a line start, its
// levels shortened, its search space broken after the commas.
TEST(RecordSpec, HelpSummaryComesFromTheSpecs) {
  const auto specs = load_record_specs(kRecords);
  const std::string s = record_specs_summary(specs);
  for (const auto& spec : specs)
    EXPECT_TRUE(s.rfind("  " + spec.id + " ", 0) == 0 || s.find("\n  " + spec.id + " ") != std::string::npos) << spec.id;
  EXPECT_EQ(s.rfind("  highest_speed  ", 0), 0u) << s;
  EXPECT_NE(s.find("speed 1.1, 1.15, ..., 2 x"), std::string::npos) << s;
  EXPECT_NE(s.find("one optimisation (2 x budget)"), std::string::npos) << s;
  EXPECT_NE(s.find("B_ankle:0.001:3:log, B_knee:10:1000:log"), std::string::npos) << s;
  for (std::size_t at = 0, next; (next = s.find('\n', at)) != std::string::npos; at = next + 1)
    EXPECT_LE(next - at, 100u) << s.substr(at, next - at);
}

}  // namespace
}  // namespace walker
