// sphSolve's work: read the case, pick the backend and the engine instantiation, run the time loop,
// write time directories at every writeInterval, log as OpenFOAM does, and stop cleanly on a signal.
#pragma once
#include <string>

namespace sph {

struct SolveOptions {
    std::string caseDir = ".";
    std::string commandLine;
    std::string startTime;   // -time: start from this time directory (overrides controlDict)
    bool latestTime = false; // -latestTime
    bool parallel = false;   // -parallel: one slab of a decomposed case per MPI rank (MpiSession running)
};

// Returns the exit code (0 on success, non-zero when stopped by a signal). Throws FatalError on bad input.
int runSolve(const SolveOptions& options);

} // namespace sph
