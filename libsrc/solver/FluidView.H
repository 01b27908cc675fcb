// What a per-particle functor sees of the particles: raw pointers to the engine's arrays, copied by value into
// kernels (the fluid), and the boundary particles' groups (the fixed walls and each moving body).
#pragma once
#include "core/Vec.H"
#include "grid/CellGrid.H"
#include "integrators/CompensatedSum.H"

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
    // Float only: the rounding remainders of x and x0 (integrators/CompensatedSum.H).
    Real* xLow[Dim];
    Real* xLow0[Dim];
    // Integrators that keep the previous step's start state (integrators/Verlet.H): u_{n-1} and rho_{n-1}, still in
    // the step before's order, which the sort's order maps to (particle i was order[i] before the sort). Null else.
    const Real* uPrevious[Dim];
    const Real* rhoPrevious;
    const int* order;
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
    const unsigned char* occupiedAround;   // CellGrid::occupiedAround: a fluid particle far from the group skips it
    Vec<Real, Dim> displacement;
    Vec<Real, Dim> velocity;
};

constexpr int maxSolidGroups = 5;  // the walls and up to four moving bodies

template <class Real, int Dim>
struct SolidView {
    const Real* x[Dim];
    const Real* normal[Dim];
    // A boundary kind that carries pressure (boundaries/DummyWall.H): each boundary particle's extrapolated
    // density, pressure, sound speed and velocity, written before each evaluation; null otherwise.
    Real* wallRho;
    Real* wallP;
    Real* wallC;
    Real* wallU[Dim];
    // A boundary kind with ghost nodes (boundaries/MdbcWall.H): each boundary particle's depth behind its surface.
    const Real* depth;
    int groups;
    SolidGroupView<Real, Dim> group[maxSolidGroups];
};

} // namespace sph
