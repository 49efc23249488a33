#pragma once
// Where ODE keeps global state, and how we live with it.
//  - dInitODE2 once per process; dAllocateODEDataForThread once per thread that steps
//    or collides (ensure_ode_thread() does both, idempotently).
//  - Each world gets its own self-threaded step implementation: two worlds stepped at
//    once in two threads abort inside ODE 0.16.2's shared default otherwise.
//  - dWorldQuickStep reorders constraints with ODE's process-global RNG (dRandSetSeed).
//    A quick_step trial therefore runs under quick_step_lock(), which serialises
//    quick-stepped trials and reseeds the RNG at the start of each trial.
//    dWorldStep uses no RNG and runs fully in parallel.
#include <mutex>

namespace walker {

void ensure_ode_thread();
std::mutex& quick_step_mutex();

}  // namespace walker
