#pragma once
// The scaling-laws study (walker scaling-laws) as library code: optimise (B_ankle, B_knee,
// B_ankle_bis) at each speed, with several seeds, fit each gain against speed (a power law, and
// the thesis's forms), compare with the thesis's scheme (4.1: 0.1 x^3, 500^(1/x^2), 0.1 x^2),
// and check the fitted law at held-out speeds against gains optimised there.
//
// Fit criterion: a (speed, seed) optimum enters the fits only if its winner walks the whole
// final duration at every search phase (the trials it was chosen on, re-run at final length).
// Speeds where no optimum walks say nothing about the best gains there (every gain set falls;
// the "optimum" is then the latest fall), so they are reported but not fitted.
//
// Strategies (experiments/FAST_STUDIES.md): full optimises every grid and held-out speed with the
// whole budget, then goes on beyond speed_max while an optimum walks; fast climbs one chain per
// seed (experiments/studies/speed_chains.hpp) with budget/2 from the neighbour's optimum.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiments/studies/gain_objective.hpp"
#include "experiments/studies/study_strategy.hpp"
#include "search/scaling_fit.hpp"

namespace walker {

// The searched gains, in the order of every per-gain array below, and their space.
extern const char* const kScalingGains[3];
extern const char* const kScalingSpace;

struct ScalingLawsSettings {
  std::size_t budget = 120, seeds = 3, finalists = 2;
  std::uint64_t first_seed = 1;
  int threads = 0;
  double speed_min = 1.0, speed_max = 1.5, speed_step = 0.05, speed_cap = 2.0;
  std::vector<double> heldout = {1.125, 1.275, 1.425};
  double search_duration_s = 30.0, final_duration_s = 60.0;
  std::vector<double> search_phases = {0.0, 3.14159};  // both feet first: robust, not lucky, gains
  std::vector<double> check_phases = kCheckPhasesRad;
  TrialSetup model;  // the model settings of the command line
  StudyStrategy strategy = StudyStrategy::fast;
  std::size_t patience = 1;  // fast: non-walking speeds in a row before a seed's chain stops
  bool quick = false;        // recorded in the table's settings
};

// --quick: budget 6, speeds 1.0 and 1.1, 2 seeds, 3 s / 4 s trials, one search phase, held-out 1.05.
ScalingLawsSettings quick_scaling_laws_settings();

struct ScalingLawsRequest {
  ScalingLawsSettings settings;
  bool progress = true;  // on stderr
  bool figure = true;    // render the SVG
  std::string command;   // as typed, for the table
};

// One (speed, seed) optimisation.
struct ScalingRun {
  double speed = 0.0;
  std::uint64_t seed = 0;
  bool heldout = false;
  bool warm_started = false;
  GainSearchOutcome outcome;
  bool enters_fit = false;
};

// A gain's pooled power law (ok: it could be fitted).
struct ScalingGainFit {
  bool ok = false;
  PowerLawFit pooled;
};

struct ScalingLawsResult {
  std::vector<ScalingRun> runs;           // in speed order, held-out after the grid
  std::vector<double> grid;               // the grid speeds optimised (beyond speed_max included)
  std::array<ScalingGainFit, 3> fits;     // per kScalingGains
  std::array<double, 3> form_params{};    // the thesis form's fitted c / base (NaN: none)
  std::size_t evaluations = 0, trials = 0;
  std::size_t walking = 0;                // grid optima that walk and enter the fits
  int threads = 0;
  double wall_time_s = 0.0;
  nlohmann::ordered_json table;           // <out>/scaling_laws.json
  std::string figure_svg;                 // <out>/figures/scaling_laws.svg ("" without a figure)
};

// Runs the study. Results do not depend on settings.threads.
ScalingLawsResult run_scaling_laws(const ScalingLawsRequest& request, const TrialContext& ctx);

// Writes <out_dir>/scaling_laws.json and, when there is one, <out_dir>/figures/scaling_laws.svg
// (out_dir is created; its parent must exist).
void write_scaling_laws(const ScalingLawsResult& result, const std::string& out_dir);

// The thesis's scheme (4.1) for one of kScalingGains at speed x, and its formula.
double thesis_scaling_gain(const std::string& gain, double x);
const char* thesis_scaling_formula(const std::string& gain);

}  // namespace walker
