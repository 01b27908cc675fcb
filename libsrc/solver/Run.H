// sphSolve's work: read the case, pick the backend and the engine instantiation, run the time loop,
// write time directories at every writeInterval, log as OpenFOAM does, and stop cleanly on a signal.
#pragma once
#include <string>
#include "solver/Engine.H"

namespace sph {

struct SolveOptions {
    std::string caseDir = ".";
    std::string commandLine;
    std::string startTime;   // -time: start from this time directory (overrides controlDict)
    bool latestTime = false; // -latestTime
    bool parallel = false;   // -parallel: one slab of a decomposed case per MPI rank (MpiSession running)
    int writers = 0;         // -writers: time directories written at once beside the loop (0: writersBeside's choice)
};

// How many time directories a serial run writes at once beside its loop, each from its own copy of the state
// (stateBytes). On a GPU the host's cores are idle but the loop's, and one writer fell behind the steps: a tutorial's
// time directory (the .vtp's compression) took 67-138 ms on the GPU machine against 39-92 ms of Verlet steps between
// two writes (NOTES "Time directories side by side"): a writer for each 4 cores, up to 4. A CPU run's cores are its
// loop's: one. Never more copies than a quarter of availableBytes holds.
int writersBeside(Backend backend, int cores, double availableBytes, double stateBytes);

// Returns the exit code (0 on success, non-zero when stopped by a signal). Throws FatalError on bad input.
int runSolve(const SolveOptions& options);

} // namespace sph
