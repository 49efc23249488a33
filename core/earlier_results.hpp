#pragma once
// The results of an earlier run in a command's output folder, which a new run would replace: a
// finished --out is refused unless --force, so that no result is overwritten silently (a
// --quick run over a full one least of all: quick tables mark themselves "quick": true).
#include <string>
#include <vector>

namespace walker {

// What the result file at `path` says it is: "quick": true or false at its top level or in its
// "settings" (1 quick, 0 full); -1 when it says neither (not such JSON, REPORT.md, a figure).
int result_quick_marker(const std::string& path);

// Throws UsageError naming `option` and the first of `paths` that exists, unless `force`: the
// message says when it is a full result (marked "quick": false) that this quick run would replace. Call it before any
// work, with every file the run writes that holds a result (tables, reports).
void require_no_earlier_results(const std::vector<std::string>& paths, bool force, bool quick, const std::string& option);

}  // namespace walker
