// Fluid-fluid pair terms of the seed's continuity and momentum equations (Eq. 6-9):
//   drho_i/dt = rho_i sum_j m_j/rho_j (u_i - u_j) . grad W_ij
//   du_i/dt   = - sum_j m_j ((P_i + P_j)/(rho_i rho_j) + Pi_ij) grad W_ij + g
//   Pi_ij     = -tau mu_ij (c_i + c_j)/(rho_i + rho_j) when u_ij . r_ij < 0,  mu_ij = h u_ij.r_ij/(r^2 + eps h^2)
// or, with laminar viscosity (Lo & Shao 2002, after Morris et al. 1997), instead of Pi_ij:
//   du_i/dt  += sum_j m_j 4 nu (r_ij . grad W_ij) / ((rho_i + rho_j)(r^2 + eps h^2)) u_ij
// Every factor is symmetric in i and j and grad W is antisymmetric in exact arithmetic AND in floating
// point (r_ji = -r_ij exactly), so the momentum exchanged by a pair cancels to round-off.
// Density diffusion (delta-SPH, Molteni & Colagrossi 2009) adds to the continuity equation
//   D_i = delta h c0 sum_j 2 [(rho_j - rho_i) - rho_ij^H] (-F_ij) m_j/rho_j,   grad_i W_ij = r_ij F_ij,
// with the hydrostatic part rho_ij^H = -rho0 (g . r_ij)/c0^2 taken out (Fourtakas et al. 2019, linearised),
// so that a still tank keeps its hydrostatic density. It damps the pressure noise of weakly compressible
// SPH. Each option is a compile-time switch of the Scheme: a scene without it pays nothing.
#pragma once
#include "core/Vec.H"
#include "interactions/Scheme.H"

namespace sph {

template <class Real, int Dim, class S>
struct FluidPair {
    using Kernel = typename S::Kernel;
    Kernel kernel;
    Real mass;
    Real h;
    Real tau;       // artificial viscosity coefficient (seed: 0.01); for laminar viscosity: 4 nu
    Real epsH2;     // eps h^2, eps = 0.01
    Real diffusion;           // 2 delta h c0
    Vec<Real, Dim> rhoGravityOverC2;   // rho0 g / c0^2 (hydrostatic density gradient)

    struct Particle {
        Vec<Real, Dim> x, u;
        Real rho, p, c;
    };

    // Adds neighbour j's contribution to particle i's rates. densitySum is the sum without the
    // leading rho_i (applied once per particle by the caller); diffusionSum is added as it is.
    SPH_HD SPH_INLINE void accumulate(const Particle& i, const Particle& j, const Vec<Real, Dim>& rij, Real r2,
                                      Real& densitySum, Real& diffusionSum, Vec<Real, Dim>& acceleration) const {
        // One division per pair where the formulas have five: divisions dominate the pair's instruction
        // count on a GPU. 1/rho_i does not depend on j (the compiler hoists it out of the neighbour loop),
        // and every product stays symmetric in i and j, so the momentum exchange still cancels exactly.
        const Real F = kernel.gradFactor(r2);  // grad_i W_ij = r_ij F
        const Vec<Real, Dim> uij = i.u - j.u;
        const Real ur = dot(uij, rij);
        const Real invRhoJ = Real(1) / j.rho;
        const Real volumeF = mass * F * invRhoJ;
        densitySum += ur * volumeF;
        if (S::diffusion) diffusionSum -= diffusion * ((j.rho - i.rho) + dot(rhoGravityOverC2, rij)) * volumeF;
        Real coefficient = (i.p + j.p) * ((Real(1) / i.rho) * invRhoJ);
        // - tau mu_ij (c_i + c_j)/(rho_i + rho_j) for approaching pairs (ur < 0), by min(ur, 0): a receding
        // pair adds exactly 0, so the results are those of the branch (which nvcc predicates anyway).
        if (S::viscosity == Viscosity::artificial)
            coefficient -= tau * h * mmin(ur, Real(0)) * (i.c + j.c) / ((r2 + epsH2) * (i.rho + j.rho));
        acceleration -= (mass * coefficient * F) * rij;
        if (S::viscosity == Viscosity::laminar)
            acceleration += (mass * tau * r2 * F / ((i.rho + j.rho) * (r2 + epsH2))) * uij;
    }
};

} // namespace sph
