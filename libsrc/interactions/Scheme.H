// The scheme choices that change the inner loop, as one compile-time type: the kernel, the viscosity
// (none, artificial, laminar), delta-SPH density diffusion on/off, moving bodies present or not. A scene
// that does not use an option compiles without it (no branch, no load, no flop).
#pragma once

namespace sph {

enum class Viscosity { none, artificial, laminar };

template <class KernelType, Viscosity ViscosityKind, bool DiffusionFlag, bool BodiesFlag>
struct Scheme {
    using Kernel = KernelType;
    static constexpr Viscosity viscosity = ViscosityKind;
    static constexpr bool diffusion = DiffusionFlag;
    static constexpr bool bodies = BodiesFlag;
};

} // namespace sph
