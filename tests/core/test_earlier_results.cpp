// A finished --out is refused unless --force; a quick run over a full result says so.
#include "core/earlier_results.hpp"

#include <gtest/gtest.h>

#include "core/usage_error.hpp"
#include "tests/temp_dir_test.hpp"

namespace walker {
namespace {

using walker::testing::contains;

class EarlierResults : public walker::testing::TempDirTest {
 protected:
  std::string path(const std::string& name) const { return (dir / name).string(); }
  void write(const std::string& name, const std::string& text) { std::ofstream(path(name)) << text; }
  std::string refusal(const std::vector<std::string>& names, bool force, bool quick) const {
    std::vector<std::string> paths;
    for (const auto& n : names) paths.push_back(path(n));
    try {
      require_no_earlier_results(paths, force, quick, "--out");
    } catch (const UsageError& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(EarlierResults, TheQuickMarkerIsReadWhereTheResultsPutIt) {
  write("table.json", R"({"context": {}, "quick": true})");
  write("full.json", R"({"context": {}, "quick": false})");
  write("records.json", R"({"context": {}, "settings": {"quick": false}})");
  write("REPORT.md", "# x");
  EXPECT_EQ(result_quick_marker(path("table.json")), 1);
  EXPECT_EQ(result_quick_marker(path("full.json")), 0);
  EXPECT_EQ(result_quick_marker(path("records.json")), 0);
  EXPECT_EQ(result_quick_marker(path("REPORT.md")), -1);
  EXPECT_EQ(result_quick_marker(path("absent.json")), -1);
}

TEST_F(EarlierResults, AnyEarlierResultNeedsForceAndAQuickOverAFullOneSaysSo) {
  write("full.json", R"({"context": {}, "quick": false})");
  write("quick.json", R"({"context": {}, "quick": true})");
  EXPECT_EQ(refusal({"absent.json"}, false, false), "");
  EXPECT_TRUE(contains(refusal({"absent.json", "quick.json"}, false, false), "quick.json' holds the result of an earlier run"));
  EXPECT_TRUE(contains(refusal({"full.json"}, false, true), "full.json' holds a full run's result"));
  EXPECT_TRUE(contains(refusal({"quick.json"}, false, true), "holds the result of an earlier run"));
  EXPECT_EQ(refusal({"full.json", "quick.json"}, true, true), "");
}

}  // namespace
}  // namespace walker
