// walker merge: join the checkpoints of a job array's shards and write the run's tables.
#include <iostream>

#include "experiments/cli/cli_args.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/cli/resume_command.hpp"
#include "experiments/studies/shard_merge.hpp"
#include "search/interrupt.hpp"
#include "search/invocation.hpp"

namespace walker {

int cmd_merge(const Args& argv) {
  std::vector<std::string> paths;
  std::string out;
  bool force = false;
  for (std::size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a == "--help" || a == "-h") {
      std::cout << "usage: walker merge CHECKPOINTS... --out DIR [--force]\n\n"
                   "Join the checkpoints of the shards 1/N..N/N of one batch run (reproduce or sweep with\n"
                   "--shard K/N, e.g. the tasks of a job array) and write the tables and report that one\n"
                   "local run writes, into DIR. Refuses shards of different specs, builds or settings, and\n"
                   "names the shards or trials that are missing. Run it in the folder the shards ran in\n"
                   "(their command's relative paths, e.g. --spec, are reused). A DIR that already holds\n"
                   "results (*.json, *.md) is refused unless --force. When the finishing run fails, the\n"
                   "merged checkpoint is removed again.\n";
      return 0;
    }
    if (a == "--force") {
      force = true;
    } else if (a == "--out") {
      if (i + 1 >= argv.size()) throw UsageError("--out: missing value");
      if (!out.empty()) throw UsageError("--out: given twice");
      out = argv[++i];
    } else if (a.rfind("--out=", 0) == 0) {
      if (!out.empty()) throw UsageError("--out: given twice");
      out = a.substr(6);
    } else if (a.rfind("--", 0) == 0) {
      throw UsageError("unknown option '" + a + "' (walker merge CHECKPOINTS... --out DIR [--force])");
    } else {
      paths.push_back(a);
    }
  }
  if (out.empty()) throw UsageError("--out: the folder for the merged tables is required");
  const MergePlan plan = merge_shard_checkpoints(paths, out, force);
  std::cout << "merged " << plan.shards << " shards (" << plan.trials << " trials) into " << plan.checkpoint << "\n";
  const std::string name = plan.command.at(0);
  const Args rest(plan.command.begin() + 1, plan.command.end());
  for (const auto& c : commands()) {
    if (name != c.name || name == "merge") continue;
    set_invocation(plan.command);
    set_resume_command(resume_command_line(name, rest));
    try {
      return c.run(rest);
    } catch (const Interrupted&) {
      throw;  // the merged checkpoint stays: the printed resume command continues from it
    } catch (...) {
      discard_merge_outputs(plan);  // a retry must not find it in the way
      throw;
    }
  }
  discard_merge_outputs(plan);
  throw UsageError("the shards were made by 'walker " + name + "', which cannot be merged");
}

}  // namespace walker
