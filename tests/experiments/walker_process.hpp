#pragma once
// Runs the real walker binary (WALKER_BINARY, set by CMake for the experiments tests)
// and returns its exit code and its stdout and stderr together.
#include <array>
#include <cstdio>
#include <string>
#include <sys/wait.h>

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

}  // namespace walker::testing
