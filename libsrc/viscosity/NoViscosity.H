// No viscous term (sphSchemes `viscosity none;`, and what an artificial viscosity with tau 0 or a laminar one
// with nu 0 becomes): the pair loop compiles without one.
#pragma once
#include "core/Vec.H"
#include "solver/Parameters.H"

namespace sph {

template <class Real, int Dim>
struct NoViscosity {
    static constexpr const char* name = "none";
    static constexpr const char* coeffsName = nullptr;
    static constexpr bool coeffsRequired = false;

    NoViscosity() = default;
    explicit NoViscosity(const PhysicsParameters&) {}
    static bool inUse(const PhysicsParameters&) { return true; }
    static void read(const Dictionary&, const PhysicsParameters&, Coefficients&) {}

    template <class Particle>
    SPH_HD SPH_INLINE Real withPressureTerm(Real coefficient, const Particle&, const Particle&, Real, Real) const {
        return coefficient;
    }
    template <class Particle>
    SPH_HD SPH_INLINE void addVelocityTerm(const Particle&, const Particle&, const Vec<Real, Dim>&, Real, Real, Real,
                                           Vec<Real, Dim>&) const {}
};

} // namespace sph
