// write_text_atomic: old file or new file, never a mix; failures name the path and keep the old.
#include "core/atomic_file.hpp"

#include <grp.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "tests/temp_dir_test.hpp"

namespace walker {
namespace {

namespace fs = std::filesystem;

using walker::testing::contains;
using walker::testing::slurp;
using AtomicFile = walker::testing::TempDirTest;

TEST_F(AtomicFile, SuccessfulWriteReplacesTheFileAndLeavesNoTemporary) {
  const std::string path = (dir / "report.md").string();
  write_text_atomic(path, "old\n");
  write_text_atomic(path, "# new\n");
  EXPECT_EQ(slurp(path), "# new\n");
  EXPECT_EQ(listing(), std::vector<std::string>{"report.md"});
}

// A big document, distinct per `tag`, so a partial write would be visible.
std::string big_text(int tag) {
  std::ostringstream text;
  text << "tag " << tag << "\n";
  for (int i = 0; i < 200000; ++i) text << tag + i * 1e-3 << "\n";
  return text.str();
}

TEST_F(AtomicFile, KilledWriterLeavesOldOrNewCompleteFile) {
  const std::string path = (dir / "table.json").string();
  const std::string old_text = "{\"tag\": 0}\n";
  const std::string a = big_text(1), b = big_text(2);
  write_text_atomic(path, old_text);
  int saw_new = 0;
  for (int trial = 0; trial < 8; ++trial) {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {  // keep rewriting until killed
      try {
        for (;;) {
          write_text_atomic(path, a);
          write_text_atomic(path, b);
        }
      } catch (...) {
        ::_exit(1);
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(3 + 17 * trial));
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the writer stopped by itself (a write failed?)";
    const std::string now = slurp(path);
    EXPECT_TRUE(now == old_text || now == a || now == b) << "trial " << trial << ": " << now.size() << " bytes";
    saw_new += now != old_text;
  }
  // The later trials run long enough for several complete writes.
  EXPECT_GT(saw_new, 0);
}

TEST_F(AtomicFile, FailedWriteThrowsAndKeepsTheOldFile) {
  const std::string path = (dir / "table.json").string();
  write_text_atomic(path, "old\n");
  // A file size limit makes write() fail part way (EFBIG), even for root.
  rlimit saved{};
  ::getrlimit(RLIMIT_FSIZE, &saved);
  auto* saved_handler = ::signal(SIGXFSZ, SIG_IGN);
  rlimit small = saved;
  small.rlim_cur = 4096;
  ::setrlimit(RLIMIT_FSIZE, &small);
  std::string message;
  try {
    write_text_atomic(path, big_text(1));
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  ::setrlimit(RLIMIT_FSIZE, &saved);
  ::signal(SIGXFSZ, saved_handler);
  EXPECT_TRUE(contains(message, "cannot write " + path + ": write failed")) << message;
  EXPECT_EQ(slurp(path), "old\n");
  EXPECT_EQ(listing(), std::vector<std::string>{"table.json"});
}

TEST_F(AtomicFile, FailedRenameThrowsAndRemovesTheTemporary) {
  const fs::path target = dir / "table.json";  // a non-empty directory: rename onto it fails
  fs::create_directories(target / "keep");
  EXPECT_THROW(write_text_atomic(target.string(), "new\n"), std::runtime_error);
  EXPECT_TRUE(fs::is_directory(target / "keep"));
  EXPECT_EQ(listing(), std::vector<std::string>{"table.json"});
}

// Permissions do not stop root, so the write is tried in a child that drops to nobody
// (uid/gid 65534) first; as another user the child keeps its ids. Exit codes: 0 passed,
// 1 no exception, 2 the message does not name the path, 3 could not drop root, 4 the folder
// is still writable.
TEST_F(AtomicFile, UnwritableDirectoryThrowsAndKeepsTheOldFile) {
  const std::string path = (dir / "table.json").string();
  write_text_atomic(path, "old\n");
  ::chmod(dir.c_str(), 0555);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    if (::geteuid() == 0 && (::setgroups(0, nullptr) != 0 || ::setgid(65534) != 0 || ::setuid(65534) != 0)) ::_exit(3);
    if (::access(dir.c_str(), W_OK) == 0) ::_exit(4);
    try {
      write_text_atomic(path, "new\n");
    } catch (const std::runtime_error& e) {
      ::_exit(contains(e.what(), path) ? 0 : 2);
    }
    ::_exit(1);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "1: no exception, 2: message without the path, 3: cannot drop root to "
                                       "uid/gid 65534, 4: the folder stayed writable";
  EXPECT_EQ(slurp(path), "old\n");
  EXPECT_EQ(listing(), std::vector<std::string>{"table.json"});
}

TEST_F(AtomicFile, MissingParentFolderThrowsNamingItAndCreatesNothing) {
  const fs::path parent = dir / "missing" / "deeper";
  try {
    write_text_atomic((parent / "table.json").string(), "x");
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(contains(e.what(), parent.string())) << e.what();
    EXPECT_TRUE(contains(e.what(), "does not exist")) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "missing"));
  EXPECT_TRUE(listing().empty());
}

}  // namespace
}  // namespace walker
