// An MPI worker rank writes no file: the writers ask this_process_writes() first.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "core/output_rank.hpp"
#include "core/atomic_file.hpp"
#include "core/svg_plot.hpp"

using namespace walker;

TEST(OutputRank, WritersSkipWhenThisProcessDoesNotWrite) {
  EXPECT_TRUE(this_process_writes());
  const auto path = std::filesystem::temp_directory_path() / ("walker_output_rank_test_" + std::to_string(::getpid()) + ".txt");
  std::filesystem::remove(path);
  set_this_process_writes(false);
  write_text_atomic(path.string(), "x");
  EXPECT_FALSE(std::filesystem::exists(path));
  set_this_process_writes(true);
  write_text_atomic(path.string(), "x");
  EXPECT_TRUE(std::filesystem::exists(path));
  std::filesystem::remove(path);
}
