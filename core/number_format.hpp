#pragma once
// Numbers as text, in the three forms the workbench prints them.
#include <cstddef>
#include <string>

namespace walker {

// The shortest text that reads back to exactly v (std::to_chars): messages about inputs.
std::string shortest_text(double v);

// "%.<digits>g"; "–" for NaN and infinities: reports and tables.
std::string significant_text(double v, int digits = 3);

// "%.<decimals>f": figure axes and labels.
std::string fixed_text(double v, int decimals = 2);

// s with spaces appended up to `width` characters (help tables).
std::string padded_text(const std::string& s, std::size_t width);

}  // namespace walker
