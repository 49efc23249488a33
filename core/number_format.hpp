#pragma once
// Numbers as text, in the three forms the workbench prints them, and the one form it reads.
#include <cstddef>
#include <string>

namespace walker {

// The shortest text that reads back to exactly v (std::to_chars): messages about inputs.
std::string shortest_text(double v);

// "%.<digits>g"; "–" for NaN and infinities: reports and tables.
std::string significant_text(double v, int digits = 3);

// "%.<decimals>f": figure axes and labels.
std::string fixed_text(double v, int decimals = 2);

// Reads a decimal number, the whole text: [+-] digits [. digits] [e [+-] digits] (or .5). No
// spaces, no hex floats (0x1.2p0), no inf or nan, nothing after it: what strtod accepts beyond
// that is a typo more often than a number. False (value untouched) when it is not one, or when
// it overflows to infinity.
bool parse_decimal(const std::string& text, double& value);

// s with spaces appended up to `width` characters (help tables).
std::string padded_text(const std::string& s, std::size_t width);

}  // namespace walker
