// Laminar viscosity (Lo & Shao 2002, after Morris et al. 1997), added to the acceleration:
//   du_i/dt += sum_j m_j 4 nu (r_ij . grad W_ij) / ((rho_i + rho_j)(r^2 + eps h^2)) u_ij.
// sphSchemes: `viscosity laminar; laminarCoeffs { nu 1e-6; epsilon 0.01; }` (nu required).
#pragma once
#include "core/Vec.H"
#include "solver/Parameters.H"

namespace sph {

template <class Real, int Dim>
struct LaminarViscosity {
    static constexpr const char* name = "laminar";
    static constexpr const char* coeffsName = "laminarCoeffs";
    static constexpr bool coeffsRequired = true;

    Real fourNu;
    Real epsH2;   // eps h^2

    static double nuOf(const PhysicsParameters& p) { return p.viscosityCoeffs.number("nu", 0.0); }

    LaminarViscosity() = default;
    explicit LaminarViscosity(const PhysicsParameters& p)
        : fourNu(Real(4 * nuOf(p))), epsH2(Real(p.viscosityCoeffs.number("epsilon", 0.01) * p.h * p.h)) {}
    static bool inUse(const PhysicsParameters& p) { return nuOf(p) > 0; }
    static void read(const Dictionary& coeffs, const PhysicsParameters&, Coefficients& c) {
        coeffs.checkKeys({"nu", "epsilon"});
        coeffs.positiveScalar("nu");   // required
        readNumber(coeffs, "nu", Bound::positive, c);
        readNumber(coeffs, "epsilon", Bound::positive, c);
    }

    template <class Particle>
    SPH_HD SPH_INLINE Real withPressureTerm(Real coefficient, const Particle&, const Particle&, Real, Real) const {
        return coefficient;
    }
    // r_ij . grad W_ij = r^2 F (grad_i W_ij = r_ij F).
    template <class Particle>
    SPH_HD SPH_INLINE void addVelocityTerm(const Particle& i, const Particle& j, const Vec<Real, Dim>& uij, Real r2, Real F,
                                           Real mass, Vec<Real, Dim>& acceleration) const {
        acceleration += (mass * fourNu * r2 * F / ((i.rho + j.rho) * (r2 + epsH2))) * uij;
    }
};

} // namespace sph
