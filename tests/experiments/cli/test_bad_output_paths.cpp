// The output-path battery: what may already be at a path the walker writes. The rule
// (core/output_folder.hpp): nothing, or a regular file, which is replaced whole; a character
// device, a FIFO, a symbolic link (to a file, or to nothing) or a folder is refused, never
// replaced or written through. Every output of every command is tried against each kind of
// node, made in the case's own mkdtemp folder (mknod/mkfifo/symlink there; the machine's /dev is
// never touched), with the battery's rule (bad_input_battery.hpp): exit 2, the path named,
// every entry of the folder unchanged. Then a read-only folder and a full device (a 64 KiB
// tmpfs), where the machine lets the test mount one (skipped otherwise).
#include <gtest/gtest.h>

#include "tests/experiments/cli/bad_input_battery.hpp"
#include "tests/experiments/walker_process.hpp"

#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace walker::testing;

enum class Node { device, fifo, link, dangling_link, folder };

const char* node_name(Node n) {
  switch (n) {
    case Node::device: return "Device";
    case Node::fifo: return "Fifo";
    case Node::link: return "Link";
    case Node::dangling_link: return "DanglingLink";
    case Node::folder: return "Folder";
  }
  return "?";
}

// Makes the node at `p` (its folder created); a link points to {d}/target.txt ("keep"), a
// dangling one to {d}/absent.txt. Returns false when the machine refuses (mknod needs CAP_MKNOD).
bool make_node(Node n, const fs::path& d, const fs::path& p) {
  fs::create_directories(p.parent_path());
  switch (n) {
    case Node::device:
      // The numbers of /dev/null: if the rule failed, a write through it would go nowhere.
      return ::mknod(p.c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0;
    case Node::fifo: return ::mkfifo(p.c_str(), 0644) == 0;
    case Node::link:
      put(d / "target.txt", "keep");
      fs::create_symlink(d / "target.txt", p);
      return true;
    case Node::dangling_link: fs::create_symlink(d / "absent.txt", p); return true;
    case Node::folder:
      fs::create_directories(p);
      put(p / "inside.txt", "keep");
      return true;
  }
  return false;
}

// One output of one command: the command line, where its node goes (relative to {d}), and what
// the case needs besides (a spec, a recording, shards).
struct Output {
  std::string name;
  std::string args;
  std::string at;
  std::function<void(const fs::path&)> prepare = {};
  bool folder_ok = false;  // a folder is what belongs there (figures/, an --out folder): not a case
  bool all_kinds = false;  // also the dangling link and the folder (the others: device, FIFO, link)
};

void recording(const fs::path& d) { run_for_case("run --duration_s 0.2 --record {d}/rec.json", d); }

void own_spec(const fs::path& d) {
  spec_edited([](nlohmann::ordered_json&) {})(d);
}

void stand_shards(const fs::path& d) {
  for (const char* k : {"1/2", "2/2"})
    run_for_case(std::string("reproduce --quick --only static_foot_force_sum --replays none --no_figures --threads 1 --out {d}/s --shard ") + k, d);
}

std::vector<Output> outputs() {
  const std::string run = "run --duration_s 0.1";
  const std::string reproduce = "reproduce --quick --only turning --replays none --out {d}/out";
  return {
      {"RunRecordCsv", run + " --record {d}/x.csv", "x.csv", {}, false, true},
      {"RunRecordJson", run + " --record {d}/x.json", "x.json"},
      {"RunView", run + " --view {d}/x.html", "x.html", {}, false, true},
      {"View", "view {d}/rec.json --out {d}/x.html", "x.html", recording, false, true},
      {"ViewDefaultOut", "view {d}/rec.json", "rec.html", recording},
      {"OptimizeOut", "optimize --budget 1 --ankle --space B_ankle:0:1 --out {d}/x.json", "x.json"},
      {"OptimizeReplay", "optimize --budget 1 --ankle --space B_ankle:0:1 --out {d}/o.json --replay {d}/x.html", "x.html"},
      {"PhysicsStudyOut", "physics-study --quick --out {d}/x.json", "x.json"},
      {"BenchOut", "bench --quick --out {d}/x.json", "x.json"},
      {"LearnOut", "learn --csv {ref}/hoap2_walk.csv --out {d}/x.json", "x.json"},
      {"ReproduceTable", reproduce, "out/turning.json", {}, false, true},
      {"ReproduceReport", reproduce, "out/REPORT.md"},
      {"ReproduceCheckpoint", reproduce, "out/reproduce.checkpoint.jsonl", {}, false, true},
      {"ReproduceFiguresFolder", reproduce, "out/figures", {}, true},
      {"ReproduceOutFolder", reproduce, "out", {}, true, true},
      {"SweepTable", "sweep {d}/spec.json --quick --out {d}/out", "out/mine.json", own_spec},
      {"SweepFigure", "sweep {d}/spec.json --quick --out {d}/out", "out/mine.svg", own_spec},
      {"RecordsTable", "records --quick --out {d}/out", "out/records.json"},
      {"RecordsReplaysFolder", "records --quick --out {d}/out", "out/replays", {}, true},
      {"ScalingLawsTable", "scaling-laws --quick --out {d}/out", "out/scaling_laws.json"},
      {"FidelityTable", "fidelity --quick --out {d}/out", "out/fidelity.json"},
      {"MergeCheckpoint",
       "merge {d}/s/reproduce.checkpoint.shard-1-of-2.jsonl {d}/s/reproduce.checkpoint.shard-2-of-2.jsonl --out {d}/m",
       "m/reproduce.checkpoint.jsonl", stand_shards},
  };
}

struct OutputCase {
  Output output;
  Node node;
};

void PrintTo(const OutputCase& c, std::ostream* os) { *os << "walker " << c.output.args << " with a " << node_name(c.node); }

std::vector<OutputCase> output_cases() {
  std::vector<OutputCase> cases;
  for (const Output& o : outputs())
    for (Node n : {Node::device, Node::fifo, Node::link, Node::dangling_link, Node::folder}) {
      if (n == Node::folder && o.folder_ok) continue;
      if ((n == Node::dangling_link || n == Node::folder) && !o.all_kinds) continue;
      cases.push_back({o, n});
    }
  return cases;
}

class OutputPaths : public ::testing::TestWithParam<OutputCase> {};

TEST_P(OutputPaths, AnythingButARegularFileIsRefusedAndKept) {
  const OutputCase& c = GetParam();
  const fs::path dir = fresh_dir("out_" + c.output.name + "_" + node_name(c.node));
  if (c.output.prepare) c.output.prepare(dir);
  if (!make_node(c.node, dir, dir / c.output.at)) {
    const std::string why = std::strerror(errno);
    fs::remove_all(dir);
    GTEST_SKIP() << "cannot make a " << node_name(c.node) << " here: " << why;
  }
  expect_refused_and_nothing_written({c.output.name, c.output.args, "{d}/" + c.output.at}, dir);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Battery, OutputPaths, ::testing::ValuesIn(output_cases()),
                         [](const ::testing::TestParamInfo<OutputCase>& i) {
                           return i.param.output.name + "_" + node_name(i.param.node);
                         });

TEST(OutputPathsBattery, CoversEveryCommandThatWrites) { EXPECT_GE(output_cases().size(), 70u); }

// A small tmpfs at `at`, or false when the machine does not let this process mount (no root, no
// CAP_SYS_ADMIN, a container without it).
bool mount_small_tmpfs(const fs::path& at, bool read_only) {
  fs::create_directories(at);
  return ::mount("tmpfs", at.c_str(), "tmpfs", read_only ? MS_RDONLY : 0, "size=64k,mode=0755") == 0;
}

// Unmounts on leaving the scope (not copyable: a copy would unmount early).
struct Mounted {
  explicit Mounted(fs::path p) : at(std::move(p)) {}
  Mounted(const Mounted&) = delete;
  Mounted& operator=(const Mounted&) = delete;
  ~Mounted() { ::umount2(at.c_str(), MNT_DETACH); }
  fs::path at;
};

// A folder that cannot be written. chmod does it for a user; root writes through any mode, so
// as root it is a read-only tmpfs (with a file put there before it was made read-only).
TEST(OutputPathsBattery, AReadOnlyFolderIsRefusedAndKept) {
  const fs::path dir = fresh_dir("out_read_only");
  const fs::path ro = dir / "ro";
  std::unique_ptr<Mounted> mounted;
  if (::geteuid() == 0) {
    if (!mount_small_tmpfs(ro, false)) {
      const std::string why = std::strerror(errno);
      fs::remove_all(dir);
      GTEST_SKIP() << "root, and no tmpfs can be mounted here (" << why << "): no folder is read-only to root";
    }
    mounted = std::make_unique<Mounted>(ro);
    put(ro / "x.html", "old");
    ASSERT_EQ(::mount(nullptr, ro.c_str(), nullptr, MS_REMOUNT | MS_RDONLY, nullptr), 0) << std::strerror(errno);
  } else {
    fs::create_directories(ro);
    put(ro / "x.html", "old");
    fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read | fs::perms::group_exec |
                            fs::perms::others_read | fs::perms::others_exec);
  }
  for (const auto& [args, needle] : std::vector<std::pair<std::string, std::string>>{
           {"run --duration_s 0.1 --view {d}/ro/x.html", "folder '{d}/ro' is not writable"},
           {"run --duration_s 0.1 --record {d}/ro/new.csv", "folder '{d}/ro' is not writable"},
           {"reproduce --quick --only turning --out {d}/ro/out", "folder '{d}/ro' is not writable"},
           {"sweep {src}/experiments/data/examples/speed_with_scaled_gains.json --quick --out {d}/ro", "folder '{d}/ro' is not writable"},
       }) {
    SCOPED_TRACE(args);
    expect_refused_and_nothing_written({"ReadOnly", args, needle}, dir);
  }
  mounted.reset();
  fs::permissions(ro, fs::perms::owner_all);
  fs::remove_all(dir);
}

