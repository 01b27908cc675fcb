// The scheme choices that change the inner loop, as one compile-time type: the kernel (kernels/Kernels.H),
// the viscosity (viscosity/Viscosities.H), the density diffusion (diffusion/Diffusions.H) and the boundary
// kind (boundaries/Boundaries.H), each an entry of its table. A scene that does not use an option compiles
// without it (no branch, no load, no flop). What only changes a loop bound (the moving bodies) or a small
// launch (the integrator) is chosen at run time instead, so it does not multiply the instantiations.
#pragma once

namespace sph {

template <class KernelType, class ViscosityType, class DiffusionType, class BoundaryType>
struct Scheme {
    using Kernel = KernelType;
    using Viscosity = ViscosityType;
    using Diffusion = DiffusionType;
    using Boundary = BoundaryType;
};

} // namespace sph
