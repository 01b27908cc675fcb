// The scheme choices that change the inner loop, as one compile-time type: the kernel, artificial
// viscosity on/off, delta-SPH density diffusion on/off, moving bodies present or not. A scene that does
// not use an option compiles without it (no branch, no load, no flop).
#pragma once

namespace sph {

template <class KernelType, bool ViscousFlag, bool DiffusionFlag, bool BodiesFlag>
struct Scheme {
    using Kernel = KernelType;
    static constexpr bool viscous = ViscousFlag;
    static constexpr bool diffusion = DiffusionFlag;
    static constexpr bool bodies = BodiesFlag;
};

} // namespace sph
