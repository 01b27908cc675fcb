// Plain-text output shared by the utilities: numbers for logs, CSV files and messages, and whole files
// written so that a reader never sees half of one.
#pragma once
#include <string>

namespace sph {

// v in %g form with the given significant digits (8 for logs and tables; 17 round-trips a double).
std::string number(double v, int significantDigits = 8);

// Writes `text` to path.tmp and renames it over path; a failed write is a FatalError naming the path.
void writeTextFile(const std::string& path, const std::string& text);

} // namespace sph
