#include "search/parameter_space.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace walker {
namespace {

ParameterSpace make_space() {
  return ParameterSpace({{"B_ankle", -2.0, 3.0, Scale::linear}, {"B_knee", 0.01, 100.0, Scale::log}});
}

// Expects `f` to throw std::invalid_argument whose message contains `needle`.
template <class F>
void expect_error_naming(F f, const std::string& needle) {
  try {
    f();
    FAIL() << "no exception; expected one naming '" << needle << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(ParameterSpace, UnitRoundTrip) {
  const ParameterSpace s = make_space();
  for (double u0 : {0.0, 0.13, 0.5, 0.77, 1.0})
    for (double u1 : {0.0, 0.21, 0.5, 0.99, 1.0}) {
      const ParamRow row = s.from_unit({u0, u1});
      const std::vector<double> back = s.to_unit(row);
      EXPECT_NEAR(back[0], u0, 1e-14);
      EXPECT_NEAR(back[1], u1, 1e-14);
    }
  const ParamRow r = s.make_row({0.7, 3.3});
  const ParamRow again = s.from_unit(s.to_unit(r));
  EXPECT_NEAR(again.at("B_ankle"), 0.7, 1e-14);
  EXPECT_NEAR(again.at("B_knee"), 3.3, 1e-13);
}

TEST(ParameterSpace, FacesAreExactBoundsAndOutsideIsClamped) {
  const ParameterSpace s = make_space();
  EXPECT_EQ(s.from_unit({0.0, 0.0}), s.make_row({-2.0, 0.01}));
  EXPECT_EQ(s.from_unit({1.0, 1.0}), s.make_row({3.0, 100.0}));
  EXPECT_EQ(s.from_unit({-0.5, 1.5}), s.make_row({-2.0, 100.0}));
  EXPECT_THROW(s.from_unit({std::nan(""), 0.5}), std::invalid_argument);
  EXPECT_THROW(s.from_unit({0.5}), std::invalid_argument);
}

TEST(ParameterSpace, LogScaleIsGeometric) {
  const ParameterSpace s = make_space();
  // Equal unit steps are equal ratios: 0.01, 0.1, 1, 10, 100.
  EXPECT_NEAR(s.from_unit({0.5, 0.5}).at("B_knee"), 1.0, 1e-14);
  EXPECT_NEAR(s.from_unit({0.5, 0.25}).at("B_knee"), 0.1, 1e-15);
  EXPECT_NEAR(s.from_unit({0.5, 0.75}).at("B_knee"), 10.0, 1e-13);
  EXPECT_NEAR(s.from_unit({0.5, 0.5}).at("B_ankle"), 0.5, 1e-15);  // linear: arithmetic midpoint
}

TEST(ParameterSpace, GridOrderLastDimensionFastest) {
  const ParameterSpace s = make_space();
  const std::vector<ParamRow> g = s.grid_counts({2, 3});
  ASSERT_EQ(g.size(), 6u);
  const double a[] = {-2, -2, -2, 3, 3, 3};
  const double k[] = {0.01, 1, 100, 0.01, 1, 100};
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(g[i].values[0].first, "B_ankle");
    EXPECT_EQ(g[i].values[1].first, "B_knee");
    EXPECT_EQ(g[i].at("B_ankle"), a[i]) << i;
    EXPECT_NEAR(g[i].at("B_knee"), k[i], 1e-13) << i;
  }
}

TEST(ParameterSpace, GridMixesValuesAndCounts) {
  const ParameterSpace s = make_space();
  const auto g = s.grid({GridAxis::of_values({0.5, -1.0, 2.0}), GridAxis::of_count(1)});
  ASSERT_EQ(g.size(), 3u);
  EXPECT_EQ(g[0].at("B_ankle"), 0.5);  // explicit values keep their given order
  EXPECT_EQ(g[1].at("B_ankle"), -1.0);
  EXPECT_EQ(g[2].at("B_ankle"), 2.0);
  for (const auto& r : g) EXPECT_NEAR(r.at("B_knee"), 1.0, 1e-14);  // count 1: geometric midpoint
}

TEST(ParameterSpace, ValidationErrorsNameTheDimension) {
  expect_error_naming([] { ParameterSpace({{"B_ankle", 1.0, 1.0, Scale::linear}}); }, "B_ankle");
  expect_error_naming([] { ParameterSpace({{"ok", 0, 1}, {"B_hip", 2.0, 1.0}}); }, "B_hip");
  expect_error_naming([] { ParameterSpace({{"B_knee", 0.0, 1.0, Scale::log}}); }, "B_knee");
  expect_error_naming([] { ParameterSpace({{"B_knee", -1.0, 1.0, Scale::log}}); }, "log scale");
  expect_error_naming([] { ParameterSpace({{"K", 0.0, INFINITY}}); }, "K");
  expect_error_naming([] { ParameterSpace({{"K", std::nan(""), 1.0}}); }, "finite");
  expect_error_naming([] { ParameterSpace({{"K", 0, 1}, {"K", 0, 2}}); }, "more than once");

  const ParameterSpace s = make_space();
  expect_error_naming([&] { s.make_row({5.0, 1.0}); }, "B_ankle");
  expect_error_naming([&] { s.make_row({0.0, 1000.0}); }, "B_knee");
  expect_error_naming([&] { s.grid({GridAxis::of_values({0.0}), GridAxis::of_values({0.001})}); }, "B_knee");
  expect_error_naming([&] { s.grid({GridAxis::of_count(0), GridAxis::of_count(2)}); }, "B_ankle");
  ParamRow swapped;
  swapped.values = {{"B_knee", 1.0}, {"B_ankle", 0.0}};
  expect_error_naming([&] { s.check_row(swapped); }, "B_ankle");
}

TEST(ParameterSpace, ExplicitRowsFromJson) {
  const ParameterSpace s = make_space();
  const auto rows =
      s.rows_from_json(nlohmann::json::parse(R"([{"B_knee": 2, "B_ankle": 0.5}, {"B_ankle": 1, "B_knee": 0.5}])"));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0], s.make_row({0.5, 2.0}));  // dimension order, whatever the key order
  EXPECT_EQ(rows[1], s.make_row({1.0, 0.5}));
  expect_error_naming([&] { s.rows_from_json(nlohmann::json::parse(R"([{"B_ankle": 0.5}])")); }, "B_knee");
  const auto extra = nlohmann::json::parse(R"([{"B_ankle": 0.5, "B_knee": 1, "B_hip": 1}])");
  expect_error_naming([&] { s.rows_from_json(extra); }, "B_hip");
}

TEST(ParameterSpace, JsonRoundTrip) {
  const ParameterSpace s = make_space();
  const ParameterSpace t = ParameterSpace::from_json(s.to_json());
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t.dimension("B_knee").scale, Scale::log);
  EXPECT_EQ(t.dimension("B_ankle").lower, -2.0);
  EXPECT_EQ(t.to_json(), s.to_json());
  expect_error_naming([] { ParameterSpace::from_json(nlohmann::json::parse(
                               R"({"dimensions": [{"name": "B_x", "lower": 0, "upper": 1, "scale": "cubic"}]})")); },
                      "B_x");
}

TEST(ParamRow, ConcatRefusesDuplicates) {
  ParamRow a, b, c;
  a.values = {{"B_ankle", 1.0}};
  b.values = {{"speed", 0.2}};
  c.values = {{"B_ankle", 2.0}};
  EXPECT_EQ(concat(a, b).values.size(), 2u);
  EXPECT_EQ(concat(a, b).at("speed"), 0.2);
  EXPECT_THROW(concat(a, c), std::invalid_argument);
  EXPECT_THROW(a.at("speed"), std::out_of_range);
}

}  // namespace
}  // namespace walker
