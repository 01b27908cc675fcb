// The per-particle work of one RK2 step, as functors that the OpenMP loop and the CUDA kernel both run.
// Each equation lives in kernels/, eos/, interactions/ or integrators/; these only load, call and store.
#pragma once
#include "core/Vec.H"
#include "eos/Tait.H"
#include "grid/CellGrid.H"
#include "integrators/RungeKutta2.H"
#include "interactions/FluidPair.H"
#include "interactions/RepulsiveWall.H"
#include "interactions/Scheme.H"
#include "solver/Parameters.H"

namespace sph {

// Raw pointers to the fluid arrays, copied by value into kernels. The current state is two records per
// particle, (x, rho) and (u, p), because the rates loop reads them for every neighbour (core/Vec.H); the
// start-of-step state, the rates and the rest are structure-of-arrays.
template <class Real, int Dim>
struct FluidView {
    int n;
    Packed4<Real>* xRho;   // position and density
    Packed4<Real>* uP;     // velocity and pressure (the pressure of the last equation-of-state update)
    Real* c;               // 3D only: the sound speed of that update (2D keeps it in the (u, p) record's empty slot)
    Real* x0[Dim];         // the start of the step, in cell order (written by the sort)
    Real* u0[Dim];
    Real* rho0;
    Real* a[Dim];
    Real* drho;
    int* id;
    int* cell;
    int* behindWall;   // set by EvaluateRates: the particle is behind a wall (guard)
    // Float only: the rounding remainders of x and x0 (integrators/RungeKutta2.H, advanceCompensated).
    Real* xLow[Dim];
    Real* xLow0[Dim];
    static constexpr bool compensated = sizeof(Real) < sizeof(double);

    SPH_HD SPH_INLINE Vec<Real, Dim> position(int i) const { return vectorPart<Real, Dim>(xRho[i]); }
    SPH_HD SPH_INLINE Vec<Real, Dim> velocity(int i) const { return vectorPart<Real, Dim>(uP[i]); }
    SPH_HD SPH_INLINE Real density(int i) const { return xRho[i].v[3]; }
    // 2D: the sound speed rides in slot 2 of the (u, p) record, which the rates loop loads for every neighbour
    // anyway: no array (4 B/particle in float) and no separate load per pair.
    static constexpr bool soundSpeedInRecord = Dim == 2;
    SPH_HD SPH_INLINE Real soundSpeed(const Packed4<Real>& uPi, int i) const {
        if constexpr (soundSpeedInRecord) return uPi.v[2];
        else return c[i];
    }
    // The equation of state's result for particle i with its velocity.
    SPH_HD SPH_INLINE void storeVelocityAndState(int i, const Vec<Real, Dim>& u, Real p, Real soundSpeed) const {
        Packed4<Real> r = packed<Real, Dim>(u, p);
        if constexpr (soundSpeedInRecord) r.v[2] = soundSpeed;
        else c[i] = soundSpeed;
        uP[i] = r;
    }

