#include "experiments/cli/commands.hpp"

namespace walker {

const std::vector<Command>& commands() {
  static const std::vector<Command> list = {
      {"reproduce", "run the thesis tables and write results/ side by side with the thesis", cmd_reproduce},
      {"sweep", "run one experiment spec of your own (rows, ranges, products over any setting)", cmd_sweep},
      {"fidelity", "which readings and physics reproduce the thesis: the fidelity study", cmd_fidelity},
      {"findings", "each finding of the thesis with gains tuned for this robot (searches)", cmd_findings},
      {"run", "one closed-loop trial (CPG + reflexes) under one condition", cmd_run},
      {"view", "a trial recording as one self-contained HTML replay page", cmd_view},
      {"export", "a result table as CSV, one line per trial with its settings (for spreadsheets, R)", cmd_export},
      {"learn", "learn the CPG from the walk file and write the gait file", cmd_learn},
      {"stand", "stand still and report mass and the eight sole sensors", cmd_stand},
      {"replay", "replay the real walk open loop on the model", cmd_replay},
      {"physics-study", "compare steppers and step sizes (the dt study)", cmd_physics_study},
      {"bench", "steps per second and real-time factor, settings side by side", cmd_bench},
      {"optimize", "optimise reflex gains for a condition set (graded score, LHS + Subplex)", cmd_optimize},
      {"scaling-laws", "optimised gains against speed, fitted laws vs the thesis's scheme", cmd_scaling_laws},
      {"records", "speed, slope, turn-radius and gravity records from optimised gains", cmd_records},
      {"merge", "join the checkpoints of a job array's shards (--shard K/N) into the run's tables", cmd_merge},
  };
  return list;
}

}  // namespace walker
