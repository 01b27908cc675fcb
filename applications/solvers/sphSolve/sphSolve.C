/*---------------------------------------------------------------------------*\
Application
    sphSolve

Description
    Weakly-compressible SPH solver (cubic-spline or Wendland kernel, continuity + momentum with
    artificial viscosity, Tait equation of state, repulsive boundary particles, RK2 with a CFL time
    step) on the CPU (OpenMP) or a CUDA GPU, chosen by controlDict's backend (auto picks CUDA when a
    device is present).

Usage
    sphSolve [-case dir] [-time t | -latestTime]
\*---------------------------------------------------------------------------*/
#include "caseio/ArgList.H"
#include "core/FatalError.H"
#include "solver/Run.H"

static int sphSolve(int argc, char** argv) {
    const sph::ArgList args(argc, argv,
                            "Weakly-compressible SPH solver: advances the particles of a case from its start time "
                            "to endTime, writing a time directory every writeInterval.",
                            {{"time", "t", "Start from time directory t (overrides startFrom in controlDict)"},
                             {"latestTime", "", "Start from the latest time directory"}});
    sph::SolveOptions options;
    options.caseDir = args.caseDir();
    options.commandLine = args.commandLine();
    if (args.found("time")) options.startTime = args.value("time");
    options.latestTime = args.found("latestTime");
    return sph::runSolve(options);
}

int main(int argc, char** argv) { return sph::runGuarded(sphSolve, argc, argv); }
