#pragma once
// The walker subcommands. Each returns the process exit code: 0 success, 1 a run that
// failed, 2 a usage or config error (thrown as UsageError / ConfigError and mapped
// in main.cpp).
#include <string>
#include <vector>

namespace walker {

using Args = std::vector<std::string>;

struct Command {
  const char* name;
  const char* summary;
  int (*run)(const Args& args);
};

const std::vector<Command>& commands();

int cmd_stand(const Args& args);
int cmd_replay(const Args& args);
int cmd_physics_study(const Args& args);
int cmd_learn(const Args& args);
int cmd_run(const Args& args);
int cmd_view(const Args& args);
int cmd_export(const Args& args);
int cmd_reproduce(const Args& args);
int cmd_sweep(const Args& args);
int cmd_fidelity(const Args& args);
int cmd_findings(const Args& args);
int cmd_bench(const Args& args);
int cmd_optimize(const Args& args);
int cmd_scaling_laws(const Args& args);
int cmd_records(const Args& args);
int cmd_merge(const Args& args);

}  // namespace walker
