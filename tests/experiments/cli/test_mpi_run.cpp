// Only in the MPI build (-DWALKER_MPI=ON): mpirun -n 3 walker reproduce --quick gives the
// OpenMP run's rows byte for byte, and a rank killed mid-run leaves a checkpoint that a
// local --resume finishes with the same rows.
#include <gtest/gtest.h>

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
using walker::testing::Outcome;
using walker::testing::run_walker;

namespace {

const std::string kMpirun = std::string(WALKER_MPIEXEC) + " --allow-run-as-root --oversubscribe";

Outcome run_mpi(int ranks, const std::string& args, const std::string& mpirun_options = "") {
  FILE* p = popen((kMpirun + " " + mpirun_options + " -n " + std::to_string(ranks) + " " + WALKER_BINARY + " " + args +
                   " 2>&1")
                      .c_str(),
                  "r");
  std::string out;
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

nlohmann::json rows_of(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in).at("rows");
}

std::string read_all(const fs::path& file) {
  std::ifstream in(file);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void expect_same_rows(const fs::path& a, const fs::path& b) {
  int tables = 0;
  for (const auto& entry : fs::directory_iterator(a)) {
    if (entry.path().extension() != ".json") continue;
    ++tables;
    ASSERT_TRUE(fs::exists(b / entry.path().filename())) << entry.path().filename();
    EXPECT_EQ(rows_of(entry.path()).dump(), rows_of(b / entry.path().filename()).dump()) << entry.path().filename();
  }
  EXPECT_GT(tables, 20);
}

// The child of `parent` that is MPI rank `rank` (mpirun starts the local ranks itself), or -1.
pid_t rank_pid(pid_t parent, int rank) {
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(e.path() / "stat");
    std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
    const auto close = text.rfind(')');
    if (close == std::string::npos) continue;
    char state;
    int ppid = 0;
    if (std::sscanf(text.c_str() + close + 1, " %c %d", &state, &ppid) != 2 || ppid != parent) continue;
    const std::string env = read_all(e.path() / "environ");
    if (env.find("OMPI_COMM_WORLD_RANK=" + std::to_string(rank) + std::string(1, '\0')) != std::string::npos)
      return static_cast<pid_t>(std::stoi(name));
  }
  return -1;
}

}  // namespace

TEST(MpiRun, ThreeRanksGiveTheOpenMpRows) {
  const fs::path local = walker::testing::fresh_dir("mpi_local"), mpi = walker::testing::fresh_dir("mpi_three");
  ASSERT_EQ(run_walker("reproduce --quick --no_figures --threads 2 --out " + local.string()).code, 0);
  const Outcome o = run_mpi(3, "reproduce --quick --no_figures --threads 1 --out " + mpi.string());
  ASSERT_EQ(o.code, 0) << o.output;
  EXPECT_NE(o.output.find("ran 156 trials"), std::string::npos) << o.output;
  EXPECT_TRUE(fs::exists(mpi / "REPORT.md"));
  expect_same_rows(local, mpi);
  // Rank 0 alone writes: no temporary or stray files of other ranks.
  for (const auto& entry : fs::directory_iterator(mpi))
    EXPECT_EQ(entry.path().filename().string().find(".tmp."), std::string::npos) << entry.path();
}

TEST(MpiRun, OptimiseBatchesGiveTheLocalHistory) {
  const fs::path d = walker::testing::fresh_dir("mpi_optimize");
  const std::string args = "optimize --ankle --space B_ankle:0.001:3:log --budget 12 --search_duration_s 2 "
                           "--final_duration_s 3 --finalists 2 --check_phases_rad 0.5,1.5 --replay none --out ";
  ASSERT_EQ(run_walker(args + (d / "local.json").string() + " --threads 2").code, 0);
  const Outcome o = run_mpi(3, args + (d / "mpi.json").string() + " --threads 1");
  ASSERT_EQ(o.code, 0) << o.output;
  std::ifstream a(d / "local.json"), b(d / "mpi.json");
  const auto local = nlohmann::json::parse(a), mpi = nlohmann::json::parse(b);
  for (const char* key : {"history", "finalists", "best", "reevaluation", "best_setup"})
    EXPECT_EQ(local.at(key).dump(), mpi.at(key).dump()) << key;
}

