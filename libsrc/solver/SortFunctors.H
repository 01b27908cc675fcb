// The per-particle work of the sort by cell at the start of each step: the cell of each particle, the gather
// into cell order as the start-of-step state, and that state made current with its equation of state.
#pragma once
#include "eos/Tait.H"
#include "solver/FluidView.H"

namespace sph {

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

// The pressure and sound speed of each particle's current density: between steps, where the corrector left the
// midpoint's in the record (the next sort evaluates them again from the same density, so this changes nothing
// that step reads).
template <class Real, int Dim>
struct CurrentEquationOfState {
    FluidView<Real, Dim> f;
    Tait<Real> eos;
    SPH_HD void operator()(int i) const {
        const Real rho = f.density(i);
        f.storeVelocityAndState(i, f.velocity(i), eos.pressure(rho), eos.soundSpeed(rho));
    }
};

} // namespace sph
