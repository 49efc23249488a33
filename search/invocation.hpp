#pragma once
// The command line of this process ("reproduce", "--quick", ...), recorded in checkpoint
// headers so that `walker merge` can finish a sharded run with the same settings.
#include <string>
#include <vector>

namespace walker {

void set_invocation(const std::vector<std::string>& command_and_args);
const std::vector<std::string>& invocation();

}  // namespace walker
