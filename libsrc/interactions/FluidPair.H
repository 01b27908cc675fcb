// Fluid-fluid pair terms of the seed's continuity and momentum equations (Eq. 6-7):
//   drho_i/dt = rho_i sum_j m_j/rho_j (u_i - u_j) . grad W_ij
//   du_i/dt   = - sum_j m_j ((P_i + P_j)/(rho_i rho_j) + Pi_ij) grad W_ij + g
// with the scheme's viscosity (viscosity/: the artificial Pi_ij of Eq. 8-9, or a laminar term) and density
// diffusion (diffusion/: delta-SPH). Every factor is symmetric in i and j and grad W is antisymmetric in exact
// arithmetic AND in floating point (r_ji = -r_ij exactly), so the momentum exchanged by a pair cancels to
// round-off.
#pragma once
#include "core/Vec.H"
#include "interactions/Scheme.H"
#include "solver/Parameters.H"

namespace sph {

// What a pair term reads of each particle. Outside FluidPair so that pairs of different schemes (the forces'
// inviscid pair, solver/BoundaryForces.H) take the same particles.
template <class Real, int Dim>
struct PairParticle {
    Vec<Real, Dim> x, u;
    Real rho, p, c;
};

template <class Real, int Dim, class S>
struct FluidPair {
    using Kernel = typename S::Kernel;
    using Particle = PairParticle<Real, Dim>;
    typename S::Kernel kernel;
    typename S::Viscosity viscosity;
    typename S::Diffusion diffusion;
    Real mass;

    FluidPair() = default;
    explicit FluidPair(const PhysicsParameters& p) : kernel(p.h), viscosity(p), diffusion(p), mass(Real(p.mass)) {}

    // Adds neighbour j's contribution to particle i's rates. densitySum is the sum without the
    // leading rho_i (applied once per particle by the caller); diffusionSum is added as it is. A wall particle
    // as j (boundaries/DummyWall.H) takes no part in the density diffusion: withDiffusion false.
    template <bool withDiffusion = true>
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
        if constexpr (withDiffusion) diffusion.add(i, j, rij, volumeF, diffusionSum);
        const Real coefficient = viscosity.withPressureTerm((i.p + j.p) * ((Real(1) / i.rho) * invRhoJ), i, j, ur, r2);
        acceleration -= (mass * coefficient * F) * rij;
        viscosity.addVelocityTerm(i, j, uij, r2, F, mass, acceleration);
    }
};

} // namespace sph