    // x_{n+1} = x_n + step from the start-of-step position x0 (with its remainder in float): returns x_{n+1}.
    SPH_HD SPH_INLINE Vec<Real, Dim> advancedPosition(int i, const Vec<Real, Dim>& step) const {
        Vec<Real, Dim> x;
        for (int d = 0; d < Dim; ++d) {
            if constexpr (compensated) advanceCompensated(x0[d][i], xLow0[d][i], step[d], x[d], xLow[d][i]);
            else x[d] = x0[d][i] + step[d];
        }
        return x;
    }
};

// Solid particles of one group (the fixed walls, or one moving body in its own frame), sorted by the
// group's grid; a fluid particle at x looks them up at x - displacement.
template <class Real, int Dim>
struct SolidGroupView {
    CellGrid<Real, Dim> grid;
    const int* cellStart;
    Vec<Real, Dim> displacement;
    Vec<Real, Dim> velocity;
};

constexpr int maxSolidGroups = 5;  // the walls and up to four moving bodies

template <class Real, int Dim>
struct SolidView {
    const Real* x[Dim];
    const Real* normal[Dim];
    int groups;
    SolidGroupView<Real, Dim> group[maxSolidGroups];
};

// Cell of each particle from its position (clamped into the grid).
template <class Real, int Dim>
struct AssignCell {
    FluidView<Real, Dim> f;
    CellGrid<Real, Dim> grid;
    SPH_HD void operator()(int i) const { f.cell[i] = grid.clampedIndex(f.position(i)); }
};

// Gathers the current state into cell order as the start-of-step arrays x0, u0, rho0 (which the step
// keeps for its corrector and for a restore), with ids and cells. LoadStartState then makes it current.
template <class Real, int Dim>
struct GatherSorted {
    FluidView<Real, Dim> f;
    const int* order;
    const int* idFrom;
    CellGrid<Real, Dim> grid;
    SPH_HD void operator()(int i) const {
        const int from = order[i];
        const Packed4<Real> xRho = f.xRho[from], uP = f.uP[from];
        for (int d = 0; d < Dim; ++d) {
            f.x0[d][i] = xRho.v[d];
            f.u0[d][i] = uP.v[d];
            if constexpr (FluidView<Real, Dim>::compensated) f.xLow0[d][i] = f.xLow[d][from];
        }
        f.rho0[i] = xRho.v[3];
        f.id[i] = idFrom[from];
        f.cell[i] = grid.clampedIndex(vectorPart<Real, Dim>(xRho));
    }
};

// The start-of-step state becomes the current one, with its equation of state: after the sort, and to
// undo a step that failed its guards.
template <class Real, int Dim>
struct LoadStartState {
    FluidView<Real, Dim> f;
    Tait<Real> eos;
    SPH_HD void operator()(int i) const {
        const Real rho = f.rho0[i];
        const Vec<Real, Dim> x = load<Real, Dim>(f.x0, i), u = load<Real, Dim>(f.u0, i);
        f.xRho[i] = packed<Real, Dim>(x, rho);
        f.storeVelocityAndState(i, u, eos.pressure(rho), eos.soundSpeed(rho));
        if constexpr (FluidView<Real, Dim>::compensated)
            for (int d = 0; d < Dim; ++d) f.xLow[d][i] = f.xLow0[d][i];
    }
};

// Density rate and acceleration of each fluid particle (seed Eq. 6-9 plus the repulsive walls).
template <class Real, int Dim, class S>
struct EvaluateRates {
    FluidView<Real, Dim> f;
    CellGrid<Real, Dim> grid;
    const int* cellStart;
    SolidView<Real, Dim> s;
    FluidPair<Real, Dim, S> pair;
    RepulsiveWall<Real, Dim> wall;
    Real support2;
    Vec<Real, Dim> gravity;
    int chunk;      // candidates tested before their pairs are evaluated, 1 .. maxNeighbourChunk
    bool cutRows;   // rows of cells cut to the support sphere around the particle (grid/CellGrid.H)

    using Particle = typename FluidPair<Real, Dim, S>::Particle;

    SPH_HD SPH_INLINE Particle particle(int j) const {
        const Packed4<Real> xRho = loadRecord(f.xRho, j), uP = loadRecord(f.uP, j);
        Particle q;
        q.x = vectorPart<Real, Dim>(xRho);
        q.u = vectorPart<Real, Dim>(uP);
        q.rho = xRho.v[3];
        q.p = uP.v[3];
        q.c = f.soundSpeed(uP, j);
        return q;
    }

