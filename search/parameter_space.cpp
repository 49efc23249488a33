#include "search/parameter_space.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "core/number_format.hpp"

namespace walker {
namespace {

// A typo in a count (e.g. 1000 instead of 10 on five axes) should fail loudly
// rather than allocate for hours.
constexpr std::size_t kMaxGridRows = 10'000'000;

std::invalid_argument dim_error(const std::string& name, const std::string& what) {
  return std::invalid_argument("dimension '" + name + "': " + what);
}

void check_in_bounds(const Dimension& d, double v, const std::string& where) {
  if (!std::isfinite(v)) throw dim_error(d.name, where + "value " + shortest_text(v) + " is not finite");
  if (v < d.lower || v > d.upper)
    throw dim_error(d.name, where + "value " + shortest_text(v) + " is outside [" + shortest_text(d.lower) + ", " +
                                shortest_text(d.upper) + "]");
}

}  // namespace

double ParamRow::at(std::string_view name) const {
  for (const auto& [n, v] : values)
    if (n == name) return v;
  throw std::out_of_range("parameter '" + std::string(name) + "' is not in the row");
}

bool ParamRow::contains(std::string_view name) const {
  for (const auto& nv : values)
    if (nv.first == name) return true;
  return false;
}

nlohmann::ordered_json ParamRow::to_json() const {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& [n, v] : values) j[n] = v;
  return j;
}

ParamRow concat(const ParamRow& a, const ParamRow& b) {
  ParamRow out = a;
  for (const auto& nv : b.values) {
    if (a.contains(nv.first))
      throw std::invalid_argument("parameter '" + nv.first + "' is set twice");
    out.values.push_back(nv);
  }
  return out;
}

std::string to_string(Scale scale) { return scale == Scale::log ? "log" : "linear"; }

Scale scale_from_string(const std::string& s) {
  if (s == "linear") return Scale::linear;
  if (s == "log") return Scale::log;
  throw std::invalid_argument("unknown scale '" + s + "' (expected \"linear\" or \"log\")");
}

ParameterSpace::ParameterSpace(std::vector<Dimension> dimensions) : dims_(std::move(dimensions)) {
  std::set<std::string> seen;
  for (std::size_t i = 0; i < dims_.size(); ++i) {
    const Dimension& d = dims_[i];
    if (d.name.empty()) throw std::invalid_argument("dimension #" + std::to_string(i) + " has no name");
    if (!seen.insert(d.name).second) throw dim_error(d.name, "appears more than once");
    if (!std::isfinite(d.lower) || !std::isfinite(d.upper))
      throw dim_error(d.name, "bounds must be finite (got [" + shortest_text(d.lower) + ", " + shortest_text(d.upper) + "])");
    if (!(d.lower < d.upper))
      throw dim_error(d.name, "lower (" + shortest_text(d.lower) + ") must be < upper (" + shortest_text(d.upper) + ")");
    if (d.scale == Scale::log && !(d.lower > 0))
      throw dim_error(d.name, "log scale needs lower > 0 (got " + shortest_text(d.lower) + ")");
  }
}

const Dimension& ParameterSpace::dimension(std::string_view name) const {
  for (const auto& d : dims_)
    if (d.name == name) return d;
  throw std::out_of_range("dimension '" + std::string(name) + "' is not in the space");
}

double ParameterSpace::value_at_unit(std::size_t i, double u) const {
  const Dimension& d = dims_[i];
  if (!std::isfinite(u)) throw dim_error(d.name, "unit coordinate " + shortest_text(u) + " is not finite");
  u = std::clamp(u, 0.0, 1.0);
  // Exact bounds at the cube's faces, whatever the rounding in between.
  if (u == 0.0) return d.lower;
  if (u == 1.0) return d.upper;
  double v;
  if (d.scale == Scale::log) {
    const double lo = std::log(d.lower), hi = std::log(d.upper);
    v = std::exp(lo + u * (hi - lo));
  } else {
    v = d.lower + u * (d.upper - d.lower);
  }
  return std::clamp(v, d.lower, d.upper);
}

ParamRow ParameterSpace::from_unit(const std::vector<double>& unit) const {
  if (unit.size() != dims_.size())
    throw std::invalid_argument("unit point has " + std::to_string(unit.size()) +
                                " coordinates, space has " + std::to_string(dims_.size()));
  ParamRow row;
  row.values.reserve(dims_.size());
  for (std::size_t i = 0; i < dims_.size(); ++i) row.values.emplace_back(dims_[i].name, value_at_unit(i, unit[i]));
  return row;
}

std::vector<double> ParameterSpace::to_unit(const ParamRow& row) const {
  check_row(row);
  std::vector<double> u(dims_.size());
  for (std::size_t i = 0; i < dims_.size(); ++i) {
    const Dimension& d = dims_[i];
    const double v = row.values[i].second;
    if (d.scale == Scale::log)
      u[i] = (std::log(v) - std::log(d.lower)) / (std::log(d.upper) - std::log(d.lower));
    else
      u[i] = (v - d.lower) / (d.upper - d.lower);
    u[i] = std::clamp(u[i], 0.0, 1.0);
  }
  return u;
}

ParamRow ParameterSpace::make_row(const std::vector<double>& values) const {
  if (values.size() != dims_.size())
    throw std::invalid_argument("row has " + std::to_string(values.size()) + " values, space has " +
                                std::to_string(dims_.size()) + " dimensions");
  ParamRow row;
  for (std::size_t i = 0; i < dims_.size(); ++i) row.values.emplace_back(dims_[i].name, values[i]);
  check_row(row);
  return row;
}

