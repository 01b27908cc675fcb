/*---------------------------------------------------------------------------*\
Application
    sphCheckCase

Description
    Checks a case before a run, as checkMesh checks a mesh: reads it without running it and prints the
    particle counts (per fluid block of system/sphMakeCaseDict, fluid, walls, bodies), dp, h, mass, the
    first time step and the steps and writes to endTime, the speed of sound against 10 x the largest
    expected speed (sqrt(2 g H) of the fluid's height, the bodies' top speeds), the memory the engine
    needs on the chosen backend, the disk the writes take, and a run time extrapolated from a short timed
    sample. Then a warning for each absurd or risky value and "Case OK.", or the problems and a non-zero
    exit when the case cannot run (memory or disk exceeded, no fluid, a failing sample). A case that
    sphMakeCase has not made yet (no time directory) is counted from system/sphMakeCaseDict without
    filling it, and has no timed sample.

Usage
    sphCheckCase [-case dir]
\*---------------------------------------------------------------------------*/
#include "caseio/ArgList.H"
#include "core/FatalError.H"
#include "solver/CaseCheck.H"

static int sphCheckCase(int argc, char** argv) {
    const sph::ArgList args(argc, argv,
                            "Checks a case before a run: particle counts, time step, speed of sound, memory, disk and "
                            "run time, with warnings; exits non-zero when the case cannot run.",
                            {});
    sph::CheckCaseOptions options;
    options.caseDir = args.caseDir();
    return sph::runCheckCase(options);
}

int main(int argc, char** argv) { return sph::runGuarded(sphCheckCase, argc, argv); }
