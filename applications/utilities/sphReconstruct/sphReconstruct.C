/*---------------------------------------------------------------------------*\
Application
    sphReconstruct

Description
    Joins the processor<N>/<time>/ folders of a decomposed run into <case>/<time>/ (fluid in id order),
    as reconstructPar does, and rewrites <case>/<case>.pvd. Every processor folder must hold each
    selected time; nothing is written otherwise.

Usage
    sphReconstruct [-case dir] [-time t[,t2...] | -latestTime]
\*---------------------------------------------------------------------------*/
#include <iostream>
#include "caseio/ArgList.H"
#include "caseio/TimeDirectories.H"
#include "core/FatalError.H"
#include "parallel/SlabDecomposition.H"

static int sphReconstruct(int argc, char** argv) {
    const sph::ArgList args(argc, argv, "Joins a decomposed run's processor<N>/ time directories into the case.",
                            sph::ArgList::timeOptions());
    const std::string caseDir = sph::checkCaseDir(args.caseDir());
    std::cout << "sphReconstruct: " << caseDir << "\n";
    sph::reconstructCase(caseDir, args.found("time") ? args.value("time") : "", args.found("latestTime"), std::cout);
    std::cout << "\nEnd\n";
    return 0;
}

int main(int argc, char** argv) { return sph::runGuarded(sphReconstruct, argc, argv); }
