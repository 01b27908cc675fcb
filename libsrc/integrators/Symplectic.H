// Symplectic position Verlet as in DualSPHysics (after Leimkuhler et al.), after the RK2 half-step
// predictor (integrators/RungeKutta2.H):
//   u_{n+1} = u_n + dt a*,   x_{n+1} = x_n + dt (u_n + u_{n+1})/2,
//   rho_{n+1} = rho_n (2 - e)/(2 + e),  e = -(drho/dt)* dt / rho*.
// Time-reversible; no energy drift. Two rate evaluations a step, as RK2.
#pragma once
#include <cmath>
#include "integrators/RungeKutta2.H"

namespace sph {

struct Symplectic : TwoStageIntegrator {
    static constexpr const char* name = "symplectic";

    template <class Real, int Dim>
    struct Corrector {
        FluidView<Real, Dim> f;
        Real dt;
        SPH_HD void operator()(int i) const {
            Vec<Real, Dim> u, step;
            for (int d = 0; d < Dim; ++d) {
                u[d] = f.u0[d][i] + dt * f.a[d][i];
                step[d] = Real(0.5) * dt * (f.u0[d][i] + u[d]);
            }
            const Vec<Real, Dim> x = f.advancedPosition(i, step);
            const Real e = -f.drho[i] * dt / f.density(i);
            f.xRho[i] = packed<Real, Dim>(x, f.rho0[i] * (Real(2) - e) / (Real(2) + e));
            f.uP[i] = withVectorPart(f.uP[i], u);
        }
    };

    // A body's height: the fluid's position update x_{n+1} = x_n + dt (u_n + u_{n+1})/2 with the motion law's
    // velocities u = rate(Y) at both ends, i.e. the trapezoidal rule (second order and time-symmetric, as the
    // fluid's scheme), solved by fixed-point iteration from the explicit midpoint step (the contraction
    // factor is dt |rate'| / 2, about 1e-4 for the Scott Russell box). The midpoint height, where the
    // midpoint rates see the body, is the predictor's, as the fluid's.
    template <class Rate>
    static double advanceHeight(double y, double dt, const Rate& rate, double& mid) {
        const double start = rate(y);
        mid = y + 0.5 * dt * start;
        double next = y + dt * rate(mid);
        for (int iteration = 0; iteration < 20; ++iteration) {
            const double better = y + 0.5 * dt * (start + rate(next));
            const bool converged = std::abs(better - next) <= 1e-15 * std::max(1.0, std::abs(next));
            next = better;
            if (converged) break;
        }
        return next;
    }
};

} // namespace sph
