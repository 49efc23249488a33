#pragma once
// The Fujitsu walk motion file (shared/reference/hoap2_walk.csv), read by path.
// Format (reference README): header "t_s,<motor names...>", one row per ~10 ms,
// angles in rad. The time column has irregular steps at part joins, so code
// must always use t_s, never the row index.
#include <string>
#include <string_view>
#include <vector>

#include "core/dof.hpp"

namespace walker {

// reference_dir() + "/hoap2_walk.csv" (core/data_paths.hpp)
std::string default_walk_csv_path();

class WalkCsv {
 public:
  // Throws std::runtime_error naming the path (and line) on a missing file,
  // missing t_s column, wrong field count, unparsable number or a t_s that
  // does not increase.
  static WalkCsv read(const std::string& path);

  const std::string& path() const { return path_; }
  std::size_t rows() const { return t_s_.size(); }
  const std::vector<double>& t_s() const { return t_s_; }
  const std::vector<std::string>& column_names() const { return names_; }  // without t_s

  bool has_column(std::string_view name) const;
  // Throws std::runtime_error naming the column and the file if absent.
  const std::vector<double>& column(std::string_view name) const;
  // The series of a driven DOF, by its motor name (kDofMotorNames).
  const std::vector<double>& dof(Dof d) const { return column(kDofMotorNames[index(d)]); }

  // Linear interpolation of a series in t_s, clamped at both ends.
  double interpolate(const std::vector<double>& series, double t_s) const;

 private:
  std::string path_;
  std::vector<double> t_s_;
  std::vector<std::string> names_;
  std::vector<std::vector<double>> columns_;  // same order as names_
};

}  // namespace walker
