// The rates of one evaluation: density rate and acceleration of each fluid particle from its fluid neighbours
// (interactions/FluidPair.H) and the boundary particles (the scheme's boundary kind), and what they give the
// time step (the CFL maxima).
#pragma once
#include "grid/CandidateChunks.H"
#include "grid/CellGrid.H"
#include "interactions/FluidPair.H"
#include "solver/FluidView.H"
#include "solver/Parameters.H"

namespace sph {

// Fluid particle j's current state as the pair terms take it.
template <class Real, int Dim, class S>
SPH_HD SPH_INLINE typename FluidPair<Real, Dim, S>::Particle fluidParticle(const FluidView<Real, Dim>& f, int j) {
    const Packed4<Real> xRho = loadRecord(f.xRho, j), uP = loadRecord(f.uP, j);
    typename FluidPair<Real, Dim, S>::Particle q;
    q.x = vectorPart<Real, Dim>(xRho);
    q.u = vectorPart<Real, Dim>(uP);
    q.rho = xRho.v[3];
    q.p = uP.v[3];
    q.c = f.soundSpeed(uP, j);
    return q;
}

// Calls visit(group, xg, ug, depthEps, k) for every boundary particle k of every group near a fluid particle at x
// with velocity u: xg and ug are its position and velocity in the group's frame. The rates loop (below) and the
// boundary forces (solver/BoundaryForces.H) both visit the boundary this way, in the same order.
// Fixed walls hold back the hydrostatic pressure, so their strength follows the depth (eps(z));
// a moving body drives the fluid and must not sink through the surface layer: full strength.
// withBodies false visits the fixed walls alone (group 0, which never moves) for a scene without bodies: without
// the loop over groups and their frames the float 3D rates kernel needs 48 registers instead of 56 (NOTES).
// part and parts: only the candidates begin + part, begin + part + parts, ... of each range (a thread's share of
// a particle, EvaluateRates::partial). chunk > 1: a wall that carries pressure, whose particles are neighbours
// within its support2, has its candidates tested in chunks first (grid/CandidateChunks.H; its interact does
// nothing for the others, so the visits that count are the plain loop's, in its order).
template <bool withBodies, class Real, int Dim, class Wall, class Visit>
SPH_HD SPH_INLINE void forEachBoundaryNeighbour(const SolidView<Real, Dim>& s, const Wall& wall, const Vec<Real, Dim>& x,
                                                const Vec<Real, Dim>& u, const Visit& visit, int part = 0, int parts = 1,
                                                int chunk = 1) {
    const Real wallEps = wall.depthFactor(x);
    const int groups = withBodies ? s.groups : 1;
    for (int g = 0; g < groups; ++g) {
        const Real depthEps = g == 0 ? wallEps : Real(1);
        const SolidGroupView<Real, Dim>& group = s.group[g];
        const Vec<Real, Dim> xg = withBodies ? x - group.displacement : x;
        const Vec<Real, Dim> ug = withBodies ? u - group.velocity : u;
        int cg[Dim];
        group.grid.coords(xg, cg);
        // Most of a large scene's fluid is far from every wall: one flag instead of the loop's empty rows.
        if (!group.grid.mayFind(cg, group.occupiedAround)) continue;
        group.grid.forNeighbourRanges(cg, group.cellStart, [&](int begin, int end) {
            if constexpr (Wall::carriesPressure) {
                if (chunk > 1) {
                    forEachInsideChunked(begin, end, part, parts, chunk, -1, [&](int k) {
                        const Vec<Real, Dim> r = xg - load<Real, Dim>(s.x, k);
                        return dot(r, r) < wall.support2;
                    }, [&](int k) { visit(g, xg, ug, depthEps, k); });
                    return;
                }
            }
            for (int k = begin + part; k < end; k += parts) visit(g, xg, ug, depthEps, k);
        });
    }
}

// Density rate and acceleration of each fluid particle (seed Eq. 6-9 plus the boundary's force); withBodies as
// forEachBoundaryNeighbour's (the engine picks it by the scene, EngineImpl::launchRates).
template <class Real, int Dim, class S, bool withBodies>
struct EvaluateRates {
    FluidView<Real, Dim> f;
    CellGrid<Real, Dim> grid;
    const int* cellStart;
    SolidView<Real, Dim> s;
    FluidPair<Real, Dim, S> pair;
    typename S::Boundary wall;
    Real support2;
    Vec<Real, Dim> gravity;
    int chunk;      // candidates tested before their pairs are evaluated, 1 .. maxNeighbourChunk
    bool cutRows;   // rows of cells cut to the support sphere around the particle (grid/CellGrid.H)

    using Particle = typename FluidPair<Real, Dim, S>::Particle;

    SPH_HD SPH_INLINE Particle particle(int j) const { return fluidParticle<Real, Dim, S>(f, j); }

