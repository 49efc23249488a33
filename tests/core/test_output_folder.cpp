// What may be at an output path (a regular file or nothing), read by lstat so that a link is seen
// as a link; and outputs that are one of the inputs, or each other, refused naming both.
#include "core/output_folder.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "core/atomic_file.hpp"
#include "tests/temp_dir_test.hpp"

namespace walker {
namespace {

namespace fs = std::filesystem;
using walker::testing::contains;
using walker::testing::slurp;

class OutputFolder : public walker::testing::TempDirTest {
 protected:
  std::string path(const std::string& name) const { return (dir / name).string(); }
  void write(const std::string& name, const std::string& text) { std::ofstream(path(name)) << text; }
  // The message of require_output_file for `name`, "" when it passes.
  std::string refusal(const std::string& name) const {
    try {
      require_output_file(path(name), "--out");
    } catch (const UsageError& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(OutputFolder, ARegularFileOrNothingIsAnOutputAndNothingElseIs) {
  write("file.txt", "x");
  ASSERT_EQ(::mkfifo(path("fifo").c_str(), 0644), 0);
  fs::create_symlink(path("file.txt"), path("link"));
  fs::create_symlink(path("nothing"), path("dangling"));
  fs::create_directory(path("folder"));
  EXPECT_EQ(refusal("absent.txt"), "");
  EXPECT_EQ(refusal("file.txt"), "");
  EXPECT_TRUE(contains(refusal("fifo"), "is a FIFO")) << refusal("fifo");
  EXPECT_TRUE(contains(refusal("link"), "is a symbolic link")) << refusal("link");
  EXPECT_TRUE(contains(refusal("dangling"), "is a symbolic link")) << refusal("dangling");
  EXPECT_TRUE(contains(refusal("folder"), "is a folder")) << refusal("folder");
  EXPECT_TRUE(contains(refusal("missing/x.txt"), "does not exist")) << refusal("missing/x.txt");
}

// The atomic write keeps the same rule at the moment it renames: a link stays a link.
TEST_F(OutputFolder, TheAtomicWriteReplacesNothingButARegularFile) {
  write("target.txt", "keep");
  fs::create_symlink(path("target.txt"), path("link"));
  ASSERT_EQ(::mkfifo(path("fifo").c_str(), 0644), 0);
  EXPECT_THROW(write_text_atomic(path("link"), "new"), UsageError);
  EXPECT_THROW(write_text_atomic(path("fifo"), "new"), UsageError);
  EXPECT_TRUE(fs::is_symlink(path("link")));
  EXPECT_EQ(slurp(path("target.txt")), "keep");
  EXPECT_EQ(fs::status(path("fifo")).type(), fs::file_type::fifo);
  EXPECT_EQ(listing(), (std::vector<std::string>{"fifo", "link", "target.txt"}));  // no temporary left
  write_text_atomic(path("target.txt"), "new");
  EXPECT_EQ(slurp(path("target.txt")), "new");
}

TEST_F(OutputFolder, AnOutputThatIsAnInputOrAnotherOutputIsRefusedNamingBoth) {
  write("rec.json", "{}");
  try {
    require_distinct_paths({{"--out", path("rec.json")}}, {{"the recording", path("./rec.json")}});
    ADD_FAILURE() << "accepted";
  } catch (const UsageError& e) {
    EXPECT_TRUE(contains(e.what(), "--out")) << e.what();
    EXPECT_TRUE(contains(e.what(), "is also the recording")) << e.what();
  }
  // Not there yet: the same path written twice.
  try {
    require_distinct_paths({{"--record", path("x.html")}, {"--view", path("sub/../x.html")}}, {});
    ADD_FAILURE() << "accepted";
  } catch (const UsageError& e) {
    EXPECT_TRUE(contains(e.what(), "--record and --view name the same file")) << e.what();
  }
  // A hard link is the same file too.
  ASSERT_EQ(::link(path("rec.json").c_str(), path("hard.json").c_str()), 0);
  EXPECT_THROW(require_distinct_paths({{"--out", path("hard.json")}}, {{"--config", path("rec.json")}}), UsageError);
  EXPECT_NO_THROW(require_distinct_paths({{"--record", path("a.csv")}, {"--view", ""}}, {{"--config", path("rec.json")}}));
}

TEST_F(OutputFolder, SubfoldersAreFoldersOrAbsent) {
  EXPECT_NO_THROW(require_out_subfolder(path("figures"), "--out"));
  write("figures", "x");
  EXPECT_THROW(require_out_subfolder(path("figures"), "--out"), UsageError);
  EXPECT_NO_THROW(require_out_subfolder(path("missing/figures"), "--out"));  // made later, empty
  fs::create_symlink(path("nothing"), path("out"));
  EXPECT_THROW(require_out_folder(path("out"), "--out"), UsageError);
}

}  // namespace
}  // namespace walker
