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

// A new, empty folder of its own under the temp dir (mkdtemp): concurrent test runs never share one.
inline std::filesystem::path fresh_dir(const std::string& name) {
  std::string templ = (std::filesystem::temp_directory_path() / ("walker_" + name + "_XXXXXX")).string();
  if (!::mkdtemp(templ.data())) throw std::runtime_error("mkdtemp failed for " + templ);
  return templ;
}

}  // namespace walker::testing
