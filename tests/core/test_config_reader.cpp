#include "core/config_reader.hpp"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace walker {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Runs `f`, expects a ConfigError, and returns it for inspection.
template <typename F>
ConfigError config_error(F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "expected a ConfigError";
  return ConfigError("", "", "none thrown");
}

bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

class ConfigFiles : public ::testing::Test {
 protected:
  fs::path dir = fs::temp_directory_path() / ("walker_test_config_" + std::to_string(::getpid()));
  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }
  std::string write(const std::string& name, const std::string& text) {
    const std::string path = (dir / name).string();
    std::ofstream(path) << text;
    return path;
  }
};

const ParamSpec kDurationSpec{"duration_ms", "ms", 120.0, 0.0, 1000.0, "reflex duration"};
const ParamSpec kGainSpec{"gain", "1", 1.0, 0.0, 10.0, "reflex gain"};

TEST_F(ConfigFiles, UnknownNestedKeyIsRejectedWithItsFullPath) {
  const std::string path =
      write("run.json", R"({"reflexes": {"knee": {"gain": 2.0, "duration_ms": 100}}, "slope_deg": 1})");
  ConfigReader cfg = ConfigReader::from_file(path);
  cfg.number("slope_deg", 0.0, -10.0, 10.0);
  ConfigReader knee = cfg.child("reflexes").child("knee");
  EXPECT_EQ(knee.number(kGainSpec), 2.0);
  // The root's finish() sees into children even if nobody calls knee.finish().
  const ConfigError e = config_error([&] { cfg.finish(); });
  EXPECT_EQ(e.file(), path);
  EXPECT_EQ(e.json_path(), "reflexes.knee.duration_ms");
  EXPECT_TRUE(contains(e.what(), path + ": reflexes.knee.duration_ms: unknown key")) << e.what();
  EXPECT_TRUE(contains(e.what(), "expected one of: gain")) << e.what();
  EXPECT_EQ(config_error([&] { knee.finish(); }).json_path(), "reflexes.knee.duration_ms");
}

TEST(ConfigReader, UnknownTopLevelKeyAndKeysInObjectArrays) {
  ConfigReader top(json{{"seed", 1}, {"sede", 2}}, "mem");
  top.integer("seed", 0, 0, 100);
  EXPECT_EQ(config_error([&] { top.finish(); }).json_path(), "sede");

  ConfigReader cfg(json::parse(R"({"trials": [{"slope_deg": 1}, {"slope_deg": 2, "slop_deg": 3}]})"), "mem");
  for (ConfigReader trial : cfg.children("trials")) trial.number("slope_deg", 0.0, -10.0, 10.0);
  EXPECT_EQ(config_error([&] { cfg.finish(); }).json_path(), "trials[1].slop_deg");
}

TEST(ConfigReader, FinishPassesWhenEverythingWasRead) {
  ConfigReader cfg(json::parse(R"({"a": 1, "b": {"c": true, "d": [1, 2]}, "e": [{"f": "x"}], "g": 2})"), "mem");
  cfg.number("a", 0.0, 0.0, 10.0);
  ConfigReader b = cfg.child("b");
  b.boolean("c", false);
  b.numbers("d", {}, 0.0, 10.0);
  for (ConfigReader e : cfg.children("e")) e.string("f", "");
  cfg.integer("g", 0, 0, 10);
  EXPECT_NO_THROW(cfg.finish());
  EXPECT_NO_THROW(b.finish());
}

TEST(ConfigReader, DefaultsFilledWhenAbsent) {
  ConfigReader cfg(json::object(), "mem");
  EXPECT_EQ(cfg.number(kDurationSpec), 120.0);
  EXPECT_EQ(cfg.number("x", 0.5, 0.0, 1.0), 0.5);
  EXPECT_EQ(cfg.integer("n", 7, 0, 10), 7);
  EXPECT_TRUE(cfg.boolean("flag", true));
  EXPECT_EQ(cfg.string("mode", "walk", {"walk", "stand"}), "walk");
  EXPECT_EQ(cfg.numbers("v", {1.0, 2.0}, 0.0, 5.0), (std::vector<double>{1.0, 2.0}));
  // An absent section reads as empty, so its defaults apply too.
  EXPECT_EQ(cfg.child("reflexes").child("knee").number(kGainSpec), 1.0);
  EXPECT_TRUE(cfg.children("trials").empty());
  EXPECT_NO_THROW(cfg.finish());
}

