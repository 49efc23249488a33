#pragma once
// Runs the real walker binary (WALKER_BINARY, set by CMake for the experiments tests)
// and returns its exit code and its stdout and stderr together.
#include <stdlib.h>

#include <array>
#include <filesystem>
#include <stdexcept>
#include <cstdio>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace walker::testing {

struct Outcome {
  int code;
  std::string output;
};

inline Outcome run_walker(const std::string& args) {
  FILE* p = popen((std::string(WALKER_BINARY) + " " + args + " 2>&1").c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  while (size_t n = fread(buf.data(), 1, buf.size(), p)) out.append(buf.data(), n);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

// Starts the walker binary in the background with stdout and stderr going to `log`;
// returns its pid (the process itself, not a shell).
inline pid_t start_walker(const std::string& args, const std::string& log) {
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    const std::string cmd = "exec " + std::string(WALKER_BINARY) + " " + args + " >" + log + " 2>&1";
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

// Waits for a process from start_walker: its exit code, or 128 + the signal that killed it.
inline int wait_walker(pid_t pid) {
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// A new, empty folder of its own under the temp dir (mkdtemp): concurrent test runs never share one.
inline std::filesystem::path fresh_dir(const std::string& name) {
  std::string templ = (std::filesystem::temp_directory_path() / ("walker_" + name + "_XXXXXX")).string();
  if (!::mkdtemp(templ.data())) throw std::runtime_error("mkdtemp failed for " + templ);
  return templ;
}

}  // namespace walker::testing
