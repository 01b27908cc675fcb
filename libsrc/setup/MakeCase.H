// sphMakeCase's work: the initial particles from system/sphMakeCaseDict. Fluid blocks are filled on a
// lattice at spacing dp with hydrostatic density, walls and bodies get one layer of boundary particles
// with normals (into the fluid for walls, out of the body for bodies), fluid overlapping a body is
// removed, and the generated geometry goes to constant/particleProperties.
#pragma once
#include <string>
#include "caseio/CaseState.H"
#include "solver/Parameters.H"

namespace sph {

struct MadeCase {
    CaseState state;
    PhysicsParameters parameters;
    std::size_t wallParticles = 0, bodyParticles = 0;
};

// Builds the particles (dpOverride > 0 replaces the dictionary's dp). Throws FatalError on bad input.
MadeCase makeCase(const std::string& caseDir, double dpOverride);

// Writes constant/particleProperties, 0/ (particle file and .vtp) and the .pvd series.
void writeInitialCase(const std::string& caseDir, const MadeCase& made);

} // namespace sph
