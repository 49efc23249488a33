#include "core/walk_csv.hpp"

#include "core/data_paths.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

namespace walker {

std::string default_walk_csv_path() { return reference_dir() + "/hoap2_walk.csv"; }

namespace {

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  for (char c : line) {
    if (c == ',') {
      out.push_back(field);
      field.clear();
    } else if (c != '\r' && c != ' ' && c != '\t') {
      field.push_back(c);
    }
  }
  out.push_back(field);
  return out;
}

// The whole field must be a number ("1.5x" is an error). strtod follows the C
// locale, which the project never changes from "C".
bool parse_double(const std::string& s, double& v) {
  if (s.empty()) return false;
  errno = 0;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return errno == 0 && end == s.c_str() + s.size();
}

}  // namespace

WalkCsv WalkCsv::read(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("walk CSV: cannot open '" + path + "'");

  WalkCsv csv;
  csv.path_ = path;
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error("walk CSV '" + path + "': empty file");
  const std::vector<std::string> header = split_fields(line);
  if (header.empty() || header[0] != "t_s")
    throw std::runtime_error("walk CSV '" + path + "': first column must be 't_s'");
  csv.names_.assign(header.begin() + 1, header.end());
  csv.columns_.resize(csv.names_.size());

  std::size_t line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string> fields = split_fields(line);
    const std::string where = "walk CSV '" + path + "' line " + std::to_string(line_no);
    if (fields.size() != header.size())
      throw std::runtime_error(where + ": " + std::to_string(fields.size()) + " fields, header has " +
                               std::to_string(header.size()));
    double t = 0.0;
    if (!parse_double(fields[0], t)) throw std::runtime_error(where + ": bad t_s '" + fields[0] + "'");
    if (!csv.t_s_.empty() && !(t > csv.t_s_.back()))
      throw std::runtime_error(where + ": t_s " + fields[0] + " does not increase");
    csv.t_s_.push_back(t);
    for (std::size_t c = 1; c < fields.size(); ++c) {
      double v = 0.0;
      if (!parse_double(fields[c], v))
        throw std::runtime_error(where + ": bad value '" + fields[c] + "' in column '" + header[c] + "'");
      csv.columns_[c - 1].push_back(v);
    }
  }
  if (csv.t_s_.size() < 2) throw std::runtime_error("walk CSV '" + path + "': fewer than 2 rows");
  return csv;
}

bool WalkCsv::has_column(std::string_view name) const {
  return std::find(names_.begin(), names_.end(), name) != names_.end();
}

const std::vector<double>& WalkCsv::column(std::string_view name) const {
  const auto it = std::find(names_.begin(), names_.end(), name);
  if (it == names_.end())
    throw std::runtime_error("walk CSV '" + path_ + "': no column '" + std::string(name) + "'");
  return columns_[static_cast<std::size_t>(it - names_.begin())];
}

double WalkCsv::interpolate(const std::vector<double>& series, double t_s) const {
  if (t_s <= t_s_.front()) return series.front();
  if (t_s >= t_s_.back()) return series.back();
  // First row with time > t_s; the segment is [hi - 1, hi].
  const std::size_t hi = static_cast<std::size_t>(std::upper_bound(t_s_.begin(), t_s_.end(), t_s) - t_s_.begin());
  const std::size_t lo = hi - 1;
  const double a = (t_s - t_s_[lo]) / (t_s_[hi] - t_s_[lo]);
  return series[lo] + a * (series[hi] - series[lo]);
}

}  // namespace walker
