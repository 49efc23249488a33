#include "core/output_folder.hpp"

#include <unistd.h>

#include <filesystem>

namespace walker {

void require_writable_parent(const std::string& path, const std::string& option) {
  namespace fs = std::filesystem;
  if (path.empty()) throw UsageError(option + ": empty path");
  const fs::path p(path);
  const fs::path parent = p.has_parent_path() ? p.parent_path() : fs::path(".");
  std::error_code ec;
  if (fs::is_directory(p, ec)) throw UsageError(option + ": '" + path + "' is a folder, not a file");
  if (!fs::is_directory(parent, ec)) throw UsageError(option + ": folder '" + parent.string() + "' does not exist");
  if (::access(parent.c_str(), W_OK) != 0) throw UsageError(option + ": folder '" + parent.string() + "' is not writable");
}

void require_out_folder(const std::string& dir, const std::string& option) {
  namespace fs = std::filesystem;
  if (dir.empty()) throw UsageError(option + ": empty path");
  std::error_code ec;
  // One stat: under MPI, rank 0 may create the folder between two separate checks of a worker.
  const fs::file_status st = fs::status(dir, ec);
  if (fs::is_directory(st)) {
    if (::access(dir.c_str(), W_OK) != 0) throw UsageError(option + ": folder '" + dir + "' is not writable");
    return;
  }
  if (fs::exists(st)) throw UsageError(option + ": '" + dir + "' exists and is not a folder");
  const fs::path p(dir);
  const fs::path parent = p.has_parent_path() ? p.parent_path() : fs::path(".");
  if (!fs::is_directory(parent, ec)) throw UsageError(option + ": folder '" + parent.string() + "' does not exist");
  if (::access(parent.c_str(), W_OK) != 0) throw UsageError(option + ": folder '" + parent.string() + "' is not writable");
}

const std::string& make_out_folder(const std::string& dir, const std::string& option) {
  require_out_folder(dir, option);
  std::error_code ec;
  std::filesystem::create_directory(dir, ec);
  if (ec) throw UsageError(option + ": cannot create folder '" + dir + "': " + ec.message());
  return dir;
}

}  // namespace walker