TEST(ConfigReader, PresentValuesAreReturned) {
  ConfigReader cfg(json::parse(R"({"x": 0.25, "n": 3.0, "flag": false, "mode": "stand", "v": [4, 5.5]})"), "mem");
  EXPECT_EQ(cfg.number("x", 0.5, 0.0, 1.0), 0.25);
  EXPECT_EQ(cfg.integer("n", 7, 0, 10), 3);
  EXPECT_FALSE(cfg.boolean("flag", true));
  EXPECT_EQ(cfg.string("mode", "walk", {"walk", "stand"}), "stand");
  EXPECT_EQ(cfg.numbers("v", {}, 0.0, 10.0), (std::vector<double>{4.0, 5.5}));
}

TEST(ConfigReader, WrongTypesAreRejected) {
  ConfigReader cfg(
      json::parse(R"({"r": {"x": "1.5", "b": 1, "s": 2, "o": 3, "v": [1, "2"], "n": null, "i": 2.5, "t": [1]}})"),
      "cfg.json");
  ConfigReader r = cfg.child("r");
  ConfigError e = config_error([&] { r.number("x", 0.0, 0.0, 10.0); });
  EXPECT_EQ(e.json_path(), "r.x");
  EXPECT_TRUE(contains(e.what(), "expected a number, got string \"1.5\"")) << e.what();
  EXPECT_EQ(config_error([&] { r.boolean("b", false); }).json_path(), "r.b");
  EXPECT_EQ(config_error([&] { r.string("s", ""); }).json_path(), "r.s");
  EXPECT_EQ(config_error([&] { r.child("o"); }).json_path(), "r.o");
  EXPECT_EQ(config_error([&] { r.numbers("v", {}, 0.0, 10.0); }).json_path(), "r.v[1]");
  EXPECT_EQ(config_error([&] { r.number("n", 0.0, 0.0, 10.0); }).json_path(), "r.n");
  EXPECT_TRUE(contains(config_error([&] { r.integer("i", 0, 0, 10); }).what(), "whole number"));
  EXPECT_EQ(config_error([&] { r.children("t"); }).json_path(), "r.t[0]");
  EXPECT_EQ(config_error([] { ConfigReader(json::array(), "top.json"); }).file(), "top.json");
}

TEST(ConfigReader, NanStringIsAWrongType) {
  ConfigReader cfg(json::parse(R"({"gain": "nan", "duration_ms": "NaN"})"), "mem");
  EXPECT_TRUE(contains(config_error([&] { cfg.number(kGainSpec); }).what(), "expected a number"));
  EXPECT_TRUE(contains(config_error([&] { cfg.number(kDurationSpec); }).what(), "expected a number"));
}

TEST(ConfigReader, NonFiniteNumberBuiltInCodeIsRejected) {
  ConfigReader cfg(json{{"a", NAN}, {"b", -INFINITY}}, "mem");
  EXPECT_TRUE(contains(config_error([&] { cfg.number("a", 0.0, -1e9, 1e9); }).what(), "non-finite"));
  EXPECT_TRUE(contains(config_error([&] { cfg.number("b", 0.0, -INFINITY, INFINITY); }).what(), "non-finite"));
}

TEST_F(ConfigFiles, OverflowingNumberIsRejectedAsNonFiniteWithItsPath) {
  const std::string path = write("big.json", "{\n  \"physics\": {\"gravity_mps2\": 1e999}\n}\n");
  const ConfigError e = config_error([&] { load_json_file(path); });
  EXPECT_EQ(e.file(), path);
  EXPECT_EQ(e.json_path(), "physics.gravity_mps2");
  EXPECT_TRUE(contains(e.what(), "non-finite")) << e.what();
  EXPECT_TRUE(contains(e.what(), "non-finite number 1e999 at line 2, column 31")) << e.what();
  EXPECT_EQ(config_error([] { parse_json_text("[1, -1e400]", "arr"); }).json_path(), "[1]");
}

