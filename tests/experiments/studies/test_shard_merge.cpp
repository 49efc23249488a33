// Job arrays: the shards 1/3..3/3 of reproduce --quick, merged, give the local run's rows;
// shards of another run, or missing ones, are refused with exit 2.
#include <gtest/gtest.h>

#include "experiments/studies/shard_merge.hpp"
#include "tests/experiments/walker_process.hpp"

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;
using walker::testing::Outcome;
using walker::testing::run_walker;

namespace {

nlohmann::json rows_of(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in).at("rows");
}

std::string shard_file(const fs::path& dir, int k, int n) {
  return (dir / ("reproduce.checkpoint.shard-" + std::to_string(k) + "-of-" + std::to_string(n) + ".jsonl")).string();
}

}  // namespace

TEST(ShardMerge, FinishingCommandSwapsShardForResume) {
  EXPECT_EQ(walker::finishing_command({"reproduce", "--quick", "--shard", "2/3", "--out", "s", "--force"}, "m"),
            (std::vector<std::string>{"reproduce", "--quick", "--out", "m", "--resume"}));
  EXPECT_EQ(walker::finishing_command({"sweep", "--shard=1/2", "--out=s", "--spec", "a.json"}, "m"),
            (std::vector<std::string>{"sweep", "--spec", "a.json", "--out", "m", "--resume"}));
}

TEST(ShardMerge, ThreeShardsMergedEqualTheLocalRun) {
  const fs::path ref = walker::testing::fresh_dir("merge_ref"), s = walker::testing::fresh_dir("merge_shards"),
                 m = walker::testing::fresh_dir("merge_out");
  const std::string run = "reproduce --quick --no_figures --threads 2 --out ";
  ASSERT_EQ(run_walker(run + ref.string()).code, 0);
  for (int k = 1; k <= 3; ++k) {
    const Outcome o = run_walker(run + s.string() + " --shard " + std::to_string(k) + "/3");
    ASSERT_EQ(o.code, 0) << o.output;
    EXPECT_NE(o.output.find("walker merge"), std::string::npos) << o.output;
    std::ifstream in(shard_file(s, k, 3));
    std::string header, record;
    std::getline(in, header);
    std::getline(in, record);
    EXPECT_NE(header.find("\"shard\":\"" + std::to_string(k) + "/3\""), std::string::npos) << header;
    EXPECT_NE(record.find("\"wall_s\":"), std::string::npos) << "per-trial wall time: " << record;
  }
  EXPECT_FALSE(fs::exists(s / "turning.json")) << "a shard writes no table";

  // Missing: named, refused.
  const Outcome partial = run_walker("merge " + shard_file(s, 1, 3) + " " + shard_file(s, 3, 3) + " --out " + m.string());
  EXPECT_EQ(partial.code, 2) << partial.output;
  EXPECT_NE(partial.output.find("shard 2/3 is missing"), std::string::npos) << partial.output;
  // Given twice: refused.
  EXPECT_EQ(run_walker("merge " + shard_file(s, 1, 3) + " " + shard_file(s, 1, 3) + " " + shard_file(s, 2, 3) + " --out " + m.string()).code, 2);

  const Outcome merged = run_walker("merge " + shard_file(s, 1, 3) + " " + shard_file(s, 2, 3) + " " + shard_file(s, 3, 3) +
                                    " --out " + m.string());
  ASSERT_EQ(merged.code, 0) << merged.output;
  EXPECT_NE(merged.output.find("ran 0 trials"), std::string::npos) << merged.output;
  EXPECT_TRUE(fs::exists(m / "REPORT.md"));
  int tables = 0;
  for (const auto& entry : fs::directory_iterator(ref)) {
    if (entry.path().extension() != ".json") continue;
    ++tables;
    EXPECT_EQ(rows_of(entry.path()).dump(), rows_of(m / entry.path().filename()).dump()) << entry.path().filename();
  }
  EXPECT_GT(tables, 20);
}

TEST(ShardMerge, ShardsOfDifferentRunsAreRefused) {
  const fs::path a = walker::testing::fresh_dir("merge_a"), b = walker::testing::fresh_dir("merge_b"),
                 m = walker::testing::fresh_dir("merge_mismatch");
  ASSERT_EQ(run_walker("reproduce --quick --no_figures --only turning --out " + a.string() + " --shard 1/2").code, 0);
  // Another job list (another table) and other settings (no figures vs figures).
  ASSERT_EQ(run_walker("reproduce --quick --no_figures --only slope --out " + b.string() + " --shard 2/2").code, 0);
  const Outcome o = run_walker("merge " + shard_file(a, 1, 2) + " " + shard_file(b, 2, 2) + " --out " + m.string());
  EXPECT_EQ(o.code, 2) << o.output;
  EXPECT_NE(o.output.find("come from different"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find(shard_file(b, 2, 2)), std::string::npos) << o.output;
  const Outcome settings = run_walker("reproduce --quick --only turning --out " + b.string() + " --shard 2/2 --force");
  ASSERT_EQ(settings.code, 0) << settings.output;
  const Outcome o2 = run_walker("merge " + shard_file(a, 1, 2) + " " + shard_file(b, 2, 2) + " --out " + m.string());
  EXPECT_EQ(o2.code, 2) << o2.output;
  EXPECT_NE(o2.output.find("different settings"), std::string::npos) << o2.output;
  // Not a shard at all.
  std::ofstream(m / "x.jsonl") << "{\"checkpoint\":\"walker-search\",\"version\":2,\"spec_hash\":\"0\"}\n";
  EXPECT_EQ(run_walker("merge " + (m / "x.jsonl").string() + " --out " + m.string()).code, 2);
  EXPECT_EQ(run_walker("merge " + shard_file(a, 1, 2)).code, 2) << "no --out";
}
