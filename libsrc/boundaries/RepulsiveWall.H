// Repulsive boundary particles after Monaghan & Kos (1999): a boundary particle k with unit normal n_k
// (pointing into the fluid) pushes a fluid particle at d = x_fluid - x_k along n_k with the force per
// unit mass  f = n_k R(psi) P(xi), where psi = |d . n_k| is the normal distance and xi the tangential
// offset:
//   R(psi) = A (1 - q)/sqrt(q),  q = psi/(2h) < 1,   A = coefficient c0^2 / h
//   P(xi)  = (1 + cos(pi xi / db))/2 for |xi| < db (db = boundary particle spacing)
// P sums to one over a row of boundary particles at spacing db, so a particle sliding along a wall feels
// a constant force. The force is scaled by Monaghan & Kos's eps(z, u_perp) = eps(z) + eps(u_perp):
//   eps(z) = 0.02 above the still-water level, |z|/h0 + 0.02 for -h0 < z < 0, 1.02 below -h0 (Monaghan & Kos
//            drop to 1 there; the code stays continuous: only a particle under the tank's floor is there)
//            (z the height relative to the still-water level, h0 the still-water depth), so the wall
//            pushes about as hard as the hydrostatic pressure it holds back;
//   eps(u_perp) = min(1, 20 |u_perp| / c0) for a particle approaching the wall (u_perp < 0), else 0. In 3D the tangential offset is split along two tangent axes and P(xi1) P(xi2) is a
// partition of unity over a square lattice of boundary particles.
// sphSchemes: `boundary repulsive; repulsiveCoeffs { coefficient 0.01; strength soundSpeed|hydrostatic; }`:
// A = coefficient c0^2 / h (soundSpeed, Monaghan-Kos, the default) or coefficient g h0 / h (hydrostatic: the
// load the walls hold, so that they do not stiffen with c0).
#pragma once
#include <cmath>
#include "core/Math.H"
#include "core/Vec.H"
#include "boundaries/WallLayout.H"
#include "solver/FluidView.H"
#include "solver/Parameters.H"

namespace sph {

template <class Real, int Dim>
struct RepulsiveWall {
    static constexpr const char* name = "repulsive";
    static constexpr const char* coeffsName = "repulsiveCoeffs";
    static constexpr bool coeffsRequired = false;
    static constexpr bool carriesPressure = false;   // no wall state to extrapolate (DummyWall.H)

    Real A;
    Real invTwoH;
    Real spacing;
    Real piOverSpacing;
    Real invSpacing;
    Real stillWaterLevel;
    Real invDepth;       // 1 / h0
    Real twentyOverC0;   // 20 / c0
    Vec<Real, Dim> up;   // unit vector against gravity

    // q is kept away from 0: a particle that reaches a wall gets a large but finite push.
    static constexpr double qMin = 0.02;

    // A [m/s^2].
    static double strengthOf(const PhysicsParameters& p) {
        const double c0 = p.soundSpeed();
        const double scale = p.boundaryCoeffs.word("strength", "soundSpeed") == "hydrostatic"
                                 ? p.gravityMagnitude() * p.stillWaterDepth
                                 : c0 * c0;
        return p.boundaryCoeffs.number("coefficient", 0.01) * scale / p.h;
    }

    RepulsiveWall() = default;
    explicit RepulsiveWall(const PhysicsParameters& p)
        : A(Real(strengthOf(p))), invTwoH(Real(0.5 / p.h)), spacing(Real(p.solidSpacing)),
          piOverSpacing(Real(3.14159265358979323846 / p.solidSpacing)), invSpacing(Real(1.0 / p.solidSpacing)),
          stillWaterLevel(Real(p.stillWaterLevel)), invDepth(Real(1.0 / p.stillWaterDepth)),
          twentyOverC0(Real(20.0 / p.soundSpeed())) {
        const std::array<double, 3> u = p.up();
        for (int d = 0; d < Dim; ++d) up[d] = Real(u[d]);
    }
    static void read(const Dictionary& coeffs, const PhysicsParameters& p, Coefficients& c) {
        coeffs.checkKeys({"coefficient", "strength"});
        readNumber(coeffs, "coefficient", Bound::positive, c);
        if (!coeffs.found("strength")) return;
        c.words["strength"] = coeffs.word("strength", {"soundSpeed", "hydrostatic"});
        if (c.words["strength"] == "hydrostatic" && !(p.gravityMagnitude() > 0))
            coeffs.fail("strength", "hydrostatic scales the walls by g d, but there is no gravity (constant/fluidProperties)");
    }

