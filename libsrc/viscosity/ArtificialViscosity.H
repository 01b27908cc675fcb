// The seed's artificial viscosity (Eq. 8-9, Monaghan 1992), a term of the pair's pressure coefficient:
//   Pi_ij = -tau mu_ij (c_i + c_j)/(rho_i + rho_j) when u_ij . r_ij < 0,  mu_ij = h u_ij.r_ij/(r^2 + eps h^2).
// sphSchemes: `viscosity artificial; artificialCoeffs { tau 0.01; epsilon 0.01; }` (the seed's values are the
// defaults).
#pragma once
#include "core/Math.H"
#include "core/Vec.H"
#include "solver/Parameters.H"

namespace sph {

template <class Real, int Dim>
struct ArtificialViscosity {
    static constexpr const char* name = "artificial";
    static constexpr const char* coeffsName = "artificialCoeffs";
    static constexpr bool coeffsRequired = false;

    Real tau;
    Real h;
    Real epsH2;   // eps h^2

    static double tauOf(const PhysicsParameters& p) { return p.viscosityCoeffs.number("tau", 0.01); }
    static double epsilonOf(const PhysicsParameters& p) { return p.viscosityCoeffs.number("epsilon", 0.01); }

    ArtificialViscosity() = default;
    explicit ArtificialViscosity(const PhysicsParameters& p)
        : tau(Real(tauOf(p))), h(Real(p.h)), epsH2(Real(epsilonOf(p) * p.h * p.h)) {}
    static bool inUse(const PhysicsParameters& p) { return tauOf(p) > 0; }
    static void read(const Dictionary& coeffs, const PhysicsParameters&, Coefficients& c) {
        coeffs.checkKeys({"tau", "epsilon"});
        readNumber(coeffs, "tau", Bound::nonNegative, c);
        readNumber(coeffs, "epsilon", Bound::positive, c);
    }

    // (P_i + P_j)/(rho_i rho_j) + Pi_ij. The viscosity acts on approaching pairs only (ur < 0), by min(ur, 0):
    // a receding pair adds exactly 0, so the results are those of the branch (which nvcc predicates anyway).
    template <class Particle>
    SPH_HD SPH_INLINE Real withPressureTerm(Real coefficient, const Particle& i, const Particle& j, Real ur, Real r2) const {
        return coefficient - tau * h * mmin(ur, Real(0)) * (i.c + j.c) / ((r2 + epsH2) * (i.rho + j.rho));
    }
    template <class Particle>
    SPH_HD SPH_INLINE void addVelocityTerm(const Particle&, const Particle&, const Vec<Real, Dim>&, Real, Real, Real,
                                           Vec<Real, Dim>&) const {}
};

} // namespace sph
