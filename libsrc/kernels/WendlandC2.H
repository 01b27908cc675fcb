// Wendland C2 kernel (Wendland 1995), support 2h: W = sigma (1 - q/2)^4 (2q + 1), with
// sigma = 7/(4 pi h^2) in 2D and 21/(16 pi h^3) in 3D. Smoother than the cubic spline and free of
// pairing instability, so particles stay more ordered at the same h/dp.
#pragma once
#include "core/Math.H"

namespace sph {

template <class Real, int Dim>
struct WendlandC2 {
    Real invH;
    Real sigma;
    Real gradScale;   // -5 sigma / h^2

    static constexpr const char* name = "wendlandC2";

    WendlandC2() = default;
    explicit WendlandC2(double h) {
        const double pi = 3.14159265358979323846;
        const double s = Dim == 2 ? 7.0 / (4.0 * pi * h * h) : 21.0 / (16.0 * pi * h * h * h);
        invH = Real(1.0 / h);
        sigma = Real(s);
        gradScale = Real(-5.0 * s / (h * h));
    }

    SPH_HD SPH_INLINE Real value(Real r) const {
        const Real q = r * invH;
        if (q >= Real(2)) return Real(0);
        const Real t = Real(1) - Real(0.5) * q;
        const Real t2 = t * t;
        return sigma * t2 * t2 * (Real(2) * q + Real(1));
    }

    // (dW/dr) / r = -5 sigma / h^2 (1 - q/2)^3, at the squared distance r2 (as CubicSpline).
    SPH_HD SPH_INLINE Real gradFactor(Real r2) const {
        const Real q = msqrt(r2) * invH;
        if (q >= Real(2)) return Real(0);
        const Real t = Real(1) - Real(0.5) * q;
        return gradScale * t * t * t;
    }
};

} // namespace sph
