/*---------------------------------------------------------------------------*\
Application
    sphMakeCase

Description
    Builds the initial particles of a case from system/sphMakeCaseDict: fluid blocks on a lattice at
    spacing dp with hydrostatic density, one layer of repulsive boundary particles on walls and moving
    bodies. Writes constant/particleProperties, the 0/ time directory and the .pvd series.

Usage
    sphMakeCase [-case dir] [-dp spacing]
\*---------------------------------------------------------------------------*/
#include <iostream>
#include "caseio/ArgList.H"
#include "caseio/TimeDirectories.H"
#include "core/FatalError.H"
#include "setup/MakeCase.H"

static int sphMakeCase(int argc, char** argv) {
    const sph::ArgList args(argc, argv, "Builds the initial particles of a case from system/sphMakeCaseDict.",
                            {{"dp", "spacing", "Particle spacing, overriding dp in sphMakeCaseDict"}});
    const std::string caseDir = sph::checkCaseDir(args.caseDir());
    const double dp = args.found("dp") ? args.scalar("dp") : 0.0;
    if (args.found("dp") && !(dp > 0))
        throw sph::FatalError("-dp " + args.value("dp") + ": the particle spacing must be positive");
    const sph::MadeCase made = sph::makeCase(caseDir, dp);
    sph::writeInitialCase(caseDir, made);
    const auto& p = made.parameters;
    std::cout << "sphMakeCase: " << caseDir << "\n"
              << "  dimension " << p.dimension << ", dp = " << p.dp << ", h = " << p.h << ", mass = " << p.mass << "\n"
              << "  fluid particles : " << made.state.fluidCount() << "\n"
              << "  wall particles  : " << made.wallParticles << "\n"
              << "  body particles  : " << made.bodyParticles << "\n"
              << "  total           : " << made.state.fluidCount() + made.state.solidCount() << "\n"
              << "Wrote constant/particleProperties and 0/\n\nEnd\n";
    return 0;
}

int main(int argc, char** argv) { return sph::runGuarded(sphMakeCase, argc, argv); }
