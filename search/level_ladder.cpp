#include "search/level_ladder.hpp"

#include <stdexcept>

namespace walker {

LadderOptimise in_stages(std::size_t stages, StagedOptimise optimise) {
  if (stages == 0) throw std::invalid_argument("in_stages: at least one stage");
  if (!optimise) throw std::invalid_argument("in_stages: no optimise function");
  return [stages, optimise = std::move(optimise)](std::size_t level, const ParamRow& warm) {
    LadderStep step;
    for (std::size_t s = 0; s < stages && !step.passes; ++s) step = optimise(level, warm, s);
    return step;
  };
}

std::vector<LadderVisit> climb_ladder(std::size_t n_levels, std::size_t patience, const ParamRow& start,
                                      const LadderProbe& probe, const LadderOptimise& optimise) {
  if (patience == 0) throw std::invalid_argument("climb_ladder: patience must be >= 1");
  if (!optimise) throw std::invalid_argument("climb_ladder: no optimise function");
  std::vector<LadderVisit> visits;
  ParamRow carried = start;
  std::size_t failures = 0;
  for (std::size_t level = 0; level < n_levels; ++level) {
    LadderVisit v;
    v.level = level;
    LadderStep step;
    if (probe && carried.size() > 0) {
      v.probed = true;
      step = probe(level, carried);
    }
    if (!step.passes) {
      v.optimised = true;
      step = optimise(level, carried);
    }
    v.passes = step.passes;
    if (step.passes) carried = step.best;
    failures = step.passes ? 0 : failures + 1;
    visits.push_back(v);
    if (failures >= patience) break;
  }
  return visits;
}

}  // namespace walker
