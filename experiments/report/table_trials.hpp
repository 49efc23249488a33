#pragma once
// A result table of `walker reproduce` or `walker sweep` in long format: one line per trial (a
// row's repeat, a best-frequency row's grid speed, a stand row), the trial's setup settings as
// columns. The one flattening behind `walker export --csv` and the Python module's DataFrames
// (experiments/python/), and the setup of any one of a table's trials (`walker run --config
// TABLE#/rows/N/setup --repeat K`).
//
// Columns, in order: row, label, trial (the repeat, or the grid index of a best-frequency row),
// status, fall_cause, the measured quantities the table holds for each trial (the measures of
// sim/measure_registry.hpp in its order, then a stand row's other numbers), the thesis's value
// of the row (thesis_<measure>, in tables beside a thesis table), then every setting that any
// trial's setup holds (in the order of sim/trial_setup.hpp), the start phase or speed being the
// trial's own. Walk times written "inf" (walked the whole trial) are +inf; a null number is NaN,
// or +-inf where its "<key>_status" says so; a setting that does not act in a trial (its reflex
// is off) is an empty cell.
#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/trial_setup.hpp"

namespace walker {

enum class TrialCellType { number, flag, text };

struct TrialColumn {
  std::string name;
  TrialCellType type = TrialCellType::number;
  std::vector<double> numbers;      // number: the value; flag: 0 or 1
  std::vector<std::string> texts;   // text
  std::vector<bool> present;        // false: an empty cell
};

struct TrialTable {
  std::string id, kind, measure;
  std::size_t trials = 0;
  std::vector<TrialColumn> columns;
  const TrialColumn* find(const std::string& name) const;
};

// A result file, its keys in their order; ConfigError naming it when it cannot be read or is
// not JSON.
nlohmann::ordered_json read_table_file(const std::string& path);

// Throws ConfigError naming `file` and the JSON path of what is missing or malformed (a file
// that is no experiment table, e.g. an optimisation's output, names what it is not).
TrialTable table_trials(const nlohmann::ordered_json& table, const std::string& file);

// RFC 4180 CSV: a header line, then one line per trial. Numbers as the shortest text that reads
// back to the same double, "inf", "-inf" or "nan"; flags true/false; empty cells empty.
std::string trials_csv(const TrialTable& t);

// The setup of trial `trial` of row `row` (as the table ran it: the row's setup with that
// trial's start phase, or speed): `walker run` then runs it again bit for bit. Throws
// ConfigError naming the file and the row for a row or trial that is not there.
TrialSetup table_trial_setup(const nlohmann::ordered_json& table, std::size_t row, std::size_t trial,
                             const std::string& file);

// The same from a reference "FILE#/rows/N/setup" (or "FILE#/rows/N"), as `walker run --config
// ... --repeat K` gives it. Throws UsageError for a reference that names no table row, ConfigError
// naming the file for one it cannot read.
TrialSetup read_table_trial(const std::string& reference, std::size_t trial);

}  // namespace walker
