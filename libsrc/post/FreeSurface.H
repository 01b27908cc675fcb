// Fast free-surface detection of Marrone et al. (2010), seed section 4.1 (Eq. 14).
//
// Step 1: lambda, the smallest eigenvalue of the renormalisation matrix
//     L_i = B_i^-1 = sum_j grad_i W_ij (x) (x_j - x_i) V_j,
// is about 1 inside the fluid, about 0.5 at a flat free surface and tends to 0 for an isolated particle.
// lambda <= lambdaSurface: on the surface; lambda > lambdaInterior: inside.
// Step 2, for the particles in between: the local normal n_i = -B_i sum_j grad_i W_ij V_j (normalised:
// the renormalised gradient of the colour function points into the fluid, n outward), and the
// "umbrella" scan region of Marrone's Fig. 3 on the outer side of i, with T = x_i + h n_i:
//     r_ji >= sqrt(2) h:  |x_j - x_T| < h
//     r_ji <  sqrt(2) h:  2D: |n.(x_j - x_T)| + |tau.(x_j - x_T)| < h   (the paper's square)
//                         3D: angle(x_j - x_i, n) < pi/4              (the paper's cone)
// i is on the surface unless some neighbour j lies in it. Within r < sqrt(2) h the 2D square is exactly
// the 45-degree wedge around n, so the 3D cone is the same region turned about n.
//
// Only fluid particles are classified. Boundary (wall and body) particles are neighbours both in L and
// in the scan region, because they stand for the wall: fluid against a wall is not a free surface.
// A boundary particle's volume is solidSpacing^(dim-1) dp, the patch of wall it covers times one
// particle spacing of thickness (the single layer of the Monaghan-Kos wall).
#pragma once
#include <string>
#include <vector>
#include "caseio/ParticleSnapshot.H"
#include "solver/Parameters.H"

namespace sph {

struct FreeSurfaceSettings {
    double lambdaSurface = 0.2;    // lambda <= this: surface without further test
    double lambdaInterior = 0.75;  // lambda > this: interior; in between: scan-region test
    bool scanRegion = true;        // off: every particle with lambda <= lambdaInterior is surface
    double elevationBinWidth = 1;  // elevation profile bin width, in particle spacings dp (2D only)
};

// system/sphSurfaceDict: every keyword required, unknown keywords rejected (errors name file and line).
FreeSurfaceSettings readFreeSurfaceSettings(const std::string& caseDir);

// Per particle of the snapshot, in its order. Boundary particles are not classified: lambda -1,
// normal zero, surface 0.
struct FreeSurface {
    std::vector<double> lambda;
    std::vector<double> normal;    // 3 per particle (z = 0 in 2D): unit outward normal, zero if undefined
    std::vector<char> surface;     // 1: on the free surface
    std::size_t surfaceCount = 0;
};

// Classifies the fluid particles of s (positions, density, kind; dimension from s) with the kernel,
// h, mass, dp and solidSpacing of p. Neighbours come from a cell list of cell size 2h.
FreeSurface detectFreeSurface(const ParticleSnapshot& s, const PhysicsParameters& p, const FreeSurfaceSettings& settings);

} // namespace sph
