// Subcommands whose kernel is not built yet say so and exit 1 (a run that failed).
#include <iostream>

#include "experiments/commands.hpp"

namespace walker {

int cmd_learn(const Args&) {
  std::cerr << "walker learn: not implemented yet\n";
  return 1;
}

}  // namespace walker
