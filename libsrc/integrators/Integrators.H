// The integrator table (sphSchemes `integrator NAME;`). An integrator is a type with `name`, its coefficients
// (`coeffsName`, `coeffsRequired`, `read`, into PhysicsParameters::integratorCoeffs), `evaluations` (rates a step:
// 2 runs PredictHalfStep and the midpoint rates before the corrector, 1 neither), `keepsPreviousState` (the
// engine keeps the step before's start state for it: integrators/Verlet.H), a per-particle
// `Corrector<Real, Dim>` functor run after the last rates (with the guards; makeCorrector builds it), and
// `advanceHeight` for the moving bodies, so that bodies follow the fluid's scheme. Adding one is its own header
// plus its line here.
// The engine picks the entry at run time: the correctors are small launches, so they do not multiply the
// instantiations of the rates loop.
#pragma once
#include "core/TypeList.H"
#include "integrators/RungeKutta2.H"
#include "integrators/Symplectic.H"
#include "integrators/Verlet.H"

namespace sph {

using Integrators = TypeList<RungeKutta2, Symplectic, Verlet>;

// The corrector of integrator I for one step; firstOrder: the step has no previous state to use, or is the
// periodic first-order one (only integrators that keep a previous state read it).
template <class I, class Real, int Dim>
typename I::template Corrector<Real, Dim> makeCorrector(const FluidView<Real, Dim>& f, Real dt, bool firstOrder) {
    (void)firstOrder;
    if constexpr (I::keepsPreviousState) return {f, dt, firstOrder};
    else return {f, dt};
}

// What the engine branches on, for the entry at `index` of Integrators (run time: the engine carries them all).
struct IntegratorTraits {
    int evaluations = 0;
    bool keepsPreviousState = false;
};
inline IntegratorTraits integratorTraits(int index) {
    IntegratorTraits traits;
    forEachType(Integrators{}, [&](auto integrator, int i) {
        using I = typename decltype(integrator)::type;
        if (i == index) traits = {I::evaluations, I::keepsPreviousState};
    });
    return traits;
}

} // namespace sph
