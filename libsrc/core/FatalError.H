// One error type for every user-facing failure. The message is printed after a fixed, greppable prefix
// ("--> SPH FATAL ERROR") by the applications; it names the file, line and keyword where there is one.
#pragma once
#include <stdexcept>
#include <string>

namespace sph {

class FatalError : public std::runtime_error {
public:
    explicit FatalError(const std::string& message) : std::runtime_error(message) {}
};

// "file:line: " prefix used by every message that points into an input file (line <= 0: no line).
std::string where(const std::string& file, int line);

// Runs an application body, prints FatalError (and any std::exception) with the fixed prefix, and
// turns it into a non-zero exit code. Used by every main().
int runGuarded(int (*body)(int, char**), int argc, char** argv);

inline const char* fatalPrefix() { return "--> SPH FATAL ERROR"; }

} // namespace sph
