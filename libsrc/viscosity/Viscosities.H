// The viscosity table (sphSchemes `viscosity NAME;` with its `<name>Coeffs`). An entry is a type with `name`,
// `coeffsName`/`coeffsRequired` and `read` (its sub-dictionary's keys, into PhysicsParameters::viscosityCoeffs),
// a constructor from PhysicsParameters that derives its constants, `inUse` (false: the scene runs the first
// entry, none, and pays nothing), and the pair terms withPressureTerm and addVelocityTerm (interactions/
// FluidPair.H). Adding one is its own header plus its line here. The first entry is the one without a term.
#pragma once
#include "core/TypeList.H"
#include "viscosity/ArtificialViscosity.H"
#include "viscosity/LaminarViscosity.H"
#include "viscosity/NoViscosity.H"

namespace sph {

template <class Real, int Dim>
using Viscosities = TypeList<NoViscosity<Real, Dim>, ArtificialViscosity<Real, Dim>, LaminarViscosity<Real, Dim>>;

} // namespace sph
