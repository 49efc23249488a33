#pragma once
// Checks of output paths, made before any work so that a mistyped path costs nothing. Each
// throws UsageError naming the option.
#include <string>

#include "core/usage_error.hpp"

namespace walker {

// An output file's folder must exist: a mistyped path is an error, never a folder created
// somewhere.
void require_writable_parent(const std::string& path, const std::string& option);

// A command's own output folder (`--out DIR`): it may be missing, but then its parent must
// exist; it must not be a file; it must be writable. Creates nothing: call it before any work,
// and make_out_folder() when there is something to write.
void require_out_folder(const std::string& dir, const std::string& option);

// Creates the output folder checked by require_out_folder (only the folder itself, never its
// parents) and returns dir.
const std::string& make_out_folder(const std::string& dir, const std::string& option);

}  // namespace walker
