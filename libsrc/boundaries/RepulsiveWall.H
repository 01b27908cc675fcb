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
//   eps(u_perp) = min(1, 20 |u_perp| / c0) for a particle approaching the wall (u_perp < 0), else 0.
// In 3D the tangential offset is split along an orthonormal tangent basis (for an axis-aligned face, the other two
// axes) and P(xi1) P(xi2) is a partition of unity over a square lattice of boundary particles.
// Edges and corners: a box's edge and corner particles carry the normalised sum of their faces' normals (2 or 3
// equal components, the rest zero). Pushing along that diagonal normal (as this code did until issue 18) breaks
// the partition of unity of both faces where they meet: at a concave corner (a tank's) the push on a particle
// sliding down the end wall into the floor corner was diagonal and weaker (R at a larger psi; issue 18 reports a
// particle squeezed through an end wall at its floor corner); at a convex corner (a body's) the 3D tangent axes
// coincided for (-1, -1, 1)/sqrt(3) and the x-z edges, so the corner reached along its whole tangent plane and flagged fluid far
// in front of the box as behind it. So an edge or corner particle is the end point of the lattice of each face it
// belongs to: along each of its axes k it pushes as that face's particle would,
//   f_k = sign(n_k) e_k R(d_k sign(n_k)) prod_{j != k} P(d_j) strength(psi = d_k sign(n_k), u_perp = u_k sign(n_k)),
// so each face's lattice, edge and corner included, is a partition of unity up to the edge: inside a tank the fluid
// feels two (three) whole flat walls at a corner, around a body each face pushes as a whole flat wall up to its edge
// and tapers off past it. A normal alone does not tell a concave corner from a convex one: behind one face and in
// front of another is inside the solid at a concave corner, in the fluid at a convex one. The face component acts
// there all the same (R is even in psi: the concave corner keeps its full push on a particle that crossed one
// wall; around a convex corner it is a push along the other face within one spacing of that face's plane, as the
// diagonal normal gave), and the crossing flag is raised only behind every face of the edge or corner (inside the
// solid either way; behind one wall only, the neighbouring face particles flag it). A flat wall at exactly 45
// degrees to two axes would be taken for an edge: no shape makes one today (only boxes).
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
    static constexpr bool ghostNodes = false;   // nor depths (MdbcWall.H)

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
    // Normal components within this of the largest are equal (an edge or corner particle), others below it zero.
    static constexpr double cornerTolerance = 1e-3;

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

    // The push per unit mass along one wall normal (psi the signed normal distance, q = |psi|/2h < 1, uPerp the
    // normal velocity, weight the tangential weight): R(psi) P strength.
    SPH_HD SPH_INLINE Real push(Real psi, Real q, Real weight, Real uPerp, Real depthEps) const {
        q = mmax(q, Real(qMin));
        const Real approach = uPerp < Real(0) ? mmin(-uPerp * twentyOverC0, Real(1)) : Real(0);
        // Within one boundary spacing of the wall (or behind it) the strength ramps up to full whatever
        // the depth: eps(z) balances the hydrostatic load, not the dynamic pressure a moving body or an
        // impact puts on the first fluid layer, which otherwise squeezes particles through the wall.
        const Real closeness = psi > Real(0) ? Real(1) - psi * invSpacing : Real(1);
        const Real strength = mmax(depthEps + approach, closeness);
        const Real R = A * (Real(1) - q) / msqrt(q);
        return R * weight * strength;
    }

    // An edge or corner particle: a normal whose largest components (2 or 3 of them) are equal and the rest
    // zero, the normalised sum of axis-aligned faces' normals (setup/shapes/Box.C). Returns that largest
    // component's magnitude, 0 for any other normal (a face, a tilted wall).
    SPH_HD SPH_INLINE static Real cornerComponent(const Vec<Real, Dim>& n) {
        Real largest = Real(0);
        for (int k = 0; k < Dim; ++k) largest = mmax(largest, mabs(n[k]));
        int faces = 0;
        for (int k = 0; k < Dim; ++k) {
            const Real c = mabs(n[k]);
            if (c > largest - Real(cornerTolerance)) ++faces;
            else if (c > Real(cornerTolerance)) return Real(0);
        }
        return faces >= 2 ? largest : Real(0);
    }

    // Adds the force per unit mass on a fluid particle at offset d from a boundary particle with normal n;
    // u is the fluid velocity relative to the wall and depthEps = depthFactor(x). Returns true when the
    // particle is behind the wall: within the boundary particle's footprint and more than half a
    // boundary spacing on the far side of it (the wall-crossing guard); behind each of its faces for an edge
    // or corner particle.
    SPH_HD SPH_INLINE bool accumulate(const Vec<Real, Dim>& d, const Vec<Real, Dim>& n, const Vec<Real, Dim>& u,
                                      Real depthEps, Vec<Real, Dim>& acceleration) const {
        const Real corner = cornerComponent(n);
        if (corner > Real(0)) return accumulateCorner(d, n, u, depthEps, corner, acceleration);
        const Real psi = dot(d, n);
        const Real q = mabs(psi) * invTwoH;
        if (q >= Real(1)) return false;
        Real weight;
        if constexpr (Dim == 2) {
            const Vec<Real, Dim> t = d - psi * n;   // tangential offset
            weight = tangentialWeight(msqrt(dot(t, t)));
        } else {
            // An orthonormal tangent basis: t1 along e_c x n, e_c the axis n points least along, t2 = n x t1. For an
            // axis-aligned face these are the other two axes (exactly: the offsets are d's own components); a wall
            // tilted about a coordinate axis gets its lattice's axes (that one, and the tilted one).
            const Real n0 = mabs(n[0]), n1 = mabs(n[1]), n2 = mabs(n[2]);
            const int c = (n0 <= n1 && n0 <= n2) ? 0 : (n1 <= n2 ? 1 : 2);
            Vec<Real, Dim> t1;
            t1[0] = c == 0 ? Real(0) : (c == 1 ? n[2] : -n[1]);
            t1[1] = c == 1 ? Real(0) : (c == 0 ? -n[2] : n[0]);
            t1[2] = c == 2 ? Real(0) : (c == 0 ? n[1] : -n[0]);
            t1 = (Real(1) / msqrt(dot(t1, t1))) * t1;   // not mrsqrt: the device's is approximate, and a face must give 1
            Vec<Real, Dim> t2;
            t2[0] = n[1] * t1[2] - n[2] * t1[1];
            t2[1] = n[2] * t1[0] - n[0] * t1[2];
            t2[2] = n[0] * t1[1] - n[1] * t1[0];
            weight = tangentialWeight(dot(d, t1)) * tangentialWeight(dot(d, t2));
        }
        if (weight == Real(0)) return false;
        acceleration += push(psi, q, weight, dot(u, n), depthEps) * n;
        return psi < Real(-0.5) * spacing;
    }

    // An edge or corner particle (largest: its normal's equal components) is the end point of each face it
    // belongs to: along each of those axes k it pushes as a face particle would, along sign(n_k) e_k with
    // R(|d_k|) and the weights P(d_j) of the other axes, so each face's lattice keeps its partition of unity up
    // to the edge. Behind: behind every one of its faces (only that is inside the solid at a convex corner too).
    SPH_HD SPH_INLINE bool accumulateCorner(const Vec<Real, Dim>& d, const Vec<Real, Dim>& n,
                                            const Vec<Real, Dim>& u, Real depthEps, Real largest,
                                            Vec<Real, Dim>& acceleration) const {
        Real P[Dim];
        for (int k = 0; k < Dim; ++k) P[k] = tangentialWeight(d[k]);
        bool reached = false;
        Real front = Real(-1e30);   // the largest normal distance over its faces
        for (int k = 0; k < Dim; ++k) {
            if (!(mabs(n[k]) > largest - Real(cornerTolerance))) continue;   // not one of its faces
            const Real sign = n[k] > Real(0) ? Real(1) : Real(-1);
            const Real psi = sign * d[k];
            front = mmax(front, psi);
            const Real q = mabs(psi) * invTwoH;
            if (q >= Real(1)) continue;
            Real weight = Real(1);
            for (int j = 0; j < Dim; ++j)
                if (j != k) weight *= P[j];
            if (weight == Real(0)) continue;
            reached = true;
            acceleration[k] += sign * push(psi, q, weight, sign * u[k], depthEps);
        }
        return reached && front < Real(-0.5) * spacing;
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
