#include "search/invocation.hpp"

namespace walker {
namespace {
std::vector<std::string>& stored() {
  static std::vector<std::string> v;
  return v;
}
}  // namespace

void set_invocation(const std::vector<std::string>& command_and_args) { stored() = command_and_args; }
const std::vector<std::string>& invocation() { return stored(); }

}  // namespace walker
