#include "search/result_table.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cfloat>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>

#include "tests/temp_dir_test.hpp"

#include "core/build_info.hpp"

namespace walker {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using nlohmann::ordered_json;

std::uint64_t bits(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

using walker::testing::contains;
using walker::testing::slurp;
using TableFiles = walker::testing::TempDirTest;

TEST_F(TableFiles, DoublesRoundTripBitExactThroughAFile) {
  const std::vector<double> values = {0.1,     1.0 / 3.0,  2.0 / 3.0, 1e-310,   5e-324, DBL_MIN, DBL_MAX, -DBL_MAX,
                                      0.1 + 0.2, 1e21,     1e22,      123456789.123456789, -0.0, 0.0, 9007199254740993.0,
                                      std::nextafter(1.0, 2.0), 3.141592653589793, -1.5e-7};
  ordered_json doc;
  for (double v : values) doc["values"].push_back(v);
  const std::string path = (dir / "values.json").string();
  write_json_atomic(path, doc);
  const ordered_json back = read_json_file(path);
  ASSERT_EQ(back["values"].size(), values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    ASSERT_TRUE(back["values"][i].is_number_float()) << i;
    EXPECT_EQ(bits(back["values"][i].get<double>()), bits(values[i])) << "value " << values[i];
  }
  // Shortest form, not 17 digits: tables stay readable.
  EXPECT_EQ(ordered_json(0.1).dump(), "0.1");
  EXPECT_EQ(ordered_json(1e-310).dump(), "1e-310");
}

TEST(NonFinite, NanBecomesNullWithAStatusBesideIt) {
  ordered_json row;
  put_number(row, "walk_time_s", std::nan(""));
  put_number(row, "distance_m", 1.25);
  put_number(row, "energy_J", INFINITY);
  put_number(row, "slip_m", -INFINITY);
  EXPECT_EQ(row.dump(),
            R"({"walk_time_s":null,"walk_time_s_status":"nan","distance_m":1.25,)"
            R"("energy_J":null,"energy_J_status":"inf","slip_m":null,"slip_m_status":"-inf"})");
  EXPECT_TRUE(std::isnan(get_number(row, "walk_time_s")));
  EXPECT_EQ(get_number(row, "distance_m"), 1.25);
  EXPECT_EQ(get_number(row, "energy_J"), INFINITY);
  EXPECT_EQ(get_number(row, "slip_m"), -INFINITY);
  EXPECT_THROW(get_number(ordered_json{{"x", nullptr}}, "x"), std::runtime_error);
  EXPECT_THROW(get_number(row, "missing"), std::runtime_error);

  EXPECT_TRUE(number_or_null(NAN).is_null());
  EXPECT_EQ(number_or_null(2.5), 2.5);
  EXPECT_EQ(nonfinite_status(1.0), nullptr);

  json sorted;  // the same for nlohmann::json rows (e.g. Evaluation::detail)
  put_number(sorted, "t", NAN);
  EXPECT_EQ(sorted.dump(), R"({"t":null,"t_status":"nan"})");
}

TEST_F(TableFiles, RawNanIsRefusedNamingItsPath) {
  ordered_json doc;
  doc["rows"] = ordered_json::array({ordered_json{{"score", 1.0}}, ordered_json{{"score", NAN}}});
  const std::string path = (dir / "t.json").string();
  try {
    write_json_atomic(path, doc);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(contains(e.what(), "rows[1].score")) << e.what();
  }
  EXPECT_FALSE(fs::exists(path));
}

TEST(ConfigHash, IsFnv1a64OfTheSortedCompactDump) {
  // Published FNV-1a 64 test vectors.
  EXPECT_EQ(fnv1a_64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv1a_64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv1a_64("foobar"), 0x85944171f73967e8ULL);

  const json a = json::parse(R"({"b": 1.0, "a": {"y": [1, 2], "x": "s"}})");
  const json b = json::parse("{\n  \"a\": {\"x\": \"s\", \"y\": [1, 2]},\n  \"b\": 1.00\n}");
  const json c = json::parse(R"({"b": 1.5, "a": {"y": [1, 2], "x": "s"}})");
  EXPECT_EQ(config_hash(a), config_hash(b));
  EXPECT_NE(config_hash(a), config_hash(c));
  EXPECT_TRUE(std::regex_match(config_hash(a), std::regex("[0-9a-f]{16}"))) << config_hash(a);
  char expected[17];
  std::snprintf(expected, sizeof expected, "%016llx", static_cast<unsigned long long>(fnv1a_64(a.dump())));
  EXPECT_EQ(config_hash(a), expected);
}

TEST_F(TableFiles, ContextComesFirstAndHasEveryField) {
  const json config = json::parse(R"({"sweep": {"slope_deg": [0, 1, 2]}})");
  const json physics = json{{"dt_s", 0.002}, {"stepper", "world_step"}};
  const RunContext ctx = make_run_context(config, physics, 42, 8);
  ordered_json table = new_result_table(ctx);
  table["rows"] = ordered_json::array();
  table["aaa_sorts_first"] = 1;  // would come before "context" in a sorted json
  const std::string path = (dir / "table.json").string();
  write_result_table(path, table);

  EXPECT_EQ(slurp(path).rfind("{\n  \"context\": {\n    \"program\": \"walker\",", 0), 0u) << slurp(path);
  const ordered_json back = read_json_file(path);
  EXPECT_EQ(back.begin().key(), "context");
  const ordered_json& c = back["context"];
  const std::vector<std::string> keys = {"program",  "version", "git_commit", "build_type", "compiler",
                                         "date_utc", "threads", "physics",    "seed",       "config_hash"};
  std::vector<std::string> got;
  for (const auto& [k, v] : c.items()) got.push_back(k);
  EXPECT_EQ(got, keys);
  EXPECT_EQ(c["version"], build_info::version);
  EXPECT_EQ(c["git_commit"], build_info::git_commit);
  EXPECT_EQ(c["build_type"], build_info::build_type);
  EXPECT_EQ(c["compiler"], build_info::compiler);
  EXPECT_TRUE(std::regex_match(c["date_utc"].get<std::string>(),
                               std::regex(R"(20\d\d-\d\d-\d\dT\d\d:\d\d:\d\dZ)")))
      << c["date_utc"];
  EXPECT_EQ(c["threads"], 8);
  EXPECT_EQ(c["physics"]["dt_s"], 0.002);
  EXPECT_EQ(c["seed"], 42);
  EXPECT_EQ(c["config_hash"], config_hash(config));

  ordered_json no_context;
  no_context["rows"] = ordered_json::array();
  no_context["context"] = make_context(ctx);
  EXPECT_THROW(write_result_table(path, no_context), std::invalid_argument);
}

TEST_F(TableFiles, ParentThatIsAFileThrowsNamingThePath) {
  write_text_atomic((dir / "plain").string(), "x");
  const std::string path = (dir / "plain" / "table.json").string();
  try {
    write_json_atomic(path, ordered_json{{"a", 1}});
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(contains(e.what(), "cannot write " + path)) << e.what();
  }
}

TEST_F(TableFiles, ReadingMissingOrBrokenFileNamesThePath) {
  const std::string missing = (dir / "none.json").string();
  try {
    read_json_file(missing);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(contains(e.what(), missing)) << e.what();
  }
  const std::string broken = (dir / "broken.json").string();
  write_text_atomic(broken, "{\"a\": [1, 2");
  try {
    read_json_file(broken);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(contains(e.what(), broken)) << e.what();
  }
}

}  // namespace
}  // namespace walker
