#include "core/data_paths.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace walker {

namespace fs = std::filesystem;

namespace {

constexpr const char* kMarker = "core/data/hoap2_gait.json";

bool has_data(const fs::path& root) {
  std::error_code ec;
  return fs::exists(root / kMarker, ec);
}

std::string executable_dir() {
  char buf[4096];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return "";
  buf[n] = '\0';
  return fs::path(buf).parent_path().string();
}

std::string& fallback_data_root() {
  static std::string root;
  return root;
}

}  // namespace

void set_fallback_data_root(const std::string& root) { fallback_data_root() = root; }

std::string data_root() {
  if (const char* env = std::getenv("WALKER_DATA_DIR"); env && *env) {
    if (!has_data(env))
      throw std::runtime_error(std::string("WALKER_DATA_DIR='") + env + "' holds no " + kMarker);
    return env;
  }
  if (has_data(".")) return ".";
  if (!fallback_data_root().empty() && has_data(fallback_data_root())) return fallback_data_root();
  const std::string exe = executable_dir();
  if (!exe.empty()) {
    const fs::path installed = fs::path(exe) / ".." / "share" / "walker";
    if (has_data(installed)) return installed.lexically_normal().string();
  }
  throw std::runtime_error(std::string("cannot find the walker data (") + kMarker +
                           "): run from the checkout, install with cmake --install, or set WALKER_DATA_DIR");
}

std::string resolve_data_path(const std::string& path) {
  std::error_code ec;
  if (path.empty() || fs::path(path).is_absolute() || fs::exists(path, ec)) return path;
  return (fs::path(data_root()) / path).string();
}

std::string reference_dir() {
  if (const char* env = std::getenv("WALKER_REFERENCE_DIR"); env && *env) return env;
  std::string root = ".";
  try {
    root = data_root();
  } catch (const std::runtime_error&) {
  }
  return (fs::path(root) / ".." / "shared" / "reference").lexically_normal().string();
}

}  // namespace walker
