#pragma once
// Ctrl-C for batch runs: SIGINT/SIGTERM only set a flag (async-signal-safe); the
// evaluation loops (parallel_evaluate) stop handing out rows when they see it, let
// the rows in progress finish and reach the checkpoint, then throw Interrupted,
// which main() turns into a resume hint and exit code 130.
#include <string>

namespace walker {

// Installs the handlers (once per process). A second signal of the same kind gets
// the default action (SA_RESETHAND): a second Ctrl-C kills at once.
void install_interrupt_handlers();

// True once SIGINT or SIGTERM arrived (or request_interrupt was called).
bool interrupt_requested();
// The signal that arrived (SIGINT, SIGTERM), 0 when none or requested by code.
int interrupt_signal();

// Says once, on stderr, that the run is stopping (called by the loops when they first see
// the flag). with_resume also prints the resume command at once: under a launcher (mpirun)
// that kills the process soon after, that may be the only chance.
void announce_interrupt(bool with_resume = false);
// The command that continues the run (main sets it; "" = the command keeps no checkpoint).
void set_resume_command(const std::string& command);
const std::string& resume_command();

// For tests: behave as if a signal had arrived / clear the flag.
void request_interrupt();
void clear_interrupt();

// Thrown by the evaluation loops after an interrupt, once the rows in progress are done.
// Deliberately not a std::exception: handlers that turn errors into results
// (catch (const std::exception&)) must let it through.
struct Interrupted {};

}  // namespace walker
