#pragma once
// The report section of issue 7: the records against the thesis (results/records.json), the
// speed-parameter scaling-law exponents against the thesis's scheme and the held-out check
// (results/scaling_laws.json). Either file may be missing: its part then says so.
#include <string>

namespace walker {

// Markdown, starting with a "## " heading; the caller puts it into REPORT.md.
std::string render_records_section(const std::string& results_dir);

}  // namespace walker
