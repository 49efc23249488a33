// Ctrl-C during a batch run: exit 130, a resume hint, a checkpoint that --resume finishes
// with tables identical to an uninterrupted run.
#include <gtest/gtest.h>

#include "experiments/cli/resume_command.hpp"
#include "tests/experiments/walker_process.hpp"

#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;
using walker::testing::run_walker;

namespace {

nlohmann::json rows_of(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in).at("rows");
}

std::size_t line_count(const fs::path& file) {
  std::ifstream in(file);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

std::string read_all(const fs::path& file) {
  std::ifstream in(file);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

const std::string kTables = "baseline_no_feedback,reflex_combinations,turning";

}  // namespace

TEST(ResumeCommand, AddsResumeDropsForceAndQuotes) {
  EXPECT_EQ(walker::resume_command_line("reproduce", {"--quick", "--force", "--out", "my dir"}),
            "walker reproduce --quick --out 'my dir' --resume");
  EXPECT_EQ(walker::resume_command_line("sweep", {"--resume", "--spec", "a.json"}), "walker sweep --resume --spec a.json");
  EXPECT_EQ(walker::resume_command_line("records", {"--out", "x"}), "");
}

TEST(ResumeCommand, SigintStopsWith130AndResumeGivesTheSameTables) {
  const fs::path ref = walker::testing::fresh_dir("sigint_ref"), d = walker::testing::fresh_dir("sigint_run");
  const std::string common = "reproduce --quick --no_figures --threads 1 --only " + kTables + " --out ";
  ASSERT_EQ(run_walker(common + ref.string()).code, 0);

  const fs::path checkpoint = d / "reproduce.checkpoint.jsonl", log = d / "log.txt";
  const pid_t pid = walker::testing::start_walker(common + d.string(), log.string());
  // After the header and the first record line.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!(fs::exists(checkpoint) && line_count(checkpoint) >= 2) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_GE(line_count(checkpoint), 2u) << read_all(log);
  ASSERT_EQ(kill(pid, SIGINT), 0);
  const int code = walker::testing::wait_walker(pid);
  const std::string said = read_all(log);
  ASSERT_EQ(code, 130) << said;
  EXPECT_NE(said.find("SIGINT"), std::string::npos) << said;
  EXPECT_NE(said.find(common + d.string() + " --resume"), std::string::npos) << said;
  EXPECT_FALSE(fs::exists(d / "turning.json")) << "an interrupted run writes no table";
  const std::string text = read_all(checkpoint);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n') << "no half-written line";

  const auto resumed = run_walker(common + d.string() + " --resume");
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  EXPECT_EQ(resumed.output.find(" 0 resumed"), std::string::npos) << resumed.output;
  for (const auto& id : {"baseline_no_feedback", "reflex_combinations", "turning"})
    EXPECT_EQ(rows_of(ref / (std::string(id) + ".json")).dump(), rows_of(d / (std::string(id) + ".json")).dump()) << id;
}
