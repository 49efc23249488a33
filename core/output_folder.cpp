#include "core/output_folder.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>

namespace walker {

namespace {

namespace fs = std::filesystem;

fs::path output_parent_of(const std::string& path) {
  const fs::path p(path);
  return p.has_parent_path() ? p.parent_path() : fs::path(".");
}

// The same file: one inode when both exist, else the same absolute, normalised path.
bool same_output_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  const fs::path ca = fs::weakly_canonical(fs::absolute(a, ec), ec);
  const fs::path cb = fs::weakly_canonical(fs::absolute(b, ec), ec);
  return ca.lexically_normal() == cb.lexically_normal();
}

}  // namespace

std::string output_file_problem(const std::string& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) return "";  // absent (or unreachable: the parent check says why)
  if (S_ISREG(st.st_mode)) return "";
  if (S_ISLNK(st.st_mode)) return "is a symbolic link (an output is never written through a link; give the file itself)";
  if (S_ISDIR(st.st_mode)) return "is a folder, not a file";
  if (S_ISFIFO(st.st_mode)) return "is a FIFO (an output is a regular file or absent)";
  if (S_ISSOCK(st.st_mode)) return "is a socket (an output is a regular file or absent)";
  if (S_ISCHR(st.st_mode)) return "is a character device (an output is a regular file or absent)";
  if (S_ISBLK(st.st_mode)) return "is a block device (an output is a regular file or absent)";
  return "is not a regular file";
}

void require_output_file(const std::string& path, const std::string& option) {
  if (path.empty()) throw UsageError(option + ": empty path");
  const std::string problem = output_file_problem(path);
  if (!problem.empty()) throw UsageError(option + ": '" + path + "' " + problem);
  const fs::path parent = output_parent_of(path);
  std::error_code ec;
  if (!fs::is_directory(parent, ec)) throw UsageError(option + ": folder '" + parent.string() + "' does not exist");
  if (::access(parent.c_str(), W_OK) != 0) throw UsageError(option + ": folder '" + parent.string() + "' is not writable");
}

void require_out_folder(const std::string& dir, const std::string& option) {
  if (dir.empty()) throw UsageError(option + ": empty path");
  std::error_code ec;
  // One stat: under MPI, rank 0 may create the folder between two separate checks of a worker.
  const fs::file_status st = fs::status(dir, ec);
  if (fs::is_directory(st)) {
    if (::access(dir.c_str(), W_OK) != 0) throw UsageError(option + ": folder '" + dir + "' is not writable");
    return;
  }
  if (fs::exists(st)) throw UsageError(option + ": '" + dir + "' exists and is not a folder");
  if (fs::is_symlink(fs::symlink_status(dir, ec))) throw UsageError(option + ": '" + dir + "' is a symbolic link to nothing");
  const fs::path parent = output_parent_of(dir);
  if (!fs::is_directory(parent, ec)) throw UsageError(option + ": folder '" + parent.string() + "' does not exist");
  if (::access(parent.c_str(), W_OK) != 0) throw UsageError(option + ": folder '" + parent.string() + "' is not writable");
}

void require_output_file_in(const std::string& dir, const std::string& name, const std::string& option) {
  std::error_code ec;
  if (fs::is_directory(dir, ec)) require_output_file(dir + "/" + name, option);
}

void require_out_subfolder(const std::string& dir, const std::string& option) {
  std::error_code ec;
  if (!fs::is_directory(output_parent_of(dir), ec)) return;  // the output folder is made later, empty
  const fs::file_status st = fs::status(dir, ec);
  if (fs::is_directory(st)) {
    if (::access(dir.c_str(), W_OK) != 0) throw UsageError(option + ": folder '" + dir + "' is not writable");
    return;
  }
  if (fs::exists(fs::symlink_status(dir, ec))) throw UsageError(option + ": '" + dir + "' exists and is not a folder");
}

const std::string& make_out_folder(const std::string& dir, const std::string& option) {
  require_out_folder(dir, option);
  std::error_code ec;
  fs::create_directory(dir, ec);
  if (ec) throw UsageError(option + ": cannot create folder '" + dir + "': " + ec.message());
  return dir;
}

void make_out_subfolder(const std::string& dir, const std::string& option) {
  require_out_subfolder(dir, option);
  std::error_code ec;
  fs::create_directory(dir, ec);
  if (ec) throw UsageError(option + ": cannot create folder '" + dir + "': " + ec.message());
}

void require_distinct_paths(const std::vector<NamedPath>& outputs, const std::vector<NamedPath>& inputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const NamedPath& o = outputs[i];
    if (o.path.empty()) continue;
    for (const NamedPath& in : inputs)
      if (!in.path.empty() && same_output_file(o.path, in.path))
        throw UsageError(o.option + ": '" + o.path + "' is also " + in.option + " ('" + in.path +
                         "'): the output would replace what the command reads");
    for (std::size_t k = i + 1; k < outputs.size(); ++k)
      if (!outputs[k].path.empty() && same_output_file(o.path, outputs[k].path))
        throw UsageError(o.option + " and " + outputs[k].option + " name the same file ('" + o.path + "', '" +
                         outputs[k].path + "'): one would replace the other");
  }
}

}  // namespace walker
