// No density diffusion (sphSchemes `densityDiffusion none;`, the seed's continuity equation as it is).
#pragma once
#include "core/Vec.H"
#include "solver/Parameters.H"

namespace sph {

template <class Real, int Dim>
struct NoDiffusion {
    static constexpr const char* name = "none";
    static constexpr const char* coeffsName = nullptr;
    static constexpr bool coeffsRequired = false;

    NoDiffusion() = default;
    explicit NoDiffusion(const PhysicsParameters&) {}
    static bool inUse(const PhysicsParameters&) { return true; }
    static void read(const Dictionary&, const PhysicsParameters&, Coefficients&) {}

    template <class Particle>
    SPH_HD SPH_INLINE void add(const Particle&, const Particle&, const Vec<Real, Dim>&, Real, Real&) const {}
};

} // namespace sph
