#pragma once
// Where the workbench finds its input data (the learned gait, the experiment specs, the copy of
// the thesis tables) without any path compiled into the binary. The data root is, in order:
//   1. $WALKER_DATA_DIR;
//   2. the current folder, when it is a checkout (it holds core/data/hoap2_gait.json);
//   3. the root the embedding program names (set_fallback_data_root: the Python module gives the
//      data beside its installed package, or the checkout its build folder was made from);
//   4. <folder of the walker binary>/../share/walker, where `cmake --install` puts the data.
// Input options default to paths relative to the data root ("core/data/hoap2_gait.json"); a
// path the user gives is taken as given (relative to the current folder) when it exists there.
// Outputs are never resolved: they go where the user says, relative to the current folder.
#include <string>

namespace walker {

// Throws std::runtime_error saying how to point the workbench at its data.
std::string data_root();

// Step 3 above ("" = none). Not thread-safe: call it before any trial runs.
void set_fallback_data_root(const std::string& root);

// `path` itself if it is absolute or exists relative to the current folder, else
// data_root() + "/" + path.
std::string resolve_data_path(const std::string& path);

// The thesis reference folder (the walk CSV, read-only): $WALKER_REFERENCE_DIR, else
// ../shared/reference beside the data root.
std::string reference_dir();

}  // namespace walker
