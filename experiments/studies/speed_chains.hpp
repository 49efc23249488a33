#pragma once
// The fast plan of `walker scaling-laws` (experiments/FAST_STUDIES.md): per seed, one chain
// up the speed grid, each speed warm-started from the same seed's optimum one step below,
// stopping after `patience` speeds in a row whose optimum does not walk; the held-out speeds
// are independent jobs. Chains and held-out jobs share one dynamic pool of threads.
//
// Why chains: the optimum at x + 0.05 lies near the optimum at x (the gains are smooth in
// speed: the thesis's laws 4.1), so a warm start there needs fewer evaluations; and above the
// first speed where no gain set walks, further speeds only cost trials that say nothing about
// the laws (the fits use walking optima only). Each seed keeps its own chain, so the seeds
// stay independent replicates (their spread is the fits' uncertainty).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "experiments/studies/gain_objective.hpp"

namespace walker {

struct SpeedRun {
  double speed = 0.0;
  std::uint64_t seed = 0;
  bool heldout = false;
  bool warm_started = false;
  bool walks = false;  // passes(outcome) - for a grid speed, the chain goes on
  GainSearchOutcome outcome;
};

// optimise(speed, seed, warm): one gain search (warm empty: none). Called concurrently from
// several threads: it must be a pure function of its arguments (the gain search is).
using SpeedOptimise = std::function<GainSearchOutcome(double speed, std::uint64_t seed, const ParamRow& warm)>;
using SpeedPasses = std::function<bool(const GainSearchOutcome& outcome)>;

// Returns the chains' runs seed by seed (in `seeds` order), each in grid order, then the held-out
// runs in (heldout, seeds) order. The same for any thread count (`threads`, 0 = all).
// Throws what optimise throws (the first failure), or std::invalid_argument for patience 0.
std::vector<SpeedRun> run_speed_chains(const std::vector<double>& grid, const std::vector<std::uint64_t>& seeds,
                                       const std::vector<double>& heldout, std::size_t patience, int threads,
                                       const SpeedOptimise& optimise, const SpeedPasses& passes);

}  // namespace walker
