// walker: the command line of the workbench. `walker --help` lists the subcommands.
#include <iostream>
#include <string>

#include "core/config_reader.hpp"
#include "experiments/cli_args.hpp"
#include "experiments/commands.hpp"
#include "experiments/resume_command.hpp"
#include "search/interrupt.hpp"
#include "search/invocation.hpp"
#include "search/shard.hpp"

int main(int argc, char** argv) {
  using namespace walker;
  const std::string name = argc > 1 ? argv[1] : "--help";
  if (name == "--help" || name == "-h" || name == "help") {
    std::cout << "usage: walker <command> [options]   (walker <command> --help for its options)\n\ncommands:\n";
    for (const auto& c : commands()) std::cout << "  " << c.name << std::string(16 - std::string(c.name).size(), ' ') << c.summary << "\n";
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
    try {
      return c.run(args);
    } catch (const Interrupted&) {
      // Exit code 130 = 128 + SIGINT, what a shell reports for a Ctrl-C'd command.
      announce_interrupt();
      std::cerr << "walker " << name << ": stopped by "
                << (interrupt_signal() == 15 ? "SIGTERM" : "SIGINT")
                << (resume_command().empty() ? "; this command keeps no checkpoint: run it again to start over\n"
                                             : "; resume with:\n  " + resume_command() + "\n");
      return 130;
    } catch (const ShardDone& d) {
      std::cout << "shard " << d.shard.text() << ": " << d.slice_rows << " of " << d.all_rows << " trials ("
                << d.evaluated << " run now, " << d.resumed << " resumed) are in " << d.checkpoint
                << "\nwhen every shard is done: walker merge <the " << d.shard.count
                << " shards' checkpoints> --out DIR\n";
      return 0;
    } catch (const UsageError& e) {
      std::cerr << "walker " << name << ": " << e.what() << "\n";
      return 2;
    } catch (const ConfigError& e) {
      std::cerr << "walker " << name << ": " << e.what() << "\n";
      return 2;
    } catch (const std::exception& e) {
      std::cerr << "walker " << name << ": error: " << e.what() << "\n";
      return 1;
    }
  }
  std::cerr << "walker: unknown command '" << name << "' (walker --help lists them)\n";
  return 2;
}
