#include "core/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "core/output_folder.hpp"
#include "core/output_rank.hpp"
#include "core/usage_error.hpp"

namespace walker {
namespace {

namespace fs = std::filesystem;

// A UsageError (exit 2): what stops the write is the path given or its device (not writable,
// full, failing), which the user fixes; the file at the path is left as it was.
[[noreturn]] void fail_write(const std::string& path, const std::string& what) {
  throw UsageError("cannot write " + path + ": " + what);
}

std::string errno_text() { return std::strerror(errno); }

}  // namespace

void write_text_atomic(const std::string& path, const std::string& text) {
  if (!this_process_writes()) return;  // an MPI worker rank: rank 0 writes
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  // Never a folder made here: a mistyped path must not create one somewhere (the commands
  // create their own output folder, and only inside an existing parent).
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) fail_write(path, "folder '" + dir.string() + "' does not exist");
  // rename() would replace whatever is there: a device node, a FIFO, a link. Only a regular file
  // may be replaced (checked again just before the rename).
  if (const std::string problem = output_file_problem(path); !problem.empty()) fail_write(path, "it " + problem);

  // The temporary lives in the target's directory, so rename() stays on one file
  // system and is atomic. The counter keeps two threads of one process apart.
  static std::atomic<unsigned> counter{0};
  const std::string tmp = path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) fail_write(path, "cannot create " + tmp + ": " + errno_text());

  auto abandon = [&](const std::string& what) {
    const std::string reason = what + ": " + errno_text();
    ::close(fd);
    ::unlink(tmp.c_str());
    fail_write(path, reason);
  };
  for (std::size_t written = 0; written < text.size();) {
    const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) abandon("write failed");
    written += static_cast<std::size_t>(n);
  }
  // fsync before rename: otherwise a power cut can leave the new name pointing at
  // an empty file.
  if (::fsync(fd) != 0) abandon("fsync failed");
  if (::close(fd) != 0) {
    const std::string reason = "close failed: " + errno_text();
    ::unlink(tmp.c_str());
    fail_write(path, reason);
  }
  if (const std::string problem = output_file_problem(path); !problem.empty()) {
    ::unlink(tmp.c_str());
    fail_write(path, "it " + problem);
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string reason = "rename from " + tmp + " failed: " + errno_text();
    ::unlink(tmp.c_str());
    fail_write(path, reason);
  }
  // Make the rename itself durable; best effort, the file is complete either way.
  const int dir_fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir_fd >= 0) {
    ::fsync(dir_fd);
    ::close(dir_fd);
  }
}

}  // namespace walker
