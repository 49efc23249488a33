#pragma once
// What the user asked for is wrong (an option, a path, a spec's key): the message names it and
// the command exits 2. Thrown below the CLI too, by the studies and the output-folder checks.
#include <stdexcept>

namespace walker {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace walker
