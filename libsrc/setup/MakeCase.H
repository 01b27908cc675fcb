// sphMakeCase's work: the initial particles from system/sphMakeCaseDict. Fluid blocks are filled on a
// lattice at spacing dp with hydrostatic density (a block may carry a solitary wave instead of a flat top);
// walls (a tank), solids (obstacles standing in the fluid) and bodies get the layers of boundary particles the case's boundary kind asks for (system/sphSchemes; one layer on
// the surface for the repulsive walls, layers into the solid for dummy particles), with normals into the fluid
// (inward for walls, outward for solids and bodies); fluid within dp/2 of a solid or body is left out, and the generated geometry goes to constant/particleProperties. The dictionary is read and
// checked once (readCaseLayout); filling it (makeCase) and counting it without filling (estimateCase,
// for sphCheckCase) start from there.
#pragma once
#include <memory>
#include <string>
#include <vector>
#include <optional>
#include "boundaries/WallLayout.H"
#include "caseio/CaseState.H"
#include "post/SolitaryWave.H"
#include "setup/Shape.H"
#include "solver/Parameters.H"

namespace sph {

// What sphMakeCaseDict describes, read and checked: the parameters (dimension, spacings, domain, fluid
// properties, bodies' motion; not yet the still-water level and depth, which come from the fluid) and
// the shapes of the fluid blocks, walls and bodies, in the dictionary's order.
struct CaseLayout {
    struct Part {
        std::string name;
        std::unique_ptr<Shape> shape;
        std::vector<std::string> open;   // walls and bodies: the faces without particles
        // A fluid block's initial solitary wave (2D, along x): the block filled to the wave's surface, the
        // pressure hydrostatic below it and the wave's long-wave velocity (makeCase).
        std::optional<SolitaryWave> wave;
    };
    PhysicsParameters parameters;
    WallLayout wallLayout;   // the boundary kind's layers (parameters.solidSpacing is their spacing)
    std::vector<Part> fluid, walls, solids, bodies;
    std::string path;    // the dictionary, for messages
    int fluidLine = 0;   // where its `fluid` sub-dictionary opens
};

// dpOverride > 0 replaces the dictionary's dp. Throws FatalError (file, line, keyword) on bad input.
CaseLayout readCaseLayout(const std::string& caseDir, double dpOverride);

struct MadeCase {
    CaseState state;
    PhysicsParameters parameters;
    std::size_t wallParticles = 0, bodyParticles = 0;   // wallParticles: the walls' and the solids'
};

// Builds the particles (dpOverride > 0 replaces the dictionary's dp). Throws FatalError on bad input.
MadeCase makeCase(const std::string& caseDir, double dpOverride);

// The particles makeCase would make, counted from the layout without making them, so that a spacing that
// would need more memory than there is is found before it is spent. Counts are doubles: an absurd dp gives
// more particles than any integer type an engine uses.
struct CaseEstimate {
    PhysicsParameters parameters;   // as makeCase's, the still-water depth from the blocks' lattices
    // Per fluid block: its lattice points, before the bodies' cover is taken out (makeCase's count for a
    // box clear of the bodies).
    std::vector<std::pair<std::string, double>> fluidBlocks;
    double fluid = 0, wallParticles = 0, bodyParticles = 0;
};
CaseEstimate estimateCase(const std::string& caseDir, double dpOverride);

// Writes constant/particleProperties, 0/ (particle file and .vtp) and the .pvd series.
void writeInitialCase(const std::string& caseDir, const MadeCase& made);

} // namespace sph
