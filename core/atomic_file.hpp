#pragma once
// Files that are never half-written: reports, tables, figures, gait files.
#include <string>

namespace walker {

// Writes text to `path` atomically: to "<path>.tmp.<pid>.<n>" in the same
// directory, flushed to disk (fsync), then renamed over `path`. Readers and a
// crash see the old file or the new one, never a mix. The parent folder must exist
// (a missing one is an error naming it: nothing is created), and `path` must be absent or a
// regular file: a folder, a symbolic link, a FIFO or a device there is refused, never replaced
// (core/output_folder.hpp). On failure (that, or a write error: ENOSPC, EIO...) removes the
// temporary file, leaves `path` untouched and throws UsageError naming `path` (exit 2).
// Does nothing on a process that does not write (an MPI worker rank, core/output_rank.hpp). (A process killed mid-write can leave a
// stray *.tmp.* file beside the target, never a half-written target.)
void write_text_atomic(const std::string& path, const std::string& text);

}  // namespace walker
