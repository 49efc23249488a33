#include "experiments/cli/batch_options.hpp"

#include "experiments/cli/common_options.hpp"
#include "experiments/cli/setup_options.hpp"
#include "search/shard.hpp"

namespace walker {

std::vector<OptionSpec> batch_options(const BatchRequest& d) {
  return concat(
      {OptionSpec::text("gait", d.gait_path, "learned gait file"),
       OptionSpec::text("out", d.out_dir, "output folder (created if its parent exists)"),
       OptionSpec::whole({"threads", "1", 0, 0, 256, "worker threads (0 = all cores); no effect on results"}),
       OptionSpec::whole({"repeats", "1", 0, 0, 64,
                          "trials per row at CPG start phases 2 pi k / repeats (0: the spec's, else 3; 1 with --quick)"}),
       OptionSpec::whole({"fragile_repeats", "1", 0, 0, 64,
                          "rows whose start phases disagree run again at this many phases in all (0 = never)"}),
       OptionSpec::whole({"ensemble", "1", 0, 0, 1000,
                          "also run every row under N plausible robots (experiments/data/studies/ensemble.json): walks-on probabilities, findings' shares, calibration weights (0 = off)"}),
       OptionSpec::text("ensemble_design", d.ensemble_design, "the ensemble's design: uncertain parameters, seed, weighting"),
       OptionSpec::flag("quick", "short smoke version: the spec's quick_duration_s, 3-point frequency grids, 1 start phase"),
       OptionSpec::flag("resume", "continue an interrupted run from its checkpoint in the output folder"),
       OptionSpec::flag("force", "start over although an interrupted run's checkpoint exists, or replace the results of an earlier run in the output folder"),
       OptionSpec::flag("keep_checkpoint", "keep the checkpoint after a complete run"),
       OptionSpec::text("shard", "", "K/N: run only the K-th of N slices of the trials into its own checkpoint (job arrays; walker merge joins them)"),
       OptionSpec::flag("no_figures", "skip the SVG figures")},
      setup_options(model_sections()));
}

void read_batch_options(const CliArgs& args, const Args& argv, const std::string& name, BatchRequest& r) {
  r.gait_path = args.text("gait");
  r.out_dir = args.text("out");
  // An empty out_dir means "write nothing" to the studies (the Python module's default): not here.
  if (r.out_dir.empty()) throw UsageError("--out: empty path");
  r.run.threads = args.integer("threads");
  r.run.repeats = args.integer("repeats");
  r.run.fragile_repeats = args.integer("fragile_repeats");
  r.run.quick = args.flag("quick");
  r.ensemble = args.integer("ensemble");
  r.ensemble_design = args.text("ensemble_design");
  if (args.has("ensemble_design") && r.ensemble == 0) throw UsageError("--ensemble_design does nothing without --ensemble N");
  r.run.resume = args.flag("resume");
  r.force = args.flag("force");
  if (r.run.resume && r.force) throw UsageError("--resume and --force contradict each other");
  r.keep_checkpoint = args.flag("keep_checkpoint");
  if (args.has("shard")) {
    try {
      r.run.shard = parse_shard(args.text("shard"));
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--shard: ") + e.what());
    }
  }
  r.figures = !args.flag("no_figures");
  apply_setup_options(args, r.run.model, model_sections());
  // Whether each model setting acts is checked against the rows (reproduce, run_sweep).
  try {
    r.run.model.check_consistent();
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--") + e.what());
  }
  r.command = name;
  for (const auto& a : argv) r.command += " " + a;
}

}  // namespace walker