    // A particle's sums, or a thread's share of them (backends/Combinators.H, SplitThenReduce).
    struct Partial {
        Real density = Real(0), diffusion = Real(0);
        Vec<Real, Dim> acceleration = Vec<Real, Dim>::zero();
        int behind = 0;
    };
    SPH_HD SPH_INLINE static void add(Partial& sum, const Partial& share) {
        sum.density += share.density;
        sum.diffusion += share.diffusion;
        sum.acceleration += share.acceleration;
        sum.behind |= share.behind;
    }

    // Particle i's sums over share `part` of `parts`: the candidates begin + part, begin + part + parts, ... of
    // every range of cells (parts 1: all of them), so each of the threads that share a particle takes every
    // row's candidates side by side with the others, and their loads coalesce.
    SPH_HD Partial partial(int i, int part, int parts) const {
        const Particle pi = particle(i);
        Partial sum;

        // Each range is taken in chunks, in two passes (grid/CandidateChunks.H): find the candidates inside the
        // support, then evaluate those pairs, so that the threads of a GPU warp run the pair terms together. Chunk 1
        // is the plain loop, which a CPU runs faster (NOTES: benchmarks).
        int c[Dim];
        grid.decode(f.cell[i], c);
        grid.forNeighbourRanges(c, cellStart, [&](int begin, int end) {
            if (chunk == 1) {
                for (int j = begin + part; j < end; j += parts) {
                    const Vec<Real, Dim> rij = pi.x - f.position(j);
                    const Real r2 = dot(rij, rij);
                    if (r2 < support2 && j != i)
                        pair.accumulate(pi, particle(j), rij, r2, sum.density, sum.diffusion, sum.acceleration);
                }
                return;
            }
            forEachInsideChunked(begin, end, part, parts, chunk, i, [&](int j) {
                const Vec<Real, Dim> rij = pi.x - vectorPart<Real, Dim>(loadRecord(f.xRho, j));
                return dot(rij, rij) < support2;
            }, [&](int j) {
                const Particle pj = particle(j);
                const Vec<Real, Dim> rij = pi.x - pj.x;
                pair.accumulate(pi, pj, rij, dot(rij, rij), sum.density, sum.diffusion, sum.acceleration);
            });
        }, cutRows, pi.x);

        sum.behind = addWalls(pi, sum.density, sum.acceleration, part, parts);
        return sum;
    }

    // The boundary particles' share of particle i's sums (share `part` of `parts`); true where i is behind a wall.
    SPH_HD SPH_INLINE bool addWalls(const Particle& pi, Real& density, Vec<Real, Dim>& acceleration, int part, int parts) const {
        bool behind = false;
        forEachBoundaryNeighbour<withBodies>(s, wall, pi.x, pi.u, [&](int, const Vec<Real, Dim>& xg, const Vec<Real, Dim>& ug, Real depthEps, int k) {
            behind |= wall.interact(pair, pi, xg, ug, s, k, depthEps, density, acceleration);
        }, part, parts, chunk);
        return behind;
    }

    SPH_HD void finish(int i, const Partial& sum) const {
        f.behindWall[i] = sum.behind;
        store<Real, Dim>(f.a, i, sum.acceleration + gravity);
        f.drho[i] = f.density(i) * sum.density + sum.diffusion;
    }
};

// max (c + |u|) and max |a| for the CFL condition.
template <class Real, int Dim>
struct SignalAndAcceleration {
    FluidView<Real, Dim> f;
    bool skipGhosts;   // decomposed runs: a ghost (id < 0) is another rank's particle, its rates incomplete
    SPH_HD void operator()(int i, Real& signal, Real& acceleration) const {
        if (skipGhosts && f.id[i] < 0) {
            signal = acceleration = Real(0);
            return;
        }
        const Packed4<Real> uP = f.uP[i];
        const Vec<Real, Dim> u = vectorPart<Real, Dim>(uP), a = load<Real, Dim>(f.a, i);
        signal = f.soundSpeed(uP, i) + msqrt(dot(u, u));
        acceleration = msqrt(dot(a, a));
    }
};

// max rho and max 1/rho (so min rho: the backends reduce maxima of non-negative values), for FieldExtremes.
template <class Real, int Dim>
struct DensityExtremes {
    FluidView<Real, Dim> f;
    SPH_HD void operator()(int i, Real& rho, Real& inverse) const {
        rho = f.density(i);
        inverse = Real(1) / rho;
    }
};

// max |u|, for FieldExtremes.
template <class Real, int Dim>
struct SpeedMaximum {
    FluidView<Real, Dim> f;
    SPH_HD void operator()(int i, Real& speed, Real& unused) const {
        const Vec<Real, Dim> u = f.velocity(i);
        speed = msqrt(dot(u, u));
        unused = Real(0);
    }
};

} // namespace sph