// A device that fills up: the write fails with ENOSPC, which is an error naming the path; the
// file that was there is kept as it was and no temporary is left beside it.
TEST(OutputPathsBattery, AFullDeviceIsAnErrorNamingThePathAndKeepsTheOldFile) {
  const fs::path dir = fresh_dir("out_full");
  const fs::path full = dir / "full";
  if (!mount_small_tmpfs(full, false)) {
    const std::string why = std::strerror(errno);
    fs::remove_all(dir);
    GTEST_SKIP() << "no tmpfs can be mounted here (" << why << ")";
  }
  {
    const Mounted mounted(full);
    put(full / "x.html", "old");
    // The page inlines three.js (about 600 KB): it cannot fit in 64 KiB.
    for (const auto& [args, needle] : std::vector<std::pair<std::string, std::string>>{
             {"run --duration_s 0.1 --view {d}/full/x.html", "cannot write {d}/full/x.html"},
             {"run --duration_s 0.1 --view {d}/full/new.html", "cannot write {d}/full/new.html"},
         }) {
      SCOPED_TRACE(args);
      expect_refused_and_nothing_written({"Full", args, needle}, dir);
    }
    const auto o = run_walker(fill_case("run --duration_s 0.1 --view {d}/full/x.html", dir));
    EXPECT_NE(o.output.find("No space left on device"), std::string::npos) << o.output;
  }
  fs::remove_all(dir);
}

}  // namespace
