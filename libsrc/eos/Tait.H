// Tait equation of state, seed Eq. 10-11: P = P0 ((rho/rho0)^gamma - 1) + chi, and the local speed of
// sound c = sqrt(dP/drho) = c0 (rho/rho0)^((gamma-1)/2) with c0 = sqrt(gamma P0 / rho0).
#pragma once
#include <cmath>
#include "core/Math.H"

namespace sph {

template <class Real>
struct Tait {
    Real rho0, invRho0, P0, gamma, chi, c0, halfGammaMinusOne;

    Tait() = default;
    Tait(double rho0_, double P0_, double gamma_, double chi_)
        : rho0(Real(rho0_)), invRho0(Real(1.0 / rho0_)), P0(Real(P0_)), gamma(Real(gamma_)), chi(Real(chi_)),
          c0(Real(std::sqrt(gamma_ * P0_ / rho0_))), halfGammaMinusOne(Real(0.5 * (gamma_ - 1.0))) {}

    SPH_HD SPH_INLINE Real pressure(Real rho) const { return P0 * (mpow(rho * invRho0, gamma) - Real(1)) + chi; }
    SPH_HD SPH_INLINE Real soundSpeed(Real rho) const { return c0 * mpow(rho * invRho0, halfGammaMinusOne); }
    // Inverse: the density at which the pressure is P (used for the hydrostatic initial state).
    SPH_HD SPH_INLINE Real density(Real P) const { return rho0 * mpow((P - chi) / P0 + Real(1), Real(1) / gamma); }
};

} // namespace sph
