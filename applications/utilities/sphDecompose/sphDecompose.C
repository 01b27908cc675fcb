/*---------------------------------------------------------------------------*\
Application
    sphDecompose

Description
    Splits a case into slabs along x for a decomposed run (mpirun -np N sphSolve -parallel), as
    decomposePar does: system/decomposeParDict gives numberOfSubdomains and the method (slabs: equal
    fluid counts, or cuts given by hand). Writes processor<N>/<time>/ (the fluid the slab owns, and
    every wall and body particle) and processor<N>/constant/decomposition (the slab edges).

Usage
    sphDecompose [-case dir] [-time t | -latestTime] [-force]
\*---------------------------------------------------------------------------*/
#include <iostream>
#include "caseio/ArgList.H"
#include "caseio/TimeDirectories.H"
#include "core/FatalError.H"
#include "parallel/SlabDecomposition.H"

static int sphDecompose(int argc, char** argv) {
    std::vector<sph::OptionSpec> options = sph::ArgList::timeOptions();
    options.push_back({"force", "", "Replace existing processor folders"});
    const sph::ArgList args(argc, argv, "Splits a case into processor<N>/ slabs for sphSolve -parallel.", options);
    const std::string caseDir = sph::checkCaseDir(args.caseDir());
    // The start of a run by default: the first time directory (as decomposePar, which takes startTime).
    const auto times = sph::selectTimes(caseDir, args.found("time") ? args.value("time") : "", args.found("latestTime"));
    if (times.size() != 1 && (args.found("time") || args.found("latestTime")))
        throw sph::FatalError("sphDecompose decomposes one time; -time named " + std::to_string(times.size()));
    std::cout << "sphDecompose: " << caseDir << ", time " << times.front().name << "\n";
    sph::decomposeCase(caseDir, times.front(), args.found("force"), std::cout);
    std::cout << "\nEnd\n";
    return 0;
}

int main(int argc, char** argv) { return sph::runGuarded(sphDecompose, argc, argv); }
