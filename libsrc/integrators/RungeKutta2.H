// Second-order Runge-Kutta (explicit midpoint), the seed's integrator: for dy/dt = f(y),
//   y* = y_n + dt/2 f(y_n),   y_{n+1} = y_n + dt f(y*).
// Positions use the midpoint velocity, so x_{n+1} = x_n + dt u*. Two rate evaluations a step: at the start
// (which also gives the CFL maxima) and at the midpoint. The half-step predictor is shared with the
// symplectic scheme (integrators/Symplectic.H).
#pragma once
#include "core/Qualifiers.H"
#include "dictionary/Coefficients.H"
#include "eos/Tait.H"
#include "solver/FluidView.H"

namespace sph {

template <class Real>
SPH_HD SPH_INLINE Real rk2Midpoint(Real start, Real rate, Real halfDt) { return start + halfDt * rate; }

template <class Real>
SPH_HD SPH_INLINE Real rk2Full(Real start, Real midpointRate, Real dt) { return start + dt * midpointRate; }

// Stage 1: from the start state (x0, u0, rho0: the sort left the current state there too) to the half
// step, with the equation of state there.
template <class Real, int Dim>
struct PredictHalfStep {
    FluidView<Real, Dim> f;
    Real halfDt;
    Tait<Real> eos;
    SPH_HD void operator()(int i) const {
        Vec<Real, Dim> x, u;
        for (int d = 0; d < Dim; ++d) {
            x[d] = rk2Midpoint(f.x0[d][i], f.u0[d][i], halfDt);  // the midpoint needs no remainder
            u[d] = rk2Midpoint(f.u0[d][i], f.a[d][i], halfDt);
        }
        const Real rho = rk2Midpoint(f.rho0[i], f.drho[i], halfDt);
        f.xRho[i] = packed<Real, Dim>(x, rho);
        f.storeVelocityAndState(i, u, eos.pressure(rho), eos.soundSpeed(rho));
    }
};

// What the two-stage integrators (this one and integrators/Symplectic.H) share as entries of the table
// (integrators/Integrators.H): no coefficients, two rate evaluations a step, no previous state kept.
struct TwoStageIntegrator {
    static constexpr const char* coeffsName = nullptr;
    static constexpr bool coeffsRequired = false;
    static constexpr int evaluations = 2;   // the start's rates and the midpoint's (after PredictHalfStep)
    static constexpr bool keepsPreviousState = false;
    template <class Parameters>
    static void read(const Dictionary&, const Parameters&, Coefficients&) {}
};

struct RungeKutta2 : TwoStageIntegrator {
    static constexpr const char* name = "rungeKutta2";

    // Stage 2: the full step from the start state with the midpoint rates. The pressure slot keeps the
    // midpoint's until the next sort evaluates the equation of state (nothing reads it before).
    template <class Real, int Dim>
    struct Corrector {
        FluidView<Real, Dim> f;
        Real dt;
        SPH_HD void operator()(int i) const {
            const Packed4<Real> uP = f.uP[i];
            Vec<Real, Dim> u;
            for (int d = 0; d < Dim; ++d) u[d] = rk2Full(f.u0[d][i], f.a[d][i], dt);
            const Vec<Real, Dim> x = f.advancedPosition(i, dt * vectorPart<Real, Dim>(uP));  // rk2Full with u*
            f.xRho[i] = packed<Real, Dim>(x, rk2Full(f.rho0[i], f.drho[i], dt));
            f.uP[i] = withVectorPart(uP, u);
        }
    };

    // A body's height dY/dt = rate(Y) (bodies/BodyMotion.H), on the host in double: returns Y_{n+1}, and the
    // midpoint height, where the midpoint rates see the body, through mid.
    template <class Rate>
    static double advanceHeight(double y, double dt, const Rate& rate, double& mid) {
        mid = y + 0.5 * dt * rate(y);
        return y + dt * rate(mid);
    }
};

} // namespace sph
