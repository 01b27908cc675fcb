// Verlet as DualSPHysics uses it (Monaghan 1989), one rate evaluation a step (at its start):
//   x_{n+1} = x_n + dt u_n + dt^2/2 a_n,
//   u_{n+1} = u_{n-1} + 2 dt a_n,   rho_{n+1} = rho_{n-1} + 2 dt (drho/dt)_n,
// and every `period` steps (and at a start or restart, where no u_{n-1} is held) the first-order step
//   u_{n+1} = u_n + dt a_n,   rho_{n+1} = rho_n + dt (drho/dt)_n,
// which damps the leapfrog's odd-even mode (u_{n-1} and u_n drift apart; Monaghan). A step is first order when
// Time's step count is a multiple of the period, so a restart at such a step continues the run exactly.
// sphSchemes: `integrator verlet; verletCoeffs { period 40; }` (optional; 40 is DualSPHysics' default).
//
// The previous step's start state (u_{n-1}, rho_{n-1}) is the step before's u0/rho0: the engine keeps a second
// set of those arrays and swaps the two at each sort, so after the sort the old set holds the step before's
// start state in the step before's order, and the corrector reads it through the sort's order (FluidView::order):
// Dim + 1 reals a particle, and only for an integrator with `keepsPreviousState`.
#pragma once
#include <cmath>
#include <cstdint>
#include "dictionary/Coefficients.H"
#include "solver/FluidView.H"

namespace sph {

struct PhysicsParameters;

struct Verlet {
    static constexpr const char* name = "verlet";
    static constexpr const char* coeffsName = "verletCoeffs";
    static constexpr bool coeffsRequired = false;
    static constexpr int evaluations = 1;            // no predictor, no midpoint rates
    static constexpr bool keepsPreviousState = true;
    static constexpr double defaultPeriod = 40;

    static void read(const Dictionary& coeffs, const PhysicsParameters&, Coefficients& c) {
        coeffs.checkKeys({"period"});
        readNumber(coeffs, "period", Bound::positive, c);
        if (c.number("period", 1) < 1 || c.number("period", 1) != std::floor(c.number("period", 1)))
            coeffs.fail("period", "expected a whole number of steps, at least 1");
    }
    // Whether step number `step` (Time's count, 0 the first) is the periodic first-order one.
    static bool firstOrderAt(const Coefficients& c, std::int64_t step) {
        return step % std::int64_t(c.number("period", defaultPeriod)) == 0;
    }

    template <class Real, int Dim>
    struct Corrector {
        FluidView<Real, Dim> f;
        Real dt;
        bool firstOrder;   // the periodic (and restarting) u_n + dt a_n
        SPH_HD void operator()(int i) const {
            const Real span = firstOrder ? dt : Real(2) * dt;
            const int before = firstOrder ? i : f.order[i];   // particle i before the sort (the previous state's order)
            Vec<Real, Dim> u, step;
            for (int d = 0; d < Dim; ++d) {
                u[d] = (firstOrder ? f.u0[d][i] : f.uPrevious[d][before]) + span * f.a[d][i];
                step[d] = dt * (f.u0[d][i] + Real(0.5) * dt * f.a[d][i]);
            }
            const Vec<Real, Dim> x = f.advancedPosition(i, step);
            const Real rhoFrom = firstOrder ? f.rho0[i] : f.rhoPrevious[before];
            f.xRho[i] = packed<Real, Dim>(x, rhoFrom + span * f.drho[i]);
            f.uP[i] = withVectorPart(f.uP[i], u);
        }
    };

    // A body's height follows the fluid's position update Y_{n+1} = Y_n + dt V_n + dt^2/2 A_n, with A_n the motion
    // law's dV/dt taken along the step (V(Y_n + dt V_n) - V_n)/dt: Heun's rule, second order, one rate evaluation of
    // the fluid (the rates see the body at Y_n: mid is the start height).
    template <class Rate>
    static double advanceHeight(double y, double dt, const Rate& rate, double& mid) {
        mid = y;
        const double start = rate(y);
        return y + 0.5 * dt * (start + rate(y + dt * start));
    }
};

} // namespace sph
