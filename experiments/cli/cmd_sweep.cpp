// walker sweep: one experiment spec of the user's own (rows, ranges, products, zips over any
// setting), with the same parallel, checkpointed runner as reproduce.
#include <iostream>

#include "experiments/cli/batch_options.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/cli/common_options.hpp"
#include "experiments/studies/reproduction.hpp"

namespace walker {

int cmd_sweep(const Args& argv) {
  Args rest;
  std::string spec_path;
  for (const auto& a : argv) {
    if (spec_path.empty() && !a.empty() && a[0] != '-') spec_path = a;
    else rest.push_back(a);
  }
  SweepRequest d;
  d.out_dir = "sweeps";
  const std::vector<OptionSpec> specs =
      concat({OptionSpec::text("tables", d.tables_path, "the thesis tables, for a spec with a \"thesis\" column")},
             batch_options(d));
  const CliArgs args(rest, specs);
  if (print_help_if_asked(args, "walker sweep SPEC.json [options] [model settings]",
                          "Run one experiment spec (the format: experiments/README.md) and write\n"
                          "<out>/<id>.json, <out>/<id>.md and <out>/<id>.svg. results/REPORT.md is not touched.\n"
                          "Model settings (readings, scales, controller, physics) apply to every row.",
                          specs))
    return 0;
  if (spec_path.empty()) throw UsageError("give the spec file: walker sweep SPEC.json [options]");
  SweepRequest r;
  r.out_dir = d.out_dir;
  read_batch_options(args, argv, "walker sweep", r);
  r.spec_path = spec_path;
  r.tables_path = args.text("tables");
  const BatchOutcome o = run_sweep(r);
  std::cout << "ran " << o.run.evaluated << " trials (" << o.run.resumed << " resumed) in " << o.run.wall_time_s
            << " s; wrote";
  for (const auto& f : o.written) std::cout << " " << r.out_dir << "/" << f;
  std::cout << "\n";
  return 0;
}

}  // namespace walker
