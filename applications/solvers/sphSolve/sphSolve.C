/*---------------------------------------------------------------------------*\
Application
    sphSolve

Description
    Weakly-compressible SPH solver (cubic-spline or Wendland kernel, continuity + momentum with
    artificial viscosity, Tait equation of state, repulsive boundary particles, RK2 with a CFL time
    step) on the CPU (OpenMP) or a CUDA GPU, chosen by controlDict's backend (auto picks CUDA when a
    device is present).

    With -parallel, one MPI rank a slab of a case split by sphDecompose (mpirun -np N sphSolve -parallel);
    each rank writes processor<rank>/<time>/, sphReconstruct joins them.

Usage
    sphSolve [-case dir] [-time t | -latestTime] [-parallel]
\*---------------------------------------------------------------------------*/
#include "caseio/ArgList.H"
#include "core/FatalError.H"
#include "parallel/SlabPartition.H"
#include "solver/Run.H"
#include <string_view>

static int sphSolve(int argc, char** argv) {
    const sph::ArgList args(argc, argv,
                            "Weakly-compressible SPH solver: advances the particles of a case from its start time "
                            "to endTime, writing a time directory every writeInterval.",
                            {{"time", "t", "Start from time directory t (overrides startFrom in controlDict)"},
                             {"latestTime", "", "Start from the latest time directory"},
                             {"parallel", "", "Run one slab of a decomposed case per MPI rank (mpirun -np N)"}});
    sph::SolveOptions options;
    options.caseDir = args.caseDir();
    options.commandLine = args.commandLine();
    if (args.found("time")) options.startTime = args.value("time");
    options.latestTime = args.found("latestTime");
    options.parallel = args.found("parallel");
    return sph::runSolve(options);
}

int main(int argc, char** argv) {
    // MPI starts only for -parallel: a serial run never touches it.
    bool parallel = false;
    for (int i = 1; i < argc; ++i) parallel = parallel || std::string_view(argv[i]) == "-parallel";
    return parallel ? sph::runGuardedOverMpi(sphSolve, argc, argv) : sph::runGuarded(sphSolve, argc, argv);
}
