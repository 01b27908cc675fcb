// Weighted sample elimination (C. Yuksel, "Sample Elimination for Generating Poisson Disk Sample Sets",
// Eurographics 2015) on a surface: of many candidate points keep a given number, spread evenly. The candidate
// most crowded by its neighbours within 2 r_max is removed, one at a time, r_max = sqrt(area / (2 sqrt(3) keep))
// (the spacing of a hexagonal packing of `keep` points on `area`). Points whose normals differ by more than
// 120 degrees do not crowd each other, so the two faces of a thin plate are each sampled in full.
#pragma once
#include <cstddef>
#include <vector>
#include "setup/Shape.H"

namespace sph {

// The indices of the `keep` candidates kept, in increasing order.
std::vector<std::size_t> eliminateSamples(const std::vector<BoundaryParticle>& candidates, std::size_t keep,
                                          double area);

} // namespace sph
