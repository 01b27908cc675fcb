// sphError's solution hydrostatic (2D and 3D): the fluid particles' pressure against still water's,
//     p_h = chi + rho0 |g| (level - height),   height = x . up,  up = -g/|g|,
// by the form of seed Eq. 15, sum_i |p_h,i - p_i| / sum_i |p_h,i|: how far a tank that should be at rest
// is from rest in its pressure field (the pressure noise of weakly compressible SPH, the walls' settling).
// In hydrostaticCoeffs:
//     level      case (constant/particleProperties stillWaterLevel: the top of the initial fluid) | a height [m]
//                | fit (at each time, the median of height + (p - chi)/(rho0 |g|) over the particles: the
//                level of least summed |difference|, so that water the walls lifted by their gap is
//                compared with still water of its own level)
//     window     (xMin xMax): the fluid particles compared, by their x
//     startTime  times before it are skipped
// The samples are (height, pressure) per fluid particle, read from <time>/particles.bin.
#pragma once
#include <string>
#include "post/SurfaceError.H"
#include "solver/Parameters.H"

namespace sph {

class Dictionary;

void readHydrostaticCoeffs(const Dictionary& dict, const Dictionary& coeffs, const PhysicsParameters& p,
                           SurfaceErrorSettings& s);

// The solution kind hydrostatic for compareSurface.
SolutionKind hydrostaticSolution(const std::string& caseDir, const SurfaceErrorSettings& s);

} // namespace sph
