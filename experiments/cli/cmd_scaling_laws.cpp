// walker scaling-laws: reads the options and runs the study of experiments/studies/scaling_laws.hpp
// (gains optimised per speed, fitted against speed, the thesis's scheme beside them, the laws
// checked at held-out speeds), then writes <out>/scaling_laws.json and the figure.
#include <cstdio>
#include <iostream>
#include <type_traits>

#include "core/gait_file.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/cli/common_options.hpp"
#include "experiments/studies/scaling_laws.hpp"
#include "experiments/cli/setup_options.hpp"

namespace walker {

int cmd_scaling_laws(const Args& argv) {
  const ScalingLawsSettings d;
  std::vector<OptionSpec> specs = {
      OptionSpec::text("out", "results", "results folder: <out>/scaling_laws.json, <out>/figures/scaling_laws.svg"),
      OptionSpec::text("gait", default_gait_path(), "learned gait file"),
      OptionSpec::whole({"budget", "1", static_cast<double>(d.budget), 1, 100000, "evaluations per optimisation"}),
      OptionSpec::whole({"seeds", "1", static_cast<double>(d.seeds), 1, 6, "optimisations per speed (seeds seed, seed+1, ...)"}),
      OptionSpec::whole({"seed", "1", static_cast<double>(d.first_seed), 0, 2147483647, "first seed"}),
      OptionSpec::whole({"threads", "1", 0, 0, 256, "worker threads (0 = all cores); no effect on results"}),
      OptionSpec::number({"speed_min", "1", d.speed_min, 0.1, 5, "first speed of the grid"}),
      OptionSpec::number({"speed_max", "1", d.speed_max, 0.1, 5, "last speed of the grid"}),
      OptionSpec::number({"speed_step", "1", d.speed_step, 0.001, 1, "grid step"}),
      OptionSpec::number({"speed_cap", "1", d.speed_cap, 0.1, 5, "beyond speed_max, go on while an optimum walks, up to this"}),
      OptionSpec::text("heldout", "1.125,1.275,1.425", "held-out speeds (law vs optimised there)"),
      OptionSpec::number({"search_duration_s", "s", d.search_duration_s, 0.1, 3600, "trial length during the search"}),
      OptionSpec::number({"final_duration_s", "s", d.final_duration_s, 0.1, 3600, "trial length of finalists, checks and laws"}),
      OptionSpec::whole({"finalists", "1", static_cast<double>(d.finalists), 1, 100, "best distinct points re-run at final length"}),
      OptionSpec::text("search_phases_rad", "0,3.14159", "start phases the search scores (mean) [rad]"),
      OptionSpec::text("check_phases_rad", "0.5,1.5,2.5,3.5,4.5", "start phases of the re-evaluations [rad]"),
      OptionSpec::text("strategy", "fast", "fast: per seed, climb the speeds from the neighbour's optimum with half "
                                           "the budget, stop after `patience` non-walking speeds, stop search "
                                           "evaluations that cannot beat the incumbent; full: every speed, whole "
                                           "budget (experiments/FAST_STUDIES.md)"),
      OptionSpec::number({"patience", "1", static_cast<double>(d.patience), 1, 100, "fast: non-walking speeds in a row before a seed's climb stops"}),
      OptionSpec::flag("quick", "smoke version: budget 6, speeds 1.0 and 1.1, 2 seeds, 3 s / 4 s trials, one search phase, held-out 1.05"),
      OptionSpec::flag("no_figure", "skip the SVG figure"),
      OptionSpec::flag("quiet", "no progress on stderr"),
      OptionSpec::flag("force", "replace the scaling_laws.json of an earlier run in --out")};
  specs = concat(specs, setup_options(model_sections()));
  const CliArgs args(argv, specs);
  if (print_help_if_asked(
          args, "walker scaling-laws [options]",
          "At each speed of speed_min..speed_max (step speed_step; then beyond, while an optimum still\n"
          "walks, up to speed_cap) and at each held-out speed, optimise B_ankle, B_knee, B_ankle_bis\n"
          "(" + std::string(kScalingSpace) + ")\n"
          "with the ankle (eq. 17), knee (eq. 20) and sagittal (eq. 25) reflexes on, once per seed, with\n"
          "walker optimize's objective (search_duration_s trials, finalists re-run at final_duration_s).\n"
          "An optimum enters the fits only if it walks all of final_duration_s at every search phase.\n"
          "Per gain: power law a x^k (pooled, se from the fit; per seed, spread over seeds), the thesis's\n"
          "forms fitted (c x^3, c x^2, base^(1/x^2)) and the thesis scheme (0.1 x^3, 0.1 x^2, 500^(1/x^2))\n"
          "beside them. At the held-out speeds the power law's gains (clamped into the space), the thesis\n"
          "form fit's and the thesis scheme's run against the optima there, at the search and check\n"
          "phases. --strategy fast (the default): per seed, the speeds are climbed in order, each\n"
          "optimised with budget/2 evaluations from the same seed's optimum one step below, until\n"
          "`patience` speeds in a row have no walking optimum (speed_max does not stop a walking\n"
          "chain, speed_cap does); held-out speeds are optimised on their own (budget/2); search\n"
          "evaluations stop once they cannot beat the incumbent. --strategy full: every speed of the\n"
          "grid and every held-out speed with the whole budget, then beyond while an optimum walks.\n"
          "Jobs run one per thread; results do not depend on --threads.",
          specs))
    return 0;

  const std::string out = args.text("out");
  const bool quick = args.flag("quick");
  // Before the optimisations, not after them: the folder, the files, and no finished result replaced.
  require_out_folder(out, "--out");
  require_output_file_in(out, "scaling_laws.json", "--out");
  require_out_subfolder(out + "/figures", "--out");
  require_output_file_in(out + "/figures", "scaling_laws.svg", "--out");
  require_no_earlier_results({out + "/scaling_laws.json"}, args.flag("force"), quick, "--out");
  ScalingLawsRequest request;
  ScalingLawsSettings& st = request.settings;
  if (quick) st = quick_scaling_laws_settings();
  auto list = [&](const char* name) {
    try {
      return parse_number_list(args.text(name));
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--") + name + ": " + e.what());
    }
  };
  auto num = [&](const char* n, auto& field) {
    if (args.has(n)) field = static_cast<std::decay_t<decltype(field)>>(args.number(n));
  };
  num("budget", st.budget);
  num("seeds", st.seeds);
  num("seed", st.first_seed);
  num("threads", st.threads);
  num("speed_min", st.speed_min);
  num("speed_max", st.speed_max);
  num("speed_step", st.speed_step);
  num("speed_cap", st.speed_cap);
  num("search_duration_s", st.search_duration_s);
  num("final_duration_s", st.final_duration_s);
  num("finalists", st.finalists);
  num("patience", st.patience);
  st.strategy = study_strategy_from_string(args.text("strategy"));
  if (args.has("heldout")) st.heldout = list("heldout");
  if (args.has("search_phases_rad")) st.search_phases = list("search_phases_rad");
  if (args.has("check_phases_rad")) st.check_phases = list("check_phases_rad");
  if (st.search_phases.empty()) throw UsageError("--search_phases_rad: empty list");
  if (st.speed_max < st.speed_min) throw UsageError("--speed_max: below --speed_min");
  for (double h : st.heldout)
    if (!(h >= 0.05 && h <= 5.0)) throw UsageError("--heldout: speed outside [0.05, 5]");

  TrialContext ctx;
  ctx.gait = load_gait(args.text("gait"));
  apply_setup_options(args, st.model, model_sections());
  require_effective(st.model);
  request.progress = !args.flag("quiet");
  request.figure = !args.flag("no_figure");
  request.command = "walker scaling-laws";
  for (const auto& a : argv) request.command += " " + a;
  const ScalingLawsResult r = run_scaling_laws(request, ctx);
  write_scaling_laws(r, out);
  std::cout << "scaling-laws: " << r.runs.size() << " optimisations (" << r.evaluations << " evaluations, " << r.trials
            << " trials) in " << r.wall_time_s << " s on " << r.threads << " threads; " << r.walking
            << " grid optima walk and enter the fits";
  for (int g = 0; g < 3; ++g)
    if (r.fits[g].ok) std::printf("; %s k = %.3g +- %.2g", kScalingGains[g], r.fits[g].pooled.k, r.fits[g].pooled.se_k);
  std::cout << "\nwrote " << out << "/scaling_laws.json\n";
  return 0;
}

}  // namespace walker
