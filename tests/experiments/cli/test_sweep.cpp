// walker sweep: the documented examples run (their --quick form), write their own table, report
// and figure, and leave any REPORT.md alone; a spec of one's own needs no thesis table.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/config_reader.hpp"
#include "tests/experiments/walker_process.hpp"

namespace fs = std::filesystem;
using walker::testing::fresh_dir;
using walker::testing::run_walker;

namespace {

const std::string kExamples = std::string(WALKER_SOURCE_DIR) + "/experiments/data/examples/";

}  // namespace

TEST(Sweep, TheDocumentedExamplesRun) {
  for (const std::string id : {"ankle_gain_by_reading", "speed_with_scaled_gains"}) {
    const fs::path out = fresh_dir("sweep_" + id);
    std::ofstream(out / "REPORT.md") << "untouched";
    const auto o = run_walker("sweep " + kExamples + id + ".json --quick --out " + out.string());
    ASSERT_EQ(o.code, 0) << o.output;
    for (const char* ext : {".json", ".md", ".svg"}) EXPECT_TRUE(fs::exists(out / (id + ext))) << id << ext;
    std::ifstream report(out / "REPORT.md");
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(report), {}), "untouched");
    const nlohmann::json t = walker::load_json_file((out / (id + ".json")).string());
    EXPECT_EQ(t.at("rows").size(), id == "ankle_gain_by_reading" ? 14u : 8u);
    EXPECT_TRUE(t.at("context").contains("identity"));
  }
}

TEST(Sweep, TheFigureHasTheSweptSettingOnALogAxisAndMarksWalksOn) {
  const fs::path out = fresh_dir("sweep_figure");
  ASSERT_EQ(run_walker("sweep " + kExamples + "ankle_gain_by_reading.json --quick --out " + out.string()).code, 0);
  std::ifstream f(out / "ankle_gain_by_reading.svg");
  const std::string svg((std::istreambuf_iterator<char>(f)), {});
  EXPECT_NE(svg.find("B [rad/N]"), std::string::npos);
  EXPECT_NE(svg.find(">1e-05<"), std::string::npos) << "decade ticks of a log axis";
  EXPECT_NE(svg.find("ankle_c foot"), std::string::npos) << "one series per reading";
  EXPECT_NE(svg.find("<circle"), std::string::npos);
}

TEST(Sweep, EveryRowFellIsSaidOnTheFigure) {
  const fs::path out = fresh_dir("sweep_fell");
  std::ofstream(out / "spec.json") << R"({"id": "falls", "base": {"condition": {"speed": 2.0, "duration_s": 20}},
      "sweep": {"amplitude": [1.0, 1.2]}, "repeats": 1})";
  ASSERT_EQ(run_walker("sweep " + (out / "spec.json").string() + " --out " + out.string()).code, 0);
  std::ifstream f(out / "falls.svg");
  EXPECT_NE(std::string((std::istreambuf_iterator<char>(f)), {}).find("every row fell"), std::string::npos);
}

TEST(Sweep, AnExistingCheckpointNeedsResumeOrForce) {
  const fs::path out = fresh_dir("sweep_checkpoint");
  std::ofstream(out / "spec.json") << R"({"id": "x", "base": {"condition": {"duration_s": 1}}, "rows": [{}]})";
  std::ofstream(out / "x.checkpoint.jsonl") << "{\"checkpoint\":\"walker-search\"}\n";
  const auto o = run_walker("sweep " + (out / "spec.json").string() + " --out " + out.string());
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.output.find("--resume"), std::string::npos) << o.output;
  EXPECT_FALSE(fs::exists(out / "x.json"));
  EXPECT_EQ(run_walker("sweep " + (out / "spec.json").string() + " --force --out " + out.string()).code, 0);
}
