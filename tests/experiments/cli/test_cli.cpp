// The walker command line: exit codes 0 / 1 / 2 and messages that name the culprit.
#include <gtest/gtest.h>

#include "tests/experiments/walker_process.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <set>
#include <string>
#include <vector>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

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
    const bool has_numbers = c != "view" && c != "learn" && c != "physics-study" && c != "merge" && c != "export";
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

TEST(Cli, RepeatRunsATableRowsTrialAsTheTableRanIt) {
  // A row's repeats differ in their start phase only; --repeat K puts that together (it took
  // #/rows/N/repeats/K/start_phase_rad by hand before).
  const std::filesystem::path d = walker::testing::fresh_dir("cli_repeat");
  std::ofstream(d / "spec.json") << R"({"id": "r", "base": {"condition": {"speed": 1.1, "duration_s": 6},
      "reflexes": {"knee": true}}, "rows": [{"B_knee": 300}], "repeats": 3})";
  ASSERT_EQ(run_walker("sweep " + (d / "spec.json").string() + " --no_figures --out " + d.string()).code, 0);
  std::ifstream in(d / "r.json");
  const nlohmann::json table = nlohmann::json::parse(in);
  const auto& repeats = table.at("rows")[0].at("repeats");
  ASSERT_EQ(repeats.size(), 3u);
  const std::string row = (d / "r.json").string() + "#/rows/0/setup";
  std::set<std::string> distinct;
  for (int k = 0; k < 3; ++k) {
    const Outcome o = run_walker("run --json --config " + row + " --repeat " + std::to_string(k));
    ASSERT_EQ(o.code, 0) << o.output;
    const nlohmann::json j = nlohmann::json::parse(o.output);
    const nlohmann::json& rep = repeats[static_cast<std::size_t>(k)];
    EXPECT_EQ(j.at("setup").at("condition").at("start_phase_rad"), rep.at("start_phase_rad"));
    EXPECT_EQ(j.at("result").at("status"), rep.at("status"));
    if (rep.at("walk_time_s").is_number()) {
      EXPECT_EQ(j.at("result").at("walk_time_s"), rep.at("walk_time_s"));
    }
    EXPECT_EQ(j.at("result").at("distance_m"), rep.at("distance_m"));
    distinct.insert(j.at("result").at("distance_m").dump());
  }
  EXPECT_EQ(distinct.size(), 3u) << "the three start phases ran the same trial";
  Outcome o = run_walker("run --json --config " + row + " --repeat 3");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.output.find("rows[0].repeats"), std::string::npos) << o.output;
  o = run_walker("run --repeat 1");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.output.find("--repeat"), std::string::npos) << o.output;
}

TEST(Cli, UnknownOptionNamesTheOneMeant) {
  Outcome o = run_walker("run --slope 5");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.output.find("unknown option --slope; did you mean --slope_deg?"), std::string::npos) << o.output;
  o = run_walker("run --B_ankel 0.2");
  EXPECT_NE(o.output.find("did you mean --B_ankle"), std::string::npos) << o.output;
  o = run_walker("run --zzzzzz 1");
  EXPECT_NE(o.output.find("unknown option --zzzzzz (see --help)"), std::string::npos) << o.output;
}

TEST(Cli, TheSlopeTablesReflexesAreNamed) {
  // Written only in REPORT.md's assumptions before; now in reproduce --help and --list.
  const Outcome help = run_walker("reproduce --help");
  EXPECT_NE(help.output.find("the slope table: ankle eq17, knee eq20, sagittal, torso"), std::string::npos) << help.output;
  const Outcome list = run_walker("reproduce --list");
  EXPECT_EQ(list.code, 0) << list.output;
  EXPECT_NE(list.output.find("reflexes: ankle eq17, knee eq20, sagittal, torso"), std::string::npos) << list.output;
  EXPECT_NE(list.output.find("baseline_no_feedback"), std::string::npos);
}
