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
                                      const LadderProbe& probe, const LadderOptimise& optimise,
                                      const LadderOptimise& refine) {
  if (patience == 0) throw std::invalid_argument("climb_ladder: patience must be >= 1");
  if (!optimise) throw std::invalid_argument("climb_ladder: no optimise function");
  std::vector<LadderVisit> visits;
  ParamRow carried = start;
  bool carried_thorough = false;
  bool have_pass = false;
  std::size_t pass_level = 0;
  ParamRow pass_from;  // the gains carried into the last passing level
  std::size_t failures = 0;
  for (std::size_t level = 0; level < n_levels; ++level) {
    LadderVisit v;
    v.level = level;
    LadderStep step;
    const ParamRow from = carried;
    if (probe && carried.size() > 0) {
      v.probed = true;
      step = probe(level, carried);
    }
    if (!step.passes) {
      v.optimised = true;
      step = optimise(level, carried);
    }
    v.passes = step.passes;
    visits.push_back(v);
    if (!step.passes && refine && have_pass && !carried_thorough) {
      LadderVisit r;
      r.level = pass_level;
      r.refined = true;
      r.optimised = true;
      const LadderStep again = refine(pass_level, pass_from);
      r.passes = again.passes;
      visits.push_back(r);
      if (again.passes) {
        carried = again.best;
        carried_thorough = true;
        LadderVisit t;
        t.level = level;
        t.retried = true;
        t.optimised = true;
        step = optimise(level, carried);
        t.passes = step.passes;
        visits.push_back(t);
      }
    }
    if (step.passes) {
      have_pass = true;
      pass_level = level;
      pass_from = visits.back().retried ? carried : from;
      carried = step.best;
      carried_thorough = step.thorough;
    }
    failures = step.passes ? 0 : failures + 1;
    if (failures >= patience) break;
  }
  return visits;
}

}  // namespace walker
