#include "experiments/studies/speed_chains.hpp"

#include <exception>
#include <stdexcept>

#include "search/level_ladder.hpp"
#include "search/parallel_evaluate.hpp"

namespace walker {

std::vector<SpeedRun> run_speed_chains(const std::vector<double>& grid, const std::vector<std::uint64_t>& seeds,
                                       const std::vector<double>& heldout, std::size_t patience, int threads,
                                       const SpeedOptimise& optimise, const SpeedPasses& passes) {
  if (patience == 0) throw std::invalid_argument("speed chains: patience must be >= 1");
  if (!optimise || !passes) throw std::invalid_argument("speed chains: no optimise or passes function");
  const std::size_t S = seeds.size();
  // Tasks 0..S-1: the chains (the long ones, first); then one per (held-out speed, seed).
  std::vector<std::vector<SpeedRun>> out(S + heldout.size() * S);
  std::exception_ptr failure;
  const int n = resolve_thread_count(threads);
#pragma omp parallel for schedule(dynamic, 1) num_threads(n)
  for (std::ptrdiff_t t = 0; t < static_cast<std::ptrdiff_t>(out.size()); ++t) {
    const std::size_t task = static_cast<std::size_t>(t);
    try {
      std::vector<SpeedRun>& runs = out[task];
      if (task < S) {
        const std::uint64_t seed = seeds[task];
        climb_ladder(grid.size(), patience, ParamRow{}, LadderProbe{}, [&](std::size_t i, const ParamRow& warm) {
          SpeedRun r;
          r.speed = grid[i];
          r.seed = seed;
          r.warm_started = warm.size() > 0;
          r.outcome = optimise(r.speed, seed, warm);
          r.walks = passes(r.outcome);
          LadderStep step{r.walks, r.outcome.best};
          runs.push_back(std::move(r));
          return step;
        });
      } else {
        SpeedRun r;
        r.speed = heldout[(task - S) / S];
        r.seed = seeds[(task - S) % S];
        r.heldout = true;
        r.outcome = optimise(r.speed, r.seed, ParamRow{});
        r.walks = passes(r.outcome);
        runs.push_back(std::move(r));
      }
    } catch (...) {
#pragma omp critical(walker_speed_chains)
      if (!failure) failure = std::current_exception();
    }
  }
  if (failure) std::rethrow_exception(failure);
  std::vector<SpeedRun> all;
  for (std::vector<SpeedRun>& runs : out)
    for (SpeedRun& r : runs) all.push_back(std::move(r));
  return all;
}

}  // namespace walker