    SPH_HD void operator()(int i) const {
        const Particle pi = particle(i);
        Real densitySum = Real(0), diffusionSum = Real(0);
        Vec<Real, Dim> acceleration = Vec<Real, Dim>::zero();

        // Each range is taken in chunks, in two passes: find the candidates inside the support, then
        // evaluate those pairs. The threads of a GPU warp then run the pair terms together, about as often
        // as the most neighbours one of them has, instead of at every candidate where any one has a hit
        // (a quarter of the candidates are inside the support). The order of the sums is the same. Chunk 1
        // is the plain loop, which a CPU runs faster (NOTES: benchmarks).
        int c[Dim];
        grid.decode(f.cell[i], c);
        grid.forNeighbourRanges(c, cellStart, [&](int begin, int end) {
            if (chunk == 1) {
                for (int j = begin; j < end; ++j) {
                    const Vec<Real, Dim> rij = pi.x - f.position(j);
                    const Real r2 = dot(rij, rij);
                    if (r2 < support2 && j != i)
                        pair.accumulate(pi, particle(j), rij, r2, densitySum, diffusionSum, acceleration);
                }
                return;
            }
            // The candidates inside are bits of a mask, not a list: a list indexed by a counter lives in
            // the GPU thread's local memory (a 144-byte stack frame), the mask in one register. The particle
            // itself is cleared from the mask once per chunk, not tested at every candidate.
            for (int first = begin; first < end; first += chunk) {
                const int last = end - first > chunk ? first + chunk : end;
                unsigned inside = 0, bit = 1;
                for (int j = first; j < last; ++j, bit <<= 1) {
                    const Vec<Real, Dim> rij = pi.x - vectorPart<Real, Dim>(loadRecord(f.xRho, j));
                    if (dot(rij, rij) < support2) inside |= bit;
                }
                if (i >= first && i < last) inside &= ~(1u << (i - first));
                for (; inside != 0; inside &= inside - 1) {
                    const Particle pj = particle(first + lowestSetBit(inside));
                    const Vec<Real, Dim> rij = pi.x - pj.x;
                    pair.accumulate(pi, pj, rij, dot(rij, rij), densitySum, diffusionSum, acceleration);
                }
            }
        }, cutRows, pi.x);

        const int groups = S::bodies ? s.groups : 1;
        // Fixed walls hold back the hydrostatic pressure, so their strength follows the depth (eps(z));
        // a moving body drives the fluid and must not sink through the surface layer: full strength.
        const Real wallEps = wall.depthFactor(pi.x);
        bool behind = false;
        for (int g = 0; g < groups; ++g) {
            const Real depthEps = g == 0 ? wallEps : Real(1);
            const SolidGroupView<Real, Dim>& group = s.group[g];
            const Vec<Real, Dim> xg = pi.x - group.displacement;
            const Vec<Real, Dim> ug = pi.u - group.velocity;
            int cg[Dim];
            group.grid.coords(xg, cg);
            group.grid.forNeighbourRanges(cg, group.cellStart, [&](int begin, int end) {
                for (int k = begin; k < end; ++k)
                    behind |= wall.accumulate(xg - load<Real, Dim>(s.x, k), load<Real, Dim>(s.normal, k), ug, depthEps,
                                              acceleration);
            });
        }

        acceleration += gravity;
        f.behindWall[i] = behind;
        store<Real, Dim>(f.a, i, acceleration);
        f.drho[i] = pi.rho * densitySum + diffusionSum;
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

// Guards after each step, cheap enough for every step (one pass over x, u, rho and the wall flag):
// 4 = a non-finite value, 3 = a particle outside the domain, 2 = a particle behind a wall (flagged by
// the midpoint rates), 1 = density outside [rho0 (1 - band), rho0 (1 + band)]. The max over particles
// is the worst violation (0: all good).
template <class Real, int Dim>
struct GuardCheck {
    FluidView<Real, Dim> f;
    Real lo[Dim], hi[Dim];
    Real rhoMin, rhoMax;
    bool skipGhosts;   // a ghost is checked by the rank that owns it
    SPH_HD SPH_INLINE Real code(int i) const {
        if (skipGhosts && f.id[i] < 0) return Real(0);
        const Packed4<Real> xRho = f.xRho[i], uP = f.uP[i];
        const Real rho = xRho.v[3];
        bool finite = rho == rho && mabs(rho) < Real(1e30);
        bool inside = true;
        for (int d = 0; d < Dim; ++d) {
            const Real x = xRho.v[d], u = uP.v[d];
            finite = finite && x == x && u == u && mabs(u) < Real(1e30);
            inside = inside && x >= lo[d] && x <= hi[d];
        }
        if (!finite) return Real(4);
        if (!inside) return Real(3);
        if (f.behindWall[i]) return Real(2);
        return rho < rhoMin || rho > rhoMax ? Real(1) : Real(0);
    }
    SPH_HD void operator()(int i, Real& worst, Real& unused) const {
        worst = code(i);
        unused = Real(0);
    }
};

// RK2 (midpoint) stage 1: from the start state (x0, u0, rho0: the sort left the current state there too)
// to the half step, with the equation of state there.
template <class Real, int Dim>
struct PredictHalfStep {
    FluidView<Real, Dim> f;
    Real halfDt;
    Tait<Real> eos;
    SPH_HD void operator()(int i) const {
        Vec<Real, Dim> x, u;
        for (int d = 0; d < Dim; ++d) {
            x[d] = rk2Midpoint(f.x0[d][i], f.u0[d][i], halfDt);  // the midpoint needs no remainder
            u[d] = rk2Midpoint(f.u0[d][i], f.a[d][i], halfDt);
        }
        const Real rho = rk2Midpoint(f.rho0[i], f.drho[i], halfDt);
        f.xRho[i] = packed<Real, Dim>(x, rho);
        f.storeVelocityAndState(i, u, eos.pressure(rho), eos.soundSpeed(rho));
    }
};

// RK2 stage 2: the full step from the start state with the midpoint rates. The pressure slot keeps the
// midpoint's until the next sort evaluates the equation of state (nothing reads it before).
template <class Real, int Dim>
struct CorrectFullStep {
    FluidView<Real, Dim> f;
    Real dt;
    SPH_HD void operator()(int i) const {
        const Packed4<Real> uP = f.uP[i];
        Vec<Real, Dim> u;
        for (int d = 0; d < Dim; ++d) u[d] = rk2Full(f.u0[d][i], f.a[d][i], dt);
        const Vec<Real, Dim> x = f.advancedPosition(i, dt * vectorPart<Real, Dim>(uP));  // rk2Full with u*
        f.xRho[i] = packed<Real, Dim>(x, rk2Full(f.rho0[i], f.drho[i], dt));
        f.uP[i] = withVectorPart(uP, u);
    }
};

// Symplectic corrector (position Verlet as in DualSPHysics, after Leimkuhler et al.), after the same
// half-step predictor: u_{n+1} = u_n + dt a*, x_{n+1} = x_n + dt (u_n + u_{n+1})/2, and
// rho_{n+1} = rho_n (2 - e)/(2 + e) with e = -(drho/dt)* dt / rho*. Time-reversible; no energy drift.
template <class Real, int Dim>
struct CorrectSymplectic {
    FluidView<Real, Dim> f;
    Real dt;
    SPH_HD void operator()(int i) const {
        Vec<Real, Dim> u, step;
        for (int d = 0; d < Dim; ++d) {
            u[d] = f.u0[d][i] + dt * f.a[d][i];
            step[d] = Real(0.5) * dt * (f.u0[d][i] + u[d]);
        }
        const Vec<Real, Dim> x = f.advancedPosition(i, step);
        const Real e = -f.drho[i] * dt / f.density(i);
        f.xRho[i] = packed<Real, Dim>(x, f.rho0[i] * (Real(2) - e) / (Real(2) + e));
        f.uP[i] = withVectorPart(f.uP[i], u);
    }
};

// A per-particle step that does nothing once the step before has failed its guards (*failed > 0: the word
// that step's corrector reduced them into). The next step is queued before the host has read that word, and
// must leave the failed state, its start and its wall flags as they are, for the diagnosis and the restore.
template <class Real, class Step>
struct UnlessFailed {
    Step step;
    const Real* failed;
    SPH_HD void operator()(int i) const {
        if (!(*failed > Real(0))) step(i);
    }
};
template <class Real, class Step>
UnlessFailed<Real, Step> unlessFailed(const Step& step, const Real* failed) { return {step, failed}; }

// A per-particle step, then a per-particle reduction of what it wrote, in one pass: the particle's fresh
// state is read back from the cache instead of by another loop (the rates with the CFL maxima, the corrector
// with the guards). For the backends' max2Into.
template <class Step, class Reduction>
struct ThenReduce {
    Step step;
    Reduction reduction;
    template <class Real>
    SPH_HD void operator()(int i, Real& a, Real& b) const {
        step(i);
        reduction(i, a, b);
    }
};
template <class Step, class Reduction>
ThenReduce<Step, Reduction> thenReduce(const Step& step, const Reduction& reduction) { return {step, reduction}; }

} // namespace sph
