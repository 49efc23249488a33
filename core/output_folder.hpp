#pragma once
// Checks of output paths, made before any work so that a mistyped path costs nothing. Each
// throws UsageError naming the option.
//
// The rule for what may already be at an output path: nothing, or a regular file (which is then
// replaced whole, core/atomic_file.hpp). Anything else is refused, never replaced: a folder, a
// symbolic link (not followed: the link is the path's last part; folders on the way to it may be
// links), a FIFO, a socket, a character or block device.
#include <string>
#include <vector>

#include "core/usage_error.hpp"

namespace walker {

// Why nothing may be written at `path` ("is a symbolic link", "is a FIFO", ...), from lstat;
// "" when it is absent or a regular file.
std::string output_file_problem(const std::string& path);

// An output file: its folder must exist and be writable (a mistyped path is an error, never a
// folder created somewhere) and the path must be absent or a regular file (output_file_problem).
void require_output_file(const std::string& path, const std::string& option);

// A command's own output folder (`--out DIR`): it may be missing, but then its parent must
// exist; it must not be a file; it must be writable. Creates nothing: call it before any work,
// and make_out_folder() when there is something to write.
void require_out_folder(const std::string& dir, const std::string& option);

// A file the command writes inside its output folder `dir`: require_output_file, once `dir`
// exists (while it is still missing the file is too: the folder is made later, empty).
void require_output_file_in(const std::string& dir, const std::string& name, const std::string& option);

// A folder the command makes inside its output folder (figures/, replays/): absent, or a folder;
// nothing is checked while the output folder itself is still missing.
void require_out_subfolder(const std::string& dir, const std::string& option);

// Creates the output folder checked by require_out_folder (only the folder itself, never its
// parents) and returns dir.
const std::string& make_out_folder(const std::string& dir, const std::string& option);

// The same for a folder inside it (require_out_subfolder's).
void make_out_subfolder(const std::string& dir, const std::string& option);

// A path a command reads or writes, with the option that gave it.
struct NamedPath {
  std::string option;  // "--record", "the recording", ...
  std::string path;
};

// Refuses (naming both options) an output that is the same file as one of the inputs or as
// another output: the command would destroy what it reads, or keep only one of two outputs.
// Empty paths are skipped (an output not asked for).
void require_distinct_paths(const std::vector<NamedPath>& outputs, const std::vector<NamedPath>& inputs);

}  // namespace walker
