// The boundary table (sphSchemes `boundary NAME;` with its `<name>Coeffs`). An entry is a type with `name`,
// `coeffsName`/`coeffsRequired` and `read` (into PhysicsParameters::boundaryCoeffs), a constructor from
// PhysicsParameters, `layout(p)`: the layers sphMakeCase makes (boundaries/WallLayout.H), and what the rates
// loop asks of the boundary particles: `depthFactor(x)` once per fluid particle and `interact(...)` per boundary
// neighbour (solver/Rates.H). An entry with `carriesPressure` also has an `Extrapolation<Kernel>` functor the
// engine runs over its wall particles before each evaluation (their state in SolidView's wall arrays), and its
// particles are neighbours within `support2` (interact does nothing beyond it: the rates loop may skip them). Adding
// one is its own header plus its line here; each entry is a compile-time choice, so one boundary kind costs the
// others nothing.
#pragma once
#include "boundaries/DummyWall.H"
#include "boundaries/MdbcWall.H"
#include "boundaries/RepulsiveWall.H"
#include "core/TypeList.H"

namespace sph {

template <class Real, int Dim>
using Boundaries = TypeList<RepulsiveWall<Real, Dim>, DummyWall<Real, Dim>, MdbcWall<Real, Dim>>;

} // namespace sph
