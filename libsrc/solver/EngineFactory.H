// Turns the run-time scheme choices into template arguments, once, at start. Used by the host and the
// CUDA instantiation files with their backend; the instantiations are kernel (2) x viscosity (3) x
// diffusion (2) x bodies (2) x dimension (2) x precision (2) = 96 per backend.
#pragma once
#include <memory>
#include "core/FatalError.H"
#include "kernels/CubicSpline.H"
#include "kernels/WendlandC2.H"
#include "solver/EngineImpl.H"

namespace sph {

template <class B, class Real, int Dim, class Kernel, Viscosity Viscous, bool Diffusion>
std::unique_ptr<Engine> makeWithBodies(const PhysicsParameters& p) {
    if (p.bodies.empty()) return std::make_unique<EngineImpl<B, Real, Dim, Scheme<Kernel, Viscous, Diffusion, false>>>(p);
    return std::make_unique<EngineImpl<B, Real, Dim, Scheme<Kernel, Viscous, Diffusion, true>>>(p);
}

template <class B, class Real, int Dim, class Kernel, Viscosity Viscous>
std::unique_ptr<Engine> makeWithDiffusion(const PhysicsParameters& p) {
    if (p.diffusive()) return makeWithBodies<B, Real, Dim, Kernel, Viscous, true>(p);
    return makeWithBodies<B, Real, Dim, Kernel, Viscous, false>(p);
}

template <class B, class Real, int Dim, class Kernel>
std::unique_ptr<Engine> makeWithViscosity(const PhysicsParameters& p) {
    if (p.viscosity == "laminar" && p.nu > 0) return makeWithDiffusion<B, Real, Dim, Kernel, Viscosity::laminar>(p);
    if (p.viscosity == "artificial" && p.tau > 0) return makeWithDiffusion<B, Real, Dim, Kernel, Viscosity::artificial>(p);
    return makeWithDiffusion<B, Real, Dim, Kernel, Viscosity::none>(p);
}

template <class B, class Real, int Dim>
std::unique_ptr<Engine> makeWithKernel(const PhysicsParameters& p) {
    if (p.kernel == "cubicSpline") return makeWithViscosity<B, Real, Dim, CubicSpline<Real, Dim>>(p);
    if (p.kernel == "wendlandC2") return makeWithViscosity<B, Real, Dim, WendlandC2<Real, Dim>>(p);
    throw FatalError("unknown kernel '" + p.kernel + "'; expected cubicSpline or wendlandC2");
}

template <class B, class Real>
std::unique_ptr<Engine> makeWithDimension(const PhysicsParameters& p) {
    if (p.dimension == 2) return makeWithKernel<B, Real, 2>(p);
    if (p.dimension == 3) return makeWithKernel<B, Real, 3>(p);
    throw FatalError("dimension must be 2 or 3, got " + std::to_string(p.dimension));
}

template <class B>
std::unique_ptr<Engine> makeEngineOn(int precisionBytes, const PhysicsParameters& p) {
    if (precisionBytes == 4) return makeWithDimension<B, float>(p);
    return makeWithDimension<B, double>(p);
}

} // namespace sph
