#pragma once
// A search space: named dimensions with bounds and a scale, mapped onto the unit
// cube [0,1]^d that optimisers and samplers work in. Also builds the row lists a
// sweep evaluates: cartesian grids and explicit rows.
//
// Rows keep the space's dimension order everywhere (vectors, not maps), so output
// files and evaluation order are deterministic.
#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace walker {

// One parameter set: ordered name -> value pairs (e.g. {"B_ankle", 0.4}).
struct ParamRow {
  std::vector<std::pair<std::string, double>> values;

  std::size_t size() const { return values.size(); }
  // Value of `name`; throws std::out_of_range naming it when absent.
  double at(std::string_view name) const;
  bool contains(std::string_view name) const;
  // {"name": value, ...}; insertion order kept, so it prints in dimension order.
  nlohmann::ordered_json to_json() const;

  // Exact comparison: same names, same order, bit-equal values.
  bool operator==(const ParamRow& other) const { return values == other.values; }
  bool operator!=(const ParamRow& other) const { return !(*this == other); }
};

// `a` followed by `b`; throws std::invalid_argument if a name appears in both
// (e.g. a gain set combined with a condition that sets the same parameter).
ParamRow concat(const ParamRow& a, const ParamRow& b);

enum class Scale { linear, log };

std::string to_string(Scale scale);            // "linear" | "log"
Scale scale_from_string(const std::string& s);  // throws std::invalid_argument

struct Dimension {
  std::string name;  // a parameter name, e.g. "B_ankle"
  double lower;      // inclusive
  double upper;      // inclusive, > lower
  // log: equal steps in the unit cube are equal *ratios* of the value. Use it for
  // gains that span decades; requires lower > 0.
  Scale scale = Scale::linear;
};

// Per-dimension grid axis: either explicit values, or `count` values evenly
// spaced in the dimension's scale from lower to upper (log: geometric spacing).
// count == 1 gives the midpoint in the unit cube (log: the geometric mean).
struct GridAxis {
  std::vector<double> values;
  std::size_t count = 0;

  static GridAxis of_values(std::vector<double> v) { return {std::move(v), 0}; }
  static GridAxis of_count(std::size_t n) { return {{}, n}; }
};

class ParameterSpace {
 public:
  ParameterSpace() = default;
  // Validates every dimension; throws std::invalid_argument with a message
  // naming the offending dimension.
  explicit ParameterSpace(std::vector<Dimension> dimensions);

  std::size_t size() const { return dims_.size(); }
  const std::vector<Dimension>& dimensions() const { return dims_; }
  // Throws std::out_of_range naming `name` when absent.
  const Dimension& dimension(std::string_view name) const;

  // Unit cube <-> values. from_unit clamps each coordinate to [0,1] (and the
  // result to [lower, upper], against rounding in exp/log), so any input gives an
  // in-bounds row; u = 0 and u = 1 give the bounds exactly. Non-finite u throws.
  ParamRow from_unit(const std::vector<double>& unit) const;
  std::vector<double> to_unit(const ParamRow& row) const;  // checks the row first

  // A row from values given in dimension order; checks them (see check_row).
  ParamRow make_row(const std::vector<double>& values) const;
  // Throws std::invalid_argument unless `row` has exactly this space's names in
  // this order and every value is finite and within [lower, upper].
  void check_row(const ParamRow& row) const;

  // Cartesian product of one axis per dimension (in dimension order). Order: the
  // last dimension varies fastest, like nested for-loops written in dimension
  // order. Explicit axis values must lie within the bounds.
  std::vector<ParamRow> grid(const std::vector<GridAxis>& axes) const;
  std::vector<ParamRow> grid_counts(const std::vector<std::size_t>& counts) const;

  // Explicit rows from a JSON array of objects {"name": value, ...}; each object
  // must give exactly this space's names (any key order). Errors name the row
  // index and the dimension.
  std::vector<ParamRow> rows_from_json(const nlohmann::json& rows) const;

  // {"dimensions": [{"name", "lower", "upper", "scale"}, ...]} and back.
  nlohmann::json to_json() const;
  static ParameterSpace from_json(const nlohmann::json& j);

 private:
  double value_at_unit(std::size_t i, double u) const;
  std::vector<Dimension> dims_;
};

}  // namespace walker
