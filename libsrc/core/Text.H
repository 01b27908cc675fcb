// Plain-text output shared by the utilities: numbers for logs, CSV files and messages, and whole files
// written so that a reader never sees half of one.
#pragma once
#include <string>

namespace sph {

// v in %g form with the given significant digits (8 for logs and tables; 17 round-trips a double).
std::string number(double v, int significantDigits = 8);

// A size in bytes as a log reads it: "812 B", "1.4 MiB", "23.1 GiB" (binary units, as free and df -h).
std::string byteSize(double bytes);

// A duration as a log reads it: "42.0 s", "12.5 min", "3.20 h" (an ETA, a run-time estimate).
std::string durationText(double seconds);

// Writes `text` to path.tmp and renames it over path; a failed write is a FatalError naming the path.
void writeTextFile(const std::string& path, const std::string& text);

} // namespace sph
