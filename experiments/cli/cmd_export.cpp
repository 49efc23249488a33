// walker export: a result table in a form other programs read. --csv: long format, one line per
// trial with the trial's settings as columns (experiments/report/table_trials.hpp), for
// spreadsheets, R and pandas.
#include <iostream>

#include "core/atomic_file.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/cli/common_options.hpp"
#include "experiments/report/table_trials.hpp"

namespace walker {

int cmd_export(const Args& argv) {
  const std::vector<OptionSpec> specs = {
      OptionSpec::flag("csv", "CSV, long format: one line per trial, its settings as columns"),
      OptionSpec::text("out", "", "the file to write (default: standard output)")};
  // The table is the one positional argument, before or after the options.
  std::string table_path;
  Args rest;
  for (size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a.rfind("--", 0) == 0 || a == "-h") {
      rest.push_back(a);
      if (a == "--out" && i + 1 < argv.size()) rest.push_back(argv[++i]);
    } else if (table_path.empty()) {
      table_path = a;
    } else {
      throw UsageError("unexpected argument '" + a + "' (one table at a time)");
    }
  }
  const CliArgs args(rest, specs);
  if (print_help_if_asked(args, "walker export TABLE.json --csv [--out FILE.csv]",
                          "Write a result table of walker reproduce or walker sweep as CSV in long format:\n"
                          "columns row, label, trial (the repeat), status, fall_cause, the measures, the\n"
                          "thesis's value, then every setting of the trial's setup (its own start phase).\n"
                          "inf: walked the whole trial; nan: not a number; an empty cell: a setting that\n"
                          "does not act in that trial (its reflex is off).",
                          specs))
    return 0;
  if (table_path.empty()) throw UsageError("missing the table to export (walker export TABLE.json --csv)");
  if (!args.flag("csv")) throw UsageError("choose the format: --csv (the only one so far)");
  const std::string out = args.text("out");
  if (!out.empty()) {
    require_output_file(out, "--out");
    require_distinct_paths({{"--out", out}}, {{"the table", table_path}});
  }
  const std::string csv = trials_csv(table_trials(read_table_file(table_path), table_path));
  if (out.empty()) {
    std::cout << csv;
  } else {
    write_text_atomic(out, csv);
    std::cerr << "wrote " << out << "\n";
  }
  return 0;
}

}  // namespace walker
