// walker run --record FILE.json / --view PAGE.html and walker view: one self-contained page
// per recording; a damaged recording is a usage error (exit 2) that names the file and the
// problem, and leaves no page behind. (The page in a real browser: tests/viewer/browser_test.py.)
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "tests/experiments/walker_process.hpp"

namespace fs = std::filesystem;
using walker::testing::Outcome;
using walker::testing::run_walker;

namespace {

// A new empty folder of its own: ctest runs these tests side by side.
fs::path fresh_dir(const std::string& name) { return walker::testing::fresh_dir("view_" + name); }

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

// A short recording, made once.
const fs::path& recording() {
  static const fs::path rec = [] {
    const fs::path d = fresh_dir("rec");
    const Outcome o = run_walker("run --duration_s 2 --record " + (d / "trial.json").string());
    EXPECT_EQ(o.code, 0) << o.output;
    return d / "trial.json";
  }();
  return rec;
}

}  // namespace

TEST(View, RunWritesTheRecordingAndThePage) {
  const fs::path d = fresh_dir("run");
  const Outcome o = run_walker("run --duration_s 2 --record_hz 25 --record " + (d / "t.json").string() + " --view " +
                               (d / "t.html").string());
  ASSERT_EQ(o.code, 0) << o.output;
  const nlohmann::json rec = nlohmann::json::parse(slurp(d / "t.json"));
  EXPECT_EQ(rec["format"], "walker-recording");
  EXPECT_EQ(rec["version"], 1);
  EXPECT_DOUBLE_EQ(rec["frames"]["record_dt_s"].get<double>(), 0.04);
  EXPECT_EQ(rec["frames"]["count"], 51);  // 2 s at 25 Hz, and the end
  const std::string page = slurp(d / "t.html");
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(page.find("REVISION"), std::string::npos) << "three.js is inlined";
  EXPECT_NE(page.find("id=\"walker-recording\""), std::string::npos);
  EXPECT_NE(page.find("Content-Security-Policy"), std::string::npos);
  EXPECT_EQ(page.find("<script src"), std::string::npos) << "nothing is loaded from elsewhere";
  EXPECT_EQ(page.find("@RECORDING_JSON@"), std::string::npos);
}

TEST(View, ViewWritesThePageBesideTheRecording) {
  const fs::path d = fresh_dir("beside");
  fs::copy_file(recording(), d / "trial.json");
  const Outcome o = run_walker("view " + (d / "trial.json").string());
  ASSERT_EQ(o.code, 0) << o.output;
  EXPECT_TRUE(fs::exists(d / "trial.html"));
  const Outcome o2 = run_walker("view --out " + (d / "other.html").string() + " " + (d / "trial.json").string());
  ASSERT_EQ(o2.code, 0) << o2.output;
  EXPECT_TRUE(fs::exists(d / "other.html"));
}

TEST(View, TheCsvStillWorks) {
  const fs::path d = fresh_dir("csv");
  const Outcome o = run_walker("run --duration_s 1 --record " + (d / "t.csv").string());
  ASSERT_EQ(o.code, 0) << o.output;
  std::istringstream csv(slurp(d / "t.csv"));
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("t_s,alpha_r_hip3_rad,", 0), 0u);
  EXPECT_NE(header.find(",stance,beta_r_hip3_rad,"), std::string::npos);
}

TEST(View, DamagedRecordingsAreUsageErrorsAndWriteNoPage) {
  const fs::path d = fresh_dir("bad");
  const std::string good = slurp(recording());
  struct Case {
    std::string name, text, expected;
  };
  nlohmann::json wrong_column = nlohmann::json::parse(good);
  wrong_column["frames"]["com_m"]["data"].erase(0);
  nlohmann::json table = {{"context", {}}, {"rows", nlohmann::json::array()}};
  const std::vector<Case> cases = {
      {"truncated", good.substr(0, good.size() / 2), "parse error"},
      {"empty", "", "parse error"},
      {"not_a_recording", table.dump(), "format: missing key: not a walker recording"},
      {"short_column", wrong_column.dump(), "frames.com_m.data: expected"},
  };
  for (const Case& c : cases) {
    const fs::path rec = d / (c.name + ".json"), page = d / (c.name + ".html");
    write(rec, c.text);
    const Outcome o = run_walker("view " + rec.string() + " --out " + page.string());
    EXPECT_EQ(o.code, 2) << c.name << ": " << o.output;
    EXPECT_NE(o.output.find(rec.string()), std::string::npos) << c.name << " names the file: " << o.output;
    EXPECT_NE(o.output.find(c.expected), std::string::npos) << c.name << ": " << o.output;
    EXPECT_FALSE(fs::exists(page)) << c.name;
  }
  const Outcome missing = run_walker("view " + (d / "no_such.json").string());
  EXPECT_EQ(missing.code, 2) << missing.output;
  EXPECT_NE(missing.output.find("no_such.json"), std::string::npos) << missing.output;
}

TEST(View, UsageErrors) {
  const fs::path d = fresh_dir("usage");
  Outcome o = run_walker("view");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.output.find("missing the recording"), std::string::npos) << o.output;
  o = run_walker("view " + recording().string() + " --three_js " + (d / "none.js").string() + " --out " + (d / "p.html").string());
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.output.find("libjs-three"), std::string::npos) << o.output;
  EXPECT_FALSE(fs::exists(d / "p.html"));
  o = run_walker("run --duration_s 1 --record_hz 500 --record " + (d / "t.json").string());
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.output.find("--record_hz"), std::string::npos) << o.output;
  o = run_walker("run --duration_s 1 --three_js " + (d / "none.js").string() + " --view " + (d / "t.html").string());
  EXPECT_EQ(o.code, 2) << "three.js is checked before the trial runs: " << o.output;
}

TEST(View, SixtySecondPageStaysUnderFiveMegabytes) {
  const fs::path d = fresh_dir("sixty");
  const Outcome o = run_walker("run --speed 1.0 --duration_s 60 --view " + (d / "t.html").string());
  ASSERT_EQ(o.code, 0) << o.output;
  ASSERT_NE(o.output.find("walking after 60.00 s"), std::string::npos) << "a whole minute is recorded: " << o.output;
  EXPECT_LT(fs::file_size(d / "t.html"), 5u * 1000 * 1000);
}
