// Second-order Runge-Kutta (explicit midpoint), the seed's integrator: for dy/dt = f(y),
//   y* = y_n + dt/2 f(y_n),   y_{n+1} = y_n + dt f(y*).
// Positions use the midpoint velocity, so x_{n+1} = x_n + dt u*.
#pragma once
#include "core/Qualifiers.H"

namespace sph {

template <class Real>
SPH_HD SPH_INLINE Real rk2Midpoint(Real start, Real rate, Real halfDt) { return start + halfDt * rate; }

template <class Real>
SPH_HD SPH_INLINE Real rk2Full(Real start, Real midpointRate, Real dt) { return start + dt * midpointRate; }

// The same scheme for a host-side scalar ODE (a body's height): returns y_{n+1}, and y* through mid.
template <class Rate>
inline double rk2Scalar(double y, double dt, const Rate& rate, double& mid) {
    mid = y + 0.5 * dt * rate(y);
    return y + dt * rate(mid);
}

} // namespace sph
