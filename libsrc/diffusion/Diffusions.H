// The density diffusion table (sphSchemes `densityDiffusion NAME;` with its `<name>Coeffs`). An entry is a type
// with `name`, `coeffsName`/`coeffsRequired` and `read` (into PhysicsParameters::diffusionCoeffs), a constructor
// from PhysicsParameters, `inUse` (false: the first entry, none, runs instead) and the pair term `add`
// (interactions/FluidPair.H). Adding one is its own header plus its line here.
#pragma once
#include "core/TypeList.H"
#include "diffusion/DeltaSPH.H"
#include "diffusion/NoDiffusion.H"

namespace sph {

template <class Real, int Dim>
using Diffusions = TypeList<NoDiffusion<Real, Dim>, DeltaSPH<Real, Dim>>;

} // namespace sph
