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
        Real unusedDensity = Real(0), unusedDiffusion = Real(0);
        Vec<Real, Dim> unusedAcceleration = Vec<Real, Dim>::zero();
        terms<withDiffusion, false>(i, j, rij, r2, densitySum, diffusionSum, acceleration, unusedDensity, unusedDiffusion,
                                    unusedAcceleration);
    }

    // The pair's contributions to both particles' rates at once (each pair evaluated once, solver/PairOnceRates.H):
    // i's as accumulate gives them, and j's, the same terms seen from j (its volume m/rho_i, r_ji = -r_ij).
    SPH_HD SPH_INLINE void accumulateBoth(const Particle& i, const Particle& j, const Vec<Real, Dim>& rij, Real r2,
                                          Real& densityI, Real& diffusionI, Vec<Real, Dim>& accelerationI, Real& densityJ,
                                          Real& diffusionJ, Vec<Real, Dim>& accelerationJ) const {
        terms<true, true>(i, j, rij, r2, densityI, diffusionI, accelerationI, densityJ, diffusionJ, accelerationJ);
    }

private:
    template <bool withDiffusion, bool forJ>
    SPH_HD SPH_INLINE void terms(const Particle& i, const Particle& j, const Vec<Real, Dim>& rij, Real r2, Real& densityI,
                                 Real& diffusionI, Vec<Real, Dim>& accelerationI, Real& densityJ, Real& diffusionJ,
                                 Vec<Real, Dim>& accelerationJ) const {
        // One division per pair where the formulas have five: divisions dominate the pair's instruction
        // count on a GPU. 1/rho_i does not depend on j (the compiler hoists it out of the neighbour loop),
        // and every product stays symmetric in i and j, so the momentum exchange still cancels exactly.
        const Real F = kernel.gradFactor(r2);  // grad_i W_ij = r_ij F
        const Vec<Real, Dim> uij = i.u - j.u;
        const Real ur = dot(uij, rij);
        const Real invRhoI = Real(1) / i.rho, invRhoJ = Real(1) / j.rho;
        const Real volumeF = mass * F * invRhoJ;
        densityI += ur * volumeF;
        if constexpr (withDiffusion) diffusion.add(i, j, rij, volumeF, diffusionI);
        const Real coefficient = viscosity.withPressureTerm((i.p + j.p) * (invRhoI * invRhoJ), i, j, ur, r2);
        const Real push = mass * coefficient * F;
        accelerationI -= push * rij;
        viscosity.addVelocityTerm(i, j, uij, r2, F, mass, accelerationI);
        if constexpr (forJ) {
            // (u_j - u_i) . r_ji = ur, grad_j W_ji = -r_ij F: every factor but j's volume is the pair's.
            const Real volumeFI = mass * F * invRhoI;
            densityJ += ur * volumeFI;
            if constexpr (withDiffusion) diffusion.add(j, i, -rij, volumeFI, diffusionJ);
            accelerationJ += push * rij;
            viscosity.addVelocityTerm(j, i, -uij, r2, F, mass, accelerationJ);
        }
    }
};

} // namespace sph
