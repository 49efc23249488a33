#include "sim/ode_runtime.hpp"

#include <ode/ode.h>

namespace walker {

void ensure_ode_thread() {
  static std::once_flag once;
  std::call_once(once, [] { dInitODE2(0); });
  thread_local bool allocated = false;
  if (!allocated) {
    dAllocateODEDataForThread(dAllocateMaskAll);
    allocated = true;
  }
}

std::mutex& quick_step_mutex() {
  static std::mutex m;
  return m;
}

}  // namespace walker
