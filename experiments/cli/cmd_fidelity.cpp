// walker fidelity: which model reproduces the thesis (experiments/studies/fidelity_study.hpp).
#include <iostream>

#include "experiments/cli/commands.hpp"
#include "experiments/cli/common_options.hpp"
#include "experiments/studies/fidelity_study.hpp"

namespace walker {

int cmd_fidelity(const Args& argv) {
  const FidelityRequest d;
  const std::vector<OptionSpec> specs = {
      OptionSpec::text("study", d.study_path, "the study design, relative to the data root"),
      OptionSpec::text("specs", d.specs_dir, "folder of the thesis tables' specs"),
      OptionSpec::text("tables", d.tables_path, "the thesis tables"),
      OptionSpec::text("gait", d.gait_path, "learned gait file"),
      OptionSpec::text("out", d.out_dir, "results folder: <out>/fidelity.json (work files in <out>/fidelity_work)"),
      OptionSpec::whole({"threads", "1", 0, 0, 256, "worker threads (0 = all cores); no effect on results"}),
      OptionSpec::flag("quick", "smoke version: two screening models, one refinement, short trials"),
      OptionSpec::flag("resume", "continue an interrupted study from its stage checkpoints"),
      OptionSpec::flag("force", "start over although an interrupted study's checkpoints exist, or replace a finished <out>/fidelity.json")};
  const CliArgs args(argv, specs);
  if (print_help_if_asked(args, "walker fidelity [options]",
                          "Screen the readings of the thesis and the physics profiles on the calibration\n"
                          "tables (2.5-3.5), refine one setting at a time, choose the model by the criterion\n"
                          "of the design file, judge it on the held-out tables (section 4) and rank the\n"
                          "sensitivity of every finding. Writes <out>/fidelity.json; walker reproduce puts\n"
                          "it into REPORT.md.",
                          specs))
    return 0;
  FidelityRequest r;
  r.study_path = args.text("study");
  r.specs_dir = args.text("specs");
  r.tables_path = args.text("tables");
  r.gait_path = args.text("gait");
  r.out_dir = args.text("out");
  r.threads = args.integer("threads");
  r.quick = args.flag("quick");
  r.resume = args.flag("resume");
  r.force = args.flag("force");
  if (r.resume && r.force) throw UsageError("--resume and --force contradict each other");
  r.command = "walker fidelity";
  for (const auto& a : argv) r.command += " " + a;
  const auto out = run_fidelity_study(r);
  std::cout << "fidelity: " << out["models"].size() << " models, " << out["trials"] << " trials; chosen "
            << out["chosen"].get<std::string>() << "; wrote " << r.out_dir << "/fidelity.json\n";
  return 0;
}

}  // namespace walker