TEST(ConfigReader, OutOfRangeIsRejectedWithBoundsAndUnit) {
  ConfigReader cfg(json::parse(R"({"reflexes": {"knee": {"duration_ms": 5000, "gain": -0.5}}, "n": 11})"), "r.json");
  ConfigReader knee = cfg.child("reflexes").child("knee");
  const ConfigError e = config_error([&] { knee.number(kDurationSpec); });
  EXPECT_EQ(e.json_path(), "reflexes.knee.duration_ms");
  EXPECT_TRUE(contains(e.what(), "value 5000 is out of range [0, 1000] ms")) << e.what();
  EXPECT_EQ(config_error([&] { knee.number(kGainSpec); }).json_path(), "reflexes.knee.gain");
  EXPECT_EQ(config_error([&] { cfg.integer("n", 0, 0, 10); }).json_path(), "n");
  // Bounds are inclusive.
  ConfigReader edge(json{{"lo", 0.0}, {"hi", 1000.0}}, "mem");
  EXPECT_EQ(edge.number("lo", 5.0, 0.0, 1000.0), 0.0);
  EXPECT_EQ(edge.number("hi", 5.0, 0.0, 1000.0), 1000.0);
}

TEST(ConfigReader, StringOutsideAllowedListIsRejected) {
  ConfigReader cfg(json{{"mode", "run"}}, "mem");
  const ConfigError e = config_error([&] { cfg.string("mode", "walk", {"walk", "stand"}); });
  EXPECT_TRUE(contains(e.what(), "mode: \"run\" is not one of: walk, stand")) << e.what();
}

TEST(ConfigReader, RequireAndFail) {
  ConfigReader cfg(json{{"a", 1}}, "mem");
  EXPECT_NO_THROW(cfg.require("a"));
  EXPECT_TRUE(contains(config_error([&] { cfg.child("s").require("b"); }).what(), "mem: s.b: missing required key"));
  EXPECT_EQ(config_error([&] { cfg.child("s").fail("lo", "must be below hi"); }).json_path(), "s.lo");
}

TEST_F(ConfigFiles, MissingFileNamesThePath) {
  const std::string path = (dir / "no_such.json").string();
  const ConfigError e = config_error([&] { ConfigReader::from_file(path); });
  EXPECT_EQ(e.file(), path);
  EXPECT_TRUE(contains(e.what(), path + ": no such file")) << e.what();
  EXPECT_TRUE(contains(config_error([&] { load_json_file(dir.string()); }).what(), "is a directory"));
}

TEST_F(ConfigFiles, ParseErrorNamesFileLineAndColumn) {
  const std::string path = write("bad.json", "{\n  \"a\": 1,\n  \"b\": ]\n}\n");
  const ConfigError e = config_error([&] { load_json_file(path); });
  EXPECT_EQ(e.file(), path);
  EXPECT_EQ(e.json_path(), "b");
  EXPECT_TRUE(contains(e.what(), "line 3, column 8")) << e.what();
  EXPECT_TRUE(contains(config_error([] { parse_json_text("", "empty.json"); }).what(), "empty.json: ")) << "empty";
}

TEST(ConfigReader, DuplicateKeyIsRejected) {
  // nlohmann alone would silently keep the last value.
  const ConfigError e = config_error([] { parse_json_text(R"({"a": {"x": 1, "x": 2}})", "dup.json"); });
  EXPECT_EQ(e.json_path(), "a.x");
  EXPECT_TRUE(contains(e.what(), "duplicate key"));
}

TEST(ConfigReader, ParsedDocumentMatchesNlohmann) {
  const std::string text = R"({"a": [1, -2, 3.5, {"b": null, "c": [true, false, "s"]}], "d": {}, "e": []})";
  EXPECT_EQ(parse_json_text(text, "mem"), json::parse(text));
}

