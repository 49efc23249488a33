#pragma once
// Numbers as text, in the three forms the workbench prints them.
#include <string>

namespace walker {

// The shortest text that reads back to exactly v (std::to_chars): messages about inputs.
std::string shortest_text(double v);

// "%.<digits>g"; "–" for NaN and infinities: reports and tables.
std::string significant_text(double v, int digits = 3);

// "%.<decimals>f": figure axes and labels.
std::string fixed_text(double v, int decimals = 2);

}  // namespace walker
