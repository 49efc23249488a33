// walker findings: the thesis's findings with gains tuned for this robot
// (experiments/studies/finding_searches.hpp).
#include <iostream>

#include "experiments/cli/commands.hpp"
#include "experiments/cli/common_options.hpp"
#include "experiments/studies/finding_searches.hpp"

namespace walker {

int cmd_findings(const Args& argv) {
  const FindingSearchRequest d;
  const std::vector<OptionSpec> specs = {
      OptionSpec::text("design", d.design_path, "the searches, relative to the data root"),
      OptionSpec::text("specs", d.specs_dir, "folder of the thesis tables' specs (their findings)"),
      OptionSpec::text("tables", d.tables_path, "the thesis tables"),
      OptionSpec::text("gait", d.gait_path, "learned gait file"),
      OptionSpec::text("ensemble", d.ensemble_path, "the ensemble whose most likely robots are searched too (walker reproduce --ensemble N)"),
      OptionSpec::whole({"members", "1", static_cast<double>(d.members), 0, 100, "most likely robots searched besides the default (0 = the default alone)"}),
      OptionSpec::text("out", d.out_dir, "results folder: <out>/finding_searches.json"),
      OptionSpec::whole({"budget", "1", 0, 0, 100000, "evaluations per search (0: the design's)"}),
      OptionSpec::whole({"threads", "1", 0, 0, 256, "worker threads (0 = all cores); no effect on results"}),
      OptionSpec::flag("quick", "smoke version: budget 4, 3-4 s trials, 2 check phases"),
      OptionSpec::flag("force", "replace the finding_searches.json of an earlier run in --out")};
  const CliArgs args(argv, specs);
  if (print_help_if_asked(args, "walker findings [options]",
                          "Each finding of the thesis as searches for gains tuned to this robot (the design\n"
                          "names the reflexes, the condition, the space and the outcome that makes the claim\n"
                          "hold), on the default model and on the ensemble's most likely robots. Writes\n"
                          "<out>/finding_searches.json with every winner as a ready walker run --config;\n"
                          "walker reproduce puts it into REPORT.md.",
                          specs))
    return 0;
  FindingSearchRequest r;
  r.design_path = args.text("design");
  r.specs_dir = args.text("specs");
  r.tables_path = args.text("tables");
  r.gait_path = args.text("gait");
  r.ensemble_path = args.text("ensemble");
  r.members = args.integer("members");
  if (args.has("ensemble") && r.members == 0) throw UsageError("--ensemble does nothing with --members 0");
  r.out_dir = args.text("out");
  r.force = args.flag("force");
  r.options.budget = args.integer("budget");
  r.options.threads = args.integer("threads");
  r.options.quick = args.flag("quick");
  r.command = "walker findings";
  for (const auto& a : argv) r.command += " " + a;
  const auto out = run_finding_search_study(r);
  std::cout << "findings: " << out["models"].size() << " models, " << out["trials"] << " trials; wrote " << r.out_dir
            << "/finding_searches.json\n";
  for (const auto& m : out["models"])
    std::cout << "  " << m["model"].get<std::string>() << ": " << m["findings_holding"] << " of " << m["findings_searched"]
              << " searched findings hold with tuned gains\n";
  return 0;
}

}  // namespace walker