// Issue 23: 100 000 levels of [ crashed sweep, run --config, optimize --config and the record
// reader (a recursive dump while printing the value). The limit is stated, and holds in both parsers.
TEST(ConfigReader, NestingDeeperThanTheLimitIsRefusedNamingTheFile) {
  const auto nested = [](int levels) { return std::string(levels, '[') + "1" + std::string(levels, ']'); };
  EXPECT_NO_THROW(parse_json_text(nested(kMaxJsonDepth), "ok.json"));
  const ConfigError e = config_error([&] { parse_json_text("{\"a\": " + nested(100000) + "}", "deep.json"); });
  EXPECT_EQ(e.file(), "deep.json");
  EXPECT_TRUE(contains(e.what(), "nested deeper than 64 levels")) << e.what();
  EXPECT_EQ(nlohmann::ordered_json::parse(nested(kMaxJsonDepth), json_depth_limit("ok.json")).size(), 1u);
  try {
    const auto doc = nlohmann::ordered_json::parse(nested(100000), json_depth_limit("deep.json"));
    ADD_FAILURE() << "accepted, " << doc.size();
  } catch (const std::runtime_error& ex) {
    EXPECT_TRUE(contains(ex.what(), "deep.json: nested deeper than 64 levels")) << ex.what();
  }
}

// A message quotes a value in a few dozen characters whatever its size or depth.
TEST(ConfigReader, DescribedValuesAreShortWhateverTheValue) {
  json big = json::array();
  for (int i = 0; i < 100000; ++i) big.push_back(i);
  EXPECT_EQ(describe_json_value(big), "array of 100000 values");
  EXPECT_EQ(describe_json_value(json::parse(std::string(60, '[') + std::string(60, ']'))), "array of 1 value");
  EXPECT_EQ(describe_json_value(json{{"a", 1}, {"b", 2}}), "object of 2 keys");
  EXPECT_EQ(describe_json_value(json("1.5")), "string \"1.5\"");
  EXPECT_LE(describe_json_value(json(std::string(100000, 'x'))).size(), 50u);
  EXPECT_EQ(json_excerpt(json(-1)), "-1");
  const ConfigError e = config_error([&] {
    ConfigReader r(json{{"x", big}}, "mem");
    r.number("x", 0, 0, 1);
  });
  EXPECT_LT(std::string(e.what()).size(), 100u) << e.what();
}

TEST(ReadParamSet, FillsDefaultsAndRejectsNonSpecKeys) {
  const ParamSpecList specs{kDurationSpec, kGainSpec};
  ConfigReader cfg(json::parse(R"({"knee": {"gain": 3}, "ankle": {"gain": 2, "duraton_ms": 10}})"), "mem");
  const ParamValues knee = read_param_set(cfg.child("knee"), specs);
  EXPECT_EQ(knee.at("gain"), 3.0);
  EXPECT_EQ(knee.at("duration_ms"), 120.0);
  EXPECT_EQ(knee.size(), 2u);
  const ConfigError e = config_error([&] { read_param_set(cfg.child("ankle"), specs); });
  EXPECT_EQ(e.json_path(), "ankle.duraton_ms");
  EXPECT_TRUE(contains(e.what(), "expected one of: duration_ms, gain")) << e.what();
}

// format_param_help lives in core/param_spec.cpp; tested here beside the reader
// that enforces the same specs.
TEST(ParamHelp, ColumnsAreAligned) {
  const ParamSpecList specs{{"B_ankle", "rad/N", 0.002, 0.0, 0.1, "ankle gain"},
                            {"slope_deg", "deg", 0.1, -INFINITY, INFINITY, "ground slope"}};
  const std::string help = format_param_help(specs);
  EXPECT_EQ(help,
            "  B_ankle    [rad/N]  0.002  [0, 0.1]     ankle gain\n"
            "  slope_deg  [deg]    0.1    [-inf, inf]  ground slope\n");
  EXPECT_EQ(format_param_help({}), "");
}

}  // namespace
}  // namespace walker
