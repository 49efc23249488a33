#pragma once
// Climb a ladder of levels (speeds up, slopes up, gravities down), one optimisation per level
// warm-started from the last passing one, until `patience` levels in a row fail.
//
// Why a probe: on most rungs of a ladder the previous rung's winner still passes (a speed
// 0.05 higher, a slope 1 deg steeper), and optimising there again costs a full budget of
// trials to confirm it. With a probe the carried gain set is tried first, at the pass
// criterion's own trials; only a rung it fails is optimised (warm-started from it). The
// optimisations go where the ladder is hard, which is where its record is decided.
#include <cstddef>
#include <functional>
#include <vector>

#include "search/parameter_space.hpp"

namespace walker {

struct LadderStep {
  bool passes = false;
  ParamRow best;  // the gain set that passed (carried to the next level); unused when it fails
  bool thorough = false;  // it came from the whole budget (not a probe or a cut-down search)
};

// probe(level, carried): try `carried` as it is. optimise(level, warm): search the level,
// from `warm` when it is not empty. refine(level, warm): search a level again with the whole
// budget (what a ladder without probes or cut-down searches would have run there).
using LadderProbe = std::function<LadderStep(std::size_t level, const ParamRow& carried)>;
using LadderOptimise = std::function<LadderStep(std::size_t level, const ParamRow& warm)>;

struct LadderVisit {
  std::size_t level = 0;
  bool probed = false;       // a probe ran at this level
  bool optimised = false;    // an optimisation ran (the probe failed, or there was none)
  bool passes = false;
  bool refined = false;      // a re-run of an earlier passing level with the whole budget
  bool retried = false;      // a second try after the level below was refined
};

// An optimisation in stages of growing budget (say 40, then 160 evaluations): stage s runs
// only when stage s-1's winner failed. Most rungs are passed by a short search from the
// carried gains; a rung that needs the whole budget still gets it. Returns the first
// passing stage's step, else the last stage's.
using StagedOptimise = std::function<LadderStep(std::size_t level, const ParamRow& warm, std::size_t stage)>;
LadderOptimise in_stages(std::size_t stages, StagedOptimise optimise);

// Levels 0..n_levels-1 in order. `carried` starts as `start` (may be empty) and becomes each
// passing level's best. At each level: if `probe` is set and `carried` is not empty, probe it;
// a passing probe passes the level. Otherwise optimise(level, carried). The climb stops after
// `patience` (>= 1) failing levels in a row. With `refine` set, a level that fails while the
// gains it started from were not `thorough` does not count yet: the last passing level is
// refined (from the gains carried into it) and, if that passes, the failing level is
// optimised again from its winner - so a ladder never stops because a cheap step left it
// a poor start. Returns the levels visited, in order (a refined level appears again).
// Without probe and refine and with an empty start it is the plain warm-started ladder.
std::vector<LadderVisit> climb_ladder(std::size_t n_levels, std::size_t patience, const ParamRow& start,
                                      const LadderProbe& probe, const LadderOptimise& optimise,
                                      const LadderOptimise& refine = {});

}  // namespace walker
