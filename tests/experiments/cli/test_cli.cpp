// The walker command line: exit codes 0 / 1 / 2 and messages that name the culprit.
#include <gtest/gtest.h>

#include "tests/experiments/walker_process.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>
#include <sys/wait.h>

namespace {

using walker::testing::Outcome;
using walker::testing::run_walker;

std::string temp_file(const std::string& name, const std::string& text) {
  static const std::filesystem::path dir = walker::testing::fresh_dir("cli");
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

}  // namespace

TEST(Cli, HelpAndUnknownCommand) {
  EXPECT_EQ(run_walker("--help").code, 0);
  const Outcome o = run_walker("fly");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.output.find("unknown command 'fly'"), std::string::npos);
}

// The commands as `walker --help` lists them, so that a new command is covered without
// editing this test; the known ones must all be there.
std::vector<std::string> listed_commands() {
  const std::string help = run_walker("--help").output;
  std::vector<std::string> names;
  std::istringstream lines(help.substr(help.find("commands:")));
  std::string line;
  while (std::getline(lines, line))
    if (line.rfind("  ", 0) == 0 && line.size() > 2 && line[2] != ' ') names.push_back(line.substr(2, line.find(' ', 2) - 2));
  return names;
}

TEST(Cli, EverySubcommandHasHelpWithUnits) {
  const std::vector<std::string> names = listed_commands();
  for (const char* known : {"reproduce", "sweep", "fidelity", "run", "view", "learn", "stand", "replay", "physics-study",
                            "bench", "optimize", "scaling-laws", "records"})
    EXPECT_NE(std::find(names.begin(), names.end(), known), names.end()) << known << " missing from walker --help";
  for (const std::string& c : names) {
    SCOPED_TRACE(c);
    const Outcome o = run_walker(c + " --help");
    EXPECT_EQ(o.code, 0);
    EXPECT_NE(o.output.find("usage: walker " + c), std::string::npos) << o.output;
    // Every number option shows its unit ("[1]" for a plain count or factor) and its range.
    std::istringstream lines(o.output);
    std::string line;
    int numbers = 0;
    while (std::getline(lines, line)) {
      if (line.rfind("  --", 0) != 0 || line.find(" .. ") == std::string::npos) continue;
      ++numbers;
      const std::string name = line.substr(2, line.find(' ', 2) - 2);
      EXPECT_NE(line.find(name + " ["), std::string::npos) << "no unit: " << line;
    }
    const bool has_numbers = c != "view" && c != "learn" && c != "physics-study" && c != "merge";
    if (has_numbers) {
      EXPECT_GT(numbers, 0) << "no number option with a unit and a range";
    }
  }
  const Outcome run = run_walker("run --help");
  EXPECT_NE(run.output.find("--slope_deg [deg]"), std::string::npos);
  EXPECT_NE(run.output.find("--B_ankle"), std::string::npos);
}

TEST(Cli, BadOptionsAreUsageErrors) {
  Outcome o = run_walker("stand --bogus 1");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.output.find("--bogus"), std::string::npos);
  o = run_walker("stand --seconds abc");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.output.find("--seconds"), std::string::npos);
  o = run_walker("run --B_ankle nan");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.output.find("--B_ankle"), std::string::npos);
  o = run_walker("run --slope_deg 90");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.output.find("outside"), std::string::npos);
}

TEST(Cli, ConfigErrorsNameFileAndKey) {
  Outcome o = run_walker("run --config /nonexistent/run.json");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.output.find("/nonexistent/run.json"), std::string::npos);
  const std::string bad = temp_file("bad.json", R"({"gains": {"B_knee": 300, "B_kneee": 1}})");
  o = run_walker("run --config " + bad);
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.output.find("gains.B_kneee"), std::string::npos) << o.output;
  const std::string range = temp_file("range.json", R"({"condition": {"speed": -3}})");
  o = run_walker("run --config " + range);
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.output.find("condition.speed"), std::string::npos) << o.output;
  const std::string type = temp_file("type.json", R"({"reflexes": {"knee": "yes"}})");
  o = run_walker("run --config " + type);
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.output.find("reflexes.knee"), std::string::npos) << o.output;
}

TEST(Cli, MissingGaitFileIsAFailedRun) {
  const Outcome o = run_walker("run --gait /nonexistent/gait.json --duration_s 0.1");
  EXPECT_NE(o.code, 0);
  EXPECT_NE(o.output.find("/nonexistent/gait.json"), std::string::npos);
}

TEST(Cli, StandAndShortRunSucceed) {
  Outcome o = run_walker("stand --seconds 0.5 --json");
  EXPECT_EQ(o.code, 0) << o.output;
  EXPECT_NE(o.output.find("\"sum_force_N\""), std::string::npos);
  o = run_walker("run --duration_s 0.5 --json");
  EXPECT_EQ(o.code, 0) << o.output;
  EXPECT_NE(o.output.find("\"walk_time_s\""), std::string::npos);
}

TEST(Cli, BenchQuickSmoke) {
  if (!std::filesystem::exists(WALKER_REFERENCE_DIR "/hoap2_walk.csv")) GTEST_SKIP() << "no walk CSV beside the checkout";
  const Outcome o = run_walker("bench --quick");
  EXPECT_EQ(o.code, 0) << o.output;
  EXPECT_NE(o.output.find("bit-identical"), std::string::npos) << o.output;
}