    // One layer on the surface at the dictionary's boundarySpacing (setup/MakeCase.C).
    static WallLayout layout(const PhysicsParameters& p) { return {1, p.solidSpacing, 0.0}; }

    SPH_HD SPH_INLINE Real tangentialWeight(Real xi) const {
        xi = mabs(xi);
        return xi < spacing ? Real(0.5) * (Real(1) + mcos(piOverSpacing * xi)) : Real(0);
    }

    // eps(z) for a fluid particle at x (per particle, hoisted out of the neighbour loop).
    SPH_HD SPH_INLINE Real depthFactor(const Vec<Real, Dim>& x) const {
        const Real z = dot(x, up) - stillWaterLevel;
        if (z >= Real(0)) return Real(0.02);
        return mmin(-z * invDepth, Real(1)) + Real(0.02);
    }

    // Adds the force per unit mass on a fluid particle at offset d from a boundary particle with normal n;
    // u is the fluid velocity relative to the wall and depthEps = depthFactor(x). Returns true when the
    // particle is behind the wall: within the boundary particle's footprint and more than half a
    // boundary spacing on the far side of it (the wall-crossing guard).
    SPH_HD SPH_INLINE bool accumulate(const Vec<Real, Dim>& d, const Vec<Real, Dim>& n, const Vec<Real, Dim>& u,
                                      Real depthEps, Vec<Real, Dim>& acceleration) const {
        const Real psi = dot(d, n);
        Real q = mabs(psi) * invTwoH;
        if (q >= Real(1)) return false;
        const Vec<Real, Dim> t = d - psi * n;   // tangential offset
        Real weight;
        if constexpr (Dim == 2) {
            weight = tangentialWeight(msqrt(dot(t, t)));
        } else {
            // Tangent axes: the two coordinate axes other than the one n points most along (exact for
            // axis-aligned walls; corner particles with diagonal normals get an approximate split).
            const Real n0 = mabs(n[0]), n1 = mabs(n[1]), n2 = mabs(n[2]);
            const int a = (n0 >= n1 && n0 >= n2) ? 1 : 0;
            const int b = (n2 >= n0 && n2 >= n1) ? 1 : 2;
            weight = tangentialWeight(t[a]) * tangentialWeight(t[b]);
        }
        if (weight == Real(0)) return false;
        q = mmax(q, Real(qMin));
        const Real uPerp = dot(u, n);
        const Real approach = uPerp < Real(0) ? mmin(-uPerp * twentyOverC0, Real(1)) : Real(0);
        // Within one boundary spacing of the wall (or behind it) the strength ramps up to full whatever
        // the depth: eps(z) balances the hydrostatic load, not the dynamic pressure a moving body or an
        // impact puts on the first fluid layer, which otherwise squeezes particles through the wall.
        const Real closeness = psi > Real(0) ? Real(1) - psi * invSpacing : Real(1);
        const Real strength = mmax(depthEps + approach, closeness);
        const Real R = A * (Real(1) - q) / msqrt(q);
        acceleration += (R * weight * strength) * n;
        return psi < Real(-0.5) * spacing;
    }

    // Boundary particle k as the fluid particle's neighbour in the rates loop (solver/Rates.H): the force above
    // at xg, the fluid particle's position in the group's frame, with ug its velocity relative to the group.
    template <class Pair, class Particle>
    SPH_HD SPH_INLINE bool interact(const Pair&, const Particle&, const Vec<Real, Dim>& xg, const Vec<Real, Dim>& ug,
                                    const SolidView<Real, Dim>& s, int k, Real depthEps, Real&,
                                    Vec<Real, Dim>& acceleration) const {
        return accumulate(xg - load<Real, Dim>(s.x, k), load<Real, Dim>(s.normal, k), ug, depthEps, acceleration);
    }
};

} // namespace sph
