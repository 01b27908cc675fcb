// Cubic-spline (M4) kernel, seed Eq. 3, support 2h: W = sigma (1 - 1.5q^2 + 0.75q^3) for q < 1,
// sigma 0.25 (2 - q)^3 for 1 <= q < 2, with sigma = 1/(0.7 pi h^2) in 2D and 1/(pi h^3) in 3D.
#pragma once
#include "core/Math.H"

namespace sph {

template <class Real, int Dim>
struct CubicSpline {
    Real invH;
    Real sigma;        // normalisation
    Real gradScale;    // sigma / h^2: gradFactor = gradScale * f(q) for q < 1
    Real outerScale;   // -0.75 sigma / h: gradFactor = outerScale (2 - q)^2 / r for 1 <= q < 2
    Real minR2;        // (1e-6 h)^2, below which r2 is taken as this (1/r stays finite)

    static constexpr const char* name = "cubicSpline";

    CubicSpline() = default;
    explicit CubicSpline(double h) {
        const double pi = 3.14159265358979323846;
        const double s = Dim == 2 ? 1.0 / (0.7 * pi * h * h) : 1.0 / (pi * h * h * h);
        invH = Real(1.0 / h);
        sigma = Real(s);
        gradScale = Real(s / (h * h));
        outerScale = Real(-0.75 * s / h);
        minR2 = Real(1e-12 * h * h);
    }

    SPH_HD SPH_INLINE Real value(Real r) const {
        const Real q = r * invH;
        if (q < Real(1)) return sigma * (Real(1) - Real(1.5) * q * q + Real(0.75) * q * q * q);
        if (q < Real(2)) {
            const Real t = Real(2) - q;
            return sigma * Real(0.25) * t * t * t;
        }
        return Real(0);
    }

    // (dW/dr) / r at the squared distance r2, so that grad_i W_ij = r_ij * gradFactor(|r_ij|^2). It takes r^2
    // because the outer piece needs 1/r: one reciprocal square root gives r and 1/r, where a square root
    // and a division were two of the GPU's special-function instructions per pair. Finite at r = 0 (there
    // q is 1e-6 instead of 0: the inner piece differs from its limit by 2e-6 of it). Both pieces and a
    // select, not branches: a GPU warp's threads hold neighbours on both sides of q = 1, so the warp ran
    // both branches anyway.
    SPH_HD SPH_INLINE Real gradFactor(Real r2) const {
        const Real invR = mrsqrt(mmax(r2, minR2));
        const Real q = r2 * invR * invH;
        const Real t = mmax(Real(2) - q, Real(0));
        const Real inner = gradScale * (Real(-3) + Real(2.25) * q);
        const Real outer = outerScale * t * t * invR;
        return q < Real(1) ? inner : outer;
    }
};

} // namespace sph