void ParameterSpace::check_row(const ParamRow& row) const {
  for (std::size_t i = 0; i < dims_.size(); ++i) {
    if (i >= row.values.size() || row.values[i].first != dims_[i].name)
      throw dim_error(dims_[i].name, "missing from the row or out of order (expected at position " +
                                         std::to_string(i) + ")");
    check_in_bounds(dims_[i], row.values[i].second, "");
  }
  if (row.values.size() != dims_.size())
    throw std::invalid_argument("row has extra parameter '" + row.values[dims_.size()].first + "'");
}

std::vector<ParamRow> ParameterSpace::grid(const std::vector<GridAxis>& axes) const {
  if (axes.size() != dims_.size())
    throw std::invalid_argument("grid has " + std::to_string(axes.size()) + " axes, space has " +
                                std::to_string(dims_.size()) + " dimensions");
  // Resolve every axis to its list of values first.
  std::vector<std::vector<double>> values(dims_.size());
  std::size_t total = 1;
  for (std::size_t i = 0; i < dims_.size(); ++i) {
    const Dimension& d = dims_[i];
    const GridAxis& a = axes[i];
    if (!a.values.empty() && a.count != 0)
      throw dim_error(d.name, "grid axis gives both values and a count");
    if (!a.values.empty()) {
      for (double v : a.values) check_in_bounds(d, v, "grid ");
      values[i] = a.values;
    } else if (a.count == 0) {
      throw dim_error(d.name, "grid axis needs values or a count >= 1");
    } else if (a.count == 1) {
      values[i] = {value_at_unit(i, 0.5)};
    } else {
      for (std::size_t k = 0; k < a.count; ++k)
        values[i].push_back(value_at_unit(i, static_cast<double>(k) / static_cast<double>(a.count - 1)));
    }
    if (values[i].size() > kMaxGridRows / total)
      throw std::invalid_argument("grid would exceed " + std::to_string(kMaxGridRows) + " rows");
    total *= values[i].size();
  }
  // Mixed-radix counter, last digit fastest.
  std::vector<ParamRow> rows;
  rows.reserve(total);
  std::vector<std::size_t> digit(dims_.size(), 0);
  for (std::size_t r = 0; r < total; ++r) {
    ParamRow row;
    row.values.reserve(dims_.size());
    for (std::size_t i = 0; i < dims_.size(); ++i) row.values.emplace_back(dims_[i].name, values[i][digit[i]]);
    rows.push_back(std::move(row));
    for (std::size_t i = dims_.size(); i-- > 0;) {
      if (++digit[i] < values[i].size()) break;
      digit[i] = 0;
    }
  }
  return rows;
}

std::vector<ParamRow> ParameterSpace::grid_counts(const std::vector<std::size_t>& counts) const {
  std::vector<GridAxis> axes;
  for (std::size_t c : counts) axes.push_back(GridAxis::of_count(c));
  return grid(axes);
}

std::vector<ParamRow> ParameterSpace::rows_from_json(const nlohmann::json& rows) const {
  if (!rows.is_array()) throw std::invalid_argument("explicit rows must be a JSON array of objects");
  std::vector<ParamRow> out;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const std::string where = "row " + std::to_string(r) + ": ";
    const nlohmann::json& obj = rows[r];
    if (!obj.is_object()) throw std::invalid_argument(where + "must be an object {\"name\": value}");
    ParamRow row;
    for (const Dimension& d : dims_) {
      auto it = obj.find(d.name);
      if (it == obj.end()) throw dim_error(d.name, where + "missing");
      if (!it->is_number()) throw dim_error(d.name, where + "value must be a number");
      check_in_bounds(d, it->get<double>(), where);
      row.values.emplace_back(d.name, it->get<double>());
    }
    for (auto it = obj.begin(); it != obj.end(); ++it)
      if (!row.contains(it.key()))
        throw std::invalid_argument(where + "unknown parameter '" + it.key() + "' (not a dimension of the space)");
    out.push_back(std::move(row));
  }
  return out;
}

nlohmann::json ParameterSpace::to_json() const {
  nlohmann::json dims = nlohmann::json::array();
  for (const Dimension& d : dims_)
    dims.push_back({{"name", d.name}, {"lower", d.lower}, {"upper", d.upper}, {"scale", to_string(d.scale)}});
  return {{"dimensions", dims}};
}

ParameterSpace ParameterSpace::from_json(const nlohmann::json& j) {
  if (!j.is_object() || !j.contains("dimensions") || !j.at("dimensions").is_array())
    throw std::invalid_argument("parameter space JSON needs a \"dimensions\" array");
  std::vector<Dimension> dims;
  for (const auto& d : j.at("dimensions")) {
    const std::string name = d.value("name", std::string());
    try {
      dims.push_back({name, d.at("lower").get<double>(), d.at("upper").get<double>(),
                      scale_from_string(d.value("scale", std::string("linear")))});
    } catch (const nlohmann::json::exception& e) {
      throw dim_error(name, std::string("bad JSON: ") + e.what());
    } catch (const std::invalid_argument& e) {
      throw dim_error(name, e.what());
    }
  }
  return ParameterSpace(std::move(dims));
}

}  // namespace walker
