// Replay pages written by walker reproduce (beside the tables, linked from REPORT.md),
// walker records and walker optimize: the rule of experiments/report/replays.hpp, and each page holds
// the very trial the result file counted.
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

// A folder that does not exist yet (the command makes it), in a new folder of its own: ctest
// runs these tests side by side.
fs::path fresh_dir(const std::string& name) { return walker::testing::fresh_dir("replays_" + name) / "out"; }

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The recording a page embeds.
nlohmann::json embedded_recording(const fs::path& page) {
  const std::string html = slurp(page);
  const std::string open = "<script type=\"application/json\" id=\"walker-recording\">";
  const auto a = html.find(open);
  const auto b = html.find("</script>", a);
  if (a == std::string::npos || b == std::string::npos) return nullptr;
  return nlohmann::json::parse(html.substr(a + open.size(), b - a - open.size()));
}

}  // namespace

TEST(Replays, ReproduceWritesTheThesisBestRowOfEachSectionsFirstTable) {
  const fs::path out = fresh_dir("reproduce");
  const Outcome o = run_walker(
      "reproduce --quick --no_figures --only baseline_no_feedback,static_foot_force_sum,hip_reflex_gyro,reflex_combinations,"
      "turning,reduced_gravity --out " + out.string());
  ASSERT_EQ(o.code, 0) << o.output;
  EXPECT_EQ(o.output.find("warning"), std::string::npos) << o.output;
  const std::string report = slurp(out / "REPORT.md");
  // Section leads get one page: the thesis's best row (hip: B1 = 2040, 31 s; turning: the
  // smallest radius; reduced gravity: its first row at our best speed). The stand table and
  // the second table of section 3.5 get none.
  const std::vector<std::pair<std::string, int>> expected = {
      {"baseline_no_feedback", 0}, {"hip_reflex_gyro", 3}, {"turning", 3}, {"reduced_gravity", 0}};
  for (const auto& [id, row] : expected) {
    const std::string file = "replays/" + id + "_row" + std::to_string(row) + ".html";
    ASSERT_TRUE(fs::exists(out / file)) << file;
    EXPECT_NE(report.find("](" + file + ")"), std::string::npos) << "REPORT.md links " << file;
    std::ifstream in(out / (id + ".json"));
    const nlohmann::json table = nlohmann::json::parse(in);
    ASSERT_EQ(table["replays"].size(), 1u) << id;
    const nlohmann::json& entry = table["replays"][0];
    EXPECT_EQ(entry["row"], row);
    EXPECT_EQ(entry["file"], file);
    const nlohmann::json rec = embedded_recording(out / file);
    ASSERT_TRUE(rec.is_object()) << file;
    EXPECT_EQ(rec["format"], "walker-recording");
    EXPECT_EQ(rec["result"]["walk_time_s"], entry["walk_time_s"]);
    EXPECT_DOUBLE_EQ(rec["frames"]["record_dt_s"].get<double>(), 0.04);  // 25 Hz
    const nlohmann::json& row_json = table["rows"][row];
    if (row_json.contains("repeats")) {  // the trial the table counted at the first start phase
      const nlohmann::json& first = row_json["repeats"][0];
      EXPECT_EQ(first["status"], entry["status"]) << id;
      if (first["walk_time_s"].is_number()) {
        EXPECT_EQ(first["walk_time_s"], entry["walk_time_s"]) << id;
      }
    }
  }
  for (const char* id : {"static_foot_force_sum", "reflex_combinations"}) {
    std::ifstream in(out / (std::string(id) + ".json"));
    EXPECT_FALSE(nlohmann::json::parse(in).contains("replays")) << id;
  }
  // --replays none writes none; a wrong value is a usage error.
  const fs::path none = fresh_dir("none");
  ASSERT_EQ(run_walker("reproduce --quick --no_figures --replays none --only baseline_no_feedback --out " + none.string()).code, 0);
  EXPECT_FALSE(fs::exists(none / "replays"));
  EXPECT_EQ(run_walker("reproduce --quick --replays some --only baseline_no_feedback --out " + none.string()).code, 2);
}

TEST(Replays, RecordsAndOptimizeWriteTheirWinnersReplay) {
  const fs::path out = fresh_dir("records");
  Outcome o = run_walker("records --quick --quiet --only highest_speed --out " + out.string());
  ASSERT_EQ(o.code, 0) << o.output;
  std::ifstream in(out / "records.json");
  const nlohmann::json records = nlohmann::json::parse(in);
  const nlohmann::json& record = records["records"][0]["record"];
  ASSERT_TRUE(record.is_object()) << "the quick ladder's first level passes";
  ASSERT_EQ(record["replay"], "replays/records_highest_speed.html");
  const nlohmann::json rec = embedded_recording(out / "replays/records_highest_speed.html");
  ASSERT_TRUE(rec.is_object());
  EXPECT_EQ(rec["result"]["walk_time_s"], record["final_trial"]["walk_time_s"]);

  const fs::path opt = fresh_dir("optimize");
  fs::create_directories(opt);
  o = run_walker("optimize --ankle --space B_ankle:0.001:3:log --budget 3 --search_duration_s 1 --final_duration_s 1 --finalists 1 --check_phases_rad 1 "
                 "--quiet --out " + (opt / "o.json").string());
  ASSERT_EQ(o.code, 0) << o.output;
  ASSERT_TRUE(fs::exists(opt / "o_replay.html"));
  std::ifstream oin(opt / "o.json");
  const nlohmann::json table = nlohmann::json::parse(oin);
  EXPECT_EQ(table["replay"]["file"], (opt / "o_replay.html").string());
  EXPECT_EQ(embedded_recording(opt / "o_replay.html")["result"]["walk_time_s"],
            table["best"]["per_condition"][0]["trial"]["walk_time_s"]);
  o = run_walker("optimize --ankle --space B_ankle:0.001:3:log --budget 3 --search_duration_s 1 --final_duration_s 1 --finalists 1 --check_phases_rad 1 "
                 "--quiet --replay none --out " + (opt / "p.json").string());
  ASSERT_EQ(o.code, 0) << o.output;
  EXPECT_FALSE(fs::exists(opt / "p_replay.html"));
}
