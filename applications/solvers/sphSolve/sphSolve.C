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
    sphSolve [-case dir] [-time t | -latestTime] [-parallel] [-writers N]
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
                             {"parallel", "", "Run one slab of a decomposed case per MPI rank (mpirun -np N)"},
                             {"writers", "N", "Time directories written at once beside the time loop (default: 1 on the "
                                              "CPU, a writer for each 4 host cores up to 4 on a GPU)"}});
    sph::SolveOptions options;
    options.caseDir = args.caseDir();
    options.commandLine = args.commandLine();
    if (args.found("time")) options.startTime = args.value("time");
    options.latestTime = args.found("latestTime");
    options.parallel = args.found("parallel");
    if (args.found("writers")) {
        const double writers = args.scalar("writers");
        if (!(writers >= 1 && writers <= 64) || writers != static_cast<int>(writers))
            throw sph::FatalError("option -writers: expected a whole number from 1 to 64, got '" + args.value("writers") + "'");
        options.writers = static_cast<int>(writers);
    }
    return sph::runSolve(options);
}

int main(int argc, char** argv) {
    // MPI starts only for -parallel: a serial run never touches it.
    bool parallel = false;
    for (int i = 1; i < argc; ++i) parallel = parallel || std::string_view(argv[i]) == "-parallel";
    return parallel ? sph::runGuardedOverMpi(sphSolve, argc, argv) : sph::runGuarded(sphSolve, argc, argv);
}
