// walker: the command line of the workbench. `walker --help` lists the subcommands.
#include <iostream>
#include <string>

#include "core/config_reader.hpp"
#include "experiments/cli/cli_args.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/cli/resume_command.hpp"
#include "search/distributed.hpp"
#include "search/interrupt.hpp"
#include "search/invocation.hpp"
#include "search/shard.hpp"

namespace {

// A failed run. Under mpirun the other ranks may be waiting for this one inside a collective
// evaluation, so every rank is ended (MPI_Abort) with the code; a worker rank's message
// names its rank (rank 0's needs no prefix: it is the run's voice).
int failed(const std::string& name, const std::string& message, int code) {
  using namespace walker;
  if (distributed_active() && process_rank() > 0) distributed_restore_stderr();
  const std::string who = distributed_active() && process_rank() > 0 ? " (rank " + std::to_string(process_rank()) + ")" : "";
  std::cerr << "walker " << name << who << ": " << message << std::endl;
  if (distributed_active()) distributed_abort(code);
  return code;
}

int run_command(const walker::Command& c, const std::string& name, const walker::Args& args) {
  using namespace walker;
  try {
    if (distributed_active() && name == "fidelity")
      throw UsageError("does not run under mpirun yet (its stages keep files of their own); run it locally");
    return c.run(args);
  } catch (const Interrupted&) {
    // Exit code 130 = 128 + SIGINT, what a shell reports for a Ctrl-C'd command.
    announce_interrupt();
    std::cerr << "walker " << name << ": stopped by " << (interrupt_signal() == 15 ? "SIGTERM" : "SIGINT")
              << (resume_command().empty() ? "; this command keeps no checkpoint: run it again to start over\n"
                                           : "; resume with:\n  " + resume_command() + "\n");
    return 130;
  } catch (const ShardDone& d) {
    std::cout << "shard " << d.shard.text() << ": " << d.slice_rows << " of " << d.all_rows << " trials ("
              << d.evaluated << " run now, " << d.resumed << " resumed) are in " << d.checkpoint
              << "\nwhen every shard is done: walker merge <the " << d.shard.count << " shards' checkpoints> --out DIR\n";
    return 0;
  } catch (const UsageError& e) {
    return failed(name, e.what(), 2);
  } catch (const ConfigError& e) {
    return failed(name, e.what(), 2);
  } catch (const std::exception& e) {
    return failed(name, std::string("error: ") + e.what(), 1);
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace walker;
  distributed_init(&argc, &argv);  // MPI builds under mpirun; nothing otherwise
  const std::string name = argc > 1 ? argv[1] : "--help";
  if (name == "--help" || name == "-h" || name == "help") {
    std::cout << "usage: walker <command> [options]   (walker <command> --help for its options)\n\ncommands:\n";
    for (const auto& c : commands()) std::cout << "  " << c.name << std::string(16 - std::string(c.name).size(), ' ') << c.summary << "\n";
    distributed_finalize();
    return argc > 1 ? 0 : 2;
  }
  for (const auto& c : commands()) {
    if (name != c.name) continue;
    const Args args(argv + 2, argv + argc);
    install_interrupt_handlers();
    set_resume_command(resume_command_line(name, args));
    std::vector<std::string> command = {name};
    command.insert(command.end(), args.begin(), args.end());
    set_invocation(command);
    const int code = run_command(c, name, args);
    distributed_finalize();
    return code;
  }
  std::cerr << "walker: unknown command '" << name << "' (walker --help lists them)\n";
  distributed_finalize();
  return 2;
}
