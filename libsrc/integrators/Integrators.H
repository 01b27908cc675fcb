// The integrator table (sphSchemes `integrator NAME;`). An integrator is a type with `name`, a per-particle
// `Corrector<Real, Dim>` functor run after the midpoint rates (with the guards), and `advanceHeight` for the
// moving bodies, so that bodies follow the fluid's scheme. Adding one is its own header plus its line here.
// The engine picks the entry at run time: the correctors are small launches, so they do not multiply the
// instantiations of the rates loop.
#pragma once
#include "core/TypeList.H"
#include "integrators/RungeKutta2.H"
#include "integrators/Symplectic.H"

namespace sph {

using Integrators = TypeList<RungeKutta2, Symplectic>;

} // namespace sph