// Whether `mpirun <options> -n 2` gives each rank a single CPU (a container may refuse binding).
bool binds_to_one_cpu(const std::string& options) {
  FILE* p = popen((kMpirun + " " + options + " -n 2 grep Cpus_allowed_list /proc/self/status 2>&1").c_str(), "r");
  std::string out;
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  pclose(p);
  int single = 0;
  for (std::size_t at = out.find("Cpus_allowed_list:"); at != std::string::npos; at = out.find("Cpus_allowed_list:", at + 1)) {
    const std::string list = out.substr(at + 18, out.find('\n', at) - at - 18);
    single += list.find_first_of("-,") == std::string::npos ? 1 : 0;
  }
  return single == 2;
}

// mpirun binds each rank to one core by default: a rank's --threads then share it, which rank 0
// names once (measured: 2 ranks x 2 threads as fast as 2 x 1 on 2 cores, experiments/CLUSTER.md).
TEST(MpiRun, ThreadsThatShareACoreAreNamed) {
  if (std::thread::hardware_concurrency() < 2) GTEST_SKIP() << "needs 2 CPUs";
  if (!binds_to_one_cpu("--bind-to hwthread")) GTEST_SKIP() << "mpirun --bind-to hwthread does not bind here";
  const fs::path d = walker::testing::fresh_dir("mpi_bind");
  const std::string args = "reproduce --quick --no_figures --replays none --only turning --threads 2 --out ";
  const Outcome bound = run_mpi(2, args + (d / "bound").string(), "--bind-to hwthread");
  ASSERT_EQ(bound.code, 0) << bound.output;
  EXPECT_NE(bound.output.find("rank 0 runs 2 threads on 1 CPU, rank 1 runs 2 threads on 1 CPU: their threads share "
                              "cores"),
            std::string::npos)
      << bound.output;
  const Outcome unbound = run_mpi(2, args + (d / "unbound").string(), "--bind-to none");
  ASSERT_EQ(unbound.code, 0) << unbound.output;
  EXPECT_EQ(unbound.output.find("share cores"), std::string::npos) << unbound.output;
}

TEST(MpiRun, KilledRankLeavesAResumableCheckpoint) {
  const fs::path ref = walker::testing::fresh_dir("mpi_ref"), d = walker::testing::fresh_dir("mpi_killed");
  ASSERT_EQ(run_walker("reproduce --quick --no_figures --out " + ref.string()).code, 0);
  const fs::path checkpoint = d / "reproduce.checkpoint.jsonl", log = d / "log.txt";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string cmd = "exec " + kMpirun + " -n 3 " + WALKER_BINARY + " reproduce --quick --no_figures --threads 1 --out " +
                            d.string() + " >" + log.string() + " 2>&1";
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  auto lines = [&] {
    const std::string t = read_all(checkpoint);
    return std::count(t.begin(), t.end(), '\n');
  };
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (lines() < 10 && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_GE(lines(), 10) << read_all(log);
  const pid_t victim = rank_pid(pid, 1);
  ASSERT_GT(victim, 0) << "rank 1 not found among mpirun's children";
  ASSERT_EQ(kill(victim, SIGKILL), 0);
  const int code = walker::testing::wait_walker(pid);
  const std::string said = read_all(log);
  EXPECT_NE(code, 0) << said;
  EXPECT_FALSE(fs::exists(d / "turning.json")) << said;
  const std::string text = read_all(checkpoint);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n') << "no half-written line";

  const Outcome resumed = run_walker("reproduce --quick --no_figures --out " + d.string() + " --resume");
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  EXPECT_EQ(resumed.output.find(" 0 resumed"), std::string::npos) << resumed.output;
  expect_same_rows(ref, d);
}
