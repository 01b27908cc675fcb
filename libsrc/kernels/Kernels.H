// The kernel table: every smoothing kernel the schemes can select (sphSchemes `kernel NAME;`). A kernel is a
// type with `name`, a constructor from h, value(r) and gradFactor(r^2) (kernels/CubicSpline.H); adding one is
// its own header plus its line here (core/TypeList.H).
#pragma once
#include "core/TypeList.H"
#include "kernels/CubicSpline.H"
#include "kernels/WendlandC2.H"

namespace sph {

template <class Real, int Dim>
using Kernels = TypeList<CubicSpline<Real, Dim>, WendlandC2<Real, Dim>>;

} // namespace sph
