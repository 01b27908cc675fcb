// sphCheckCase's work (OpenFOAM checkMesh's role): reads a case without running it and prints what a run of it
// will be: the particles, their spacing, the first time step and the steps to endTime, the speed of sound against
// the flow, the memory on the chosen backend, the disk the writes take and a run time from a short timed sample;
// then the warnings (caseio/CaseChecks.H) and the problems, the needs the machine cannot meet. A case sphMakeCase
// has not made yet is counted from system/sphMakeCaseDict without filling it, so that a spacing that would need
// more memory than there is is refused before anything is spent.
#pragma once
#include <string>
#include "caseio/CaseChecks.H"
#include "solver/Engine.H"

namespace sph {

struct CheckCaseOptions {
    std::string caseDir = ".";
    int sampleSteps = 500;        // the timed sample: at most this many steps,
    double sampleSeconds = 2;     // or as many as fit in this long (at least one)
};

// 0: the case can run (warnings or not); 1: it has problems. A bad dictionary is a FatalError as everywhere.
int runCheckCase(const CheckCaseOptions& options);

// What the kernel would give a new process without swapping: MemAvailable (Linux), else the free pages.
double hostAvailableBytes();

// The memory the engine will hold on `backend` for these counts against what there is now: the host's
// MemAvailable for cpu, the current device's free memory for cuda.
ResourceNeed memoryNeed(Backend backend, int precisionBytes, const PhysicsParameters& p, double fluid, double solid);

// The disk the writes from fromTime to endTime take, bytesPerWrite each, against the free space where the case is.
ResourceNeed diskNeed(const std::string& caseDir, double bytesPerWrite, const ControlSettings& control, double fromTime);

// What one write of a run's time directory takes: the particle file in the run's precision (exact) and the .vtp
// (about: vtkio/VtkWriter.H).
double bytesPerWrite(int dimension, int precisionBytes, double fluid, double solid, double bodies);

} // namespace sph
