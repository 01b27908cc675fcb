// Density diffusion (delta-SPH, Molteni & Colagrossi 2009) added to the continuity equation:
//   D_i = delta h c0 sum_j 2 [(rho_j - rho_i) - rho_ij^H] (-F_ij) m_j/rho_j,   grad_i W_ij = r_ij F_ij,
// with the hydrostatic part rho_ij^H = -rho0 (g . r_ij)/c0^2 taken out (Fourtakas et al. 2019, linearised),
// so that a still tank keeps its hydrostatic density. It damps the pressure noise of weakly compressible SPH.
// sphSchemes: `densityDiffusion deltaSPH; deltaSPHCoeffs { delta 0.1; }` (optional; 0.1 is the default).
#pragma once
#include "core/Vec.H"
#include "solver/Parameters.H"

namespace sph {

template <class Real, int Dim>
struct DeltaSPH {
    static constexpr const char* name = "deltaSPH";
    static constexpr const char* coeffsName = "deltaSPHCoeffs";
    static constexpr bool coeffsRequired = false;

    Real twoDeltaHC0;                  // 2 delta h c0
    Vec<Real, Dim> rhoGravityOverC2;   // rho0 g / c0^2 (the hydrostatic density gradient)

    static double deltaOf(const PhysicsParameters& p) { return p.diffusionCoeffs.number("delta", 0.1); }

    DeltaSPH() = default;
    explicit DeltaSPH(const PhysicsParameters& p) : twoDeltaHC0(Real(2 * deltaOf(p) * p.h * p.soundSpeed())) {
        const double c0 = p.soundSpeed();
        for (int d = 0; d < Dim; ++d) rhoGravityOverC2[d] = Real(p.rho0 * p.gravity[d] / (c0 * c0));
    }
    static bool inUse(const PhysicsParameters& p) { return deltaOf(p) > 0; }
    static void read(const Dictionary& coeffs, const PhysicsParameters&, Coefficients& c) {
        coeffs.checkKeys({"delta"});
        readNumber(coeffs, "delta", Bound::positive, c);
    }

    // volumeF = m_j F / rho_j; diffusionSum is added to drho_i/dt as it is.
    template <class Particle>
    SPH_HD SPH_INLINE void add(const Particle& i, const Particle& j, const Vec<Real, Dim>& rij, Real volumeF,
                               Real& diffusionSum) const {
        diffusionSum -= twoDeltaHC0 * ((j.rho - i.rho) + dot(rhoGravityOverC2, rij)) * volumeF;
    }
};

} // namespace sph
