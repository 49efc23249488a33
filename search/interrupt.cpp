#include "search/interrupt.hpp"

#include <signal.h>

#include <csignal>

#include <atomic>
#include <iostream>
#include <string>

namespace walker {
namespace {

// sig_atomic_t is what a handler may write; the loops read it through interrupt_requested().
volatile std::sig_atomic_t g_signal = 0;
std::atomic<bool> g_requested{false};
std::atomic<bool> g_announced{false};
std::string g_resume_command;

extern "C" void on_stop_signal(int sig) { g_signal = sig; }

}  // namespace

void install_interrupt_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  // SA_RESTART: a checkpoint write() is not cut short by the signal.
  sa.sa_flags = SA_RESTART | SA_RESETHAND;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

bool interrupt_requested() { return g_signal != 0 || g_requested.load(); }
int interrupt_signal() { return static_cast<int>(g_signal); }
void announce_interrupt(bool with_resume) {
  if (g_announced.exchange(true)) return;
  const int sig = interrupt_signal();
  std::cerr << "\nwalker: " << (sig == SIGTERM ? "SIGTERM" : sig == SIGINT ? "SIGINT" : "interrupt")
            << ": handing out no more trials; finishing the ones in progress (a second Ctrl-C kills at once)\n";
  if (with_resume && !g_resume_command.empty()) std::cerr << "walker: finished trials stay in the checkpoint; continue with:\n  " << g_resume_command << "\n";
  std::cerr.flush();
}

void set_resume_command(const std::string& command) { g_resume_command = command; }
const std::string& resume_command() { return g_resume_command; }

void request_interrupt() { g_requested.store(true); }
void clear_interrupt() {
  g_signal = 0;
  g_requested.store(false);
  g_announced.store(false);
}

}  // namespace walker
