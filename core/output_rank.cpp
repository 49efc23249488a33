#include "core/output_rank.hpp"

#include <atomic>

namespace walker {
namespace {
std::atomic<bool> g_writes{true};
}

bool this_process_writes() { return g_writes.load(); }
void set_this_process_writes(bool writes) { g_writes.store(writes); }

}  // namespace walker
