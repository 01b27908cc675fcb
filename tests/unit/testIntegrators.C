// The integrators' order of accuracy, measured on the real per-particle functors (integrators/RungeKutta2.H,
// Symplectic.H, Verlet.H) driven as the engine drives them (solver/EngineImpl.H: the sort makes the start state,
// rates, and for a two-stage integrator PredictHalfStep and rates at the midpoint, then the corrector), with rates
// that have exact solutions:
//   a harmonic well a = -omega^2 x with drho/dt = -lambda rho: the global error at a fixed time falls as dt^2
//     for position, velocity and density (the symplectic density update rho_n (2 - e)/(2 + e) included; Verlet
//     with and without its periodic first-order step);
//   free fall, a constant: every scheme is exact (the third derivative is zero), to round-off;
// and the bodies' scalar ODE (advanceHeight) on dy/dt = -k y: second order for all.
#include <gtest/gtest.h>
#include <array>
#include <cmath>
#include <string>
#include <vector>
#include "integrators/Integrators.H"
#include "solver/Parameters.H"
#include "solver/SortFunctors.H"

using namespace sph;

namespace {

template <int Dim>
struct StartState {
    std::array<double, Dim> x, u;
    double rho;
};

// A handful of particles at different phases of the well (so that no error component happens to vanish).
template <int Dim>
std::vector<StartState<Dim>> startStates() {
    const double rows[4][7] = {{0.3, -0.2, 0.45, 0.1, 0.5, -0.25, 1010},
                               {-0.45, 0.05, 0.2, -0.3, 0.2, 0.4, 995},
                               {0.12, 0.4, -0.35, 0.6, -0.1, 0.15, 1002},
                               {0.05, -0.5, 0.1, -0.55, -0.35, 0.3, 1000}};
    std::vector<StartState<Dim>> states;
    for (const auto& row : rows) {
        StartState<Dim> s;
        for (int d = 0; d < Dim; ++d) {
            s.x[d] = row[d];
            s.u[d] = row[3 + d];
        }
        s.rho = row[6];
        states.push_back(s);
    }
    return states;
}

// The fluid arrays an engine keeps (solver/EngineImpl.H), on the host, loaded as uploadFluid loads them.
template <class Real, int Dim>
struct HostFluid {
    static constexpr bool compensated = FluidView<Real, Dim>::compensated;
    int n;
    std::vector<Packed4<Real>> xRho, uP;
    std::vector<Real> c, rho0, drho;
    std::array<std::vector<Real>, Dim> x0, u0, a, xLow, xLow0, uPrevious;
    std::vector<Real> rhoPrevious;
    std::vector<int> id, idSpare, cell, behindWall, order;
    CellGrid<Real, Dim> grid;
    std::int64_t steps = 0;   // Time's step count (Verlet's period counts it)
    int evaluations = 0;      // rate evaluations made
    bool previousHeld = false;
    Coefficients integratorCoeffs;

    explicit HostFluid(const std::vector<StartState<Dim>>& start) : n(static_cast<int>(start.size())) {
        xRho.resize(n);
        uP.resize(n);
        for (auto* v : {&c, &rho0, &drho, &rhoPrevious}) v->assign(n, Real(0));
        for (int d = 0; d < Dim; ++d)
            for (auto* v : {&x0[d], &u0[d], &a[d], &xLow[d], &xLow0[d], &uPrevious[d]}) v->assign(n, Real(0));
        for (auto* v : {&id, &idSpare, &cell, &behindWall, &order}) v->assign(n, 0);
        for (int i = 0; i < n; ++i) {
            Vec<Real, Dim> x, u;
            for (int d = 0; d < Dim; ++d) {
                x[d] = Real(start[i].x[d]);
                u[d] = Real(start[i].u[d]);
                if (compensated) xLow[d][i] = Real(start[i].x[d] - double(x[d]));
            }
            xRho[i] = packed<Real, Dim>(x, Real(start[i].rho));
            uP[i] = packed<Real, Dim>(u, Real(0));
            order[i] = id[i] = i;   // the sort's order: these few particles keep theirs
        }
        const double lo[3] = {-10, -10, -10}, hi[3] = {10, 10, 10};
        grid = CellGrid<Real, Dim>::forSupport(lo, hi, 1.0, 1);
    }

    FluidView<Real, Dim> view() {
        FluidView<Real, Dim> v;
        v.n = n;
        v.xRho = xRho.data();
        v.uP = uP.data();
        v.c = c.data();
        for (int d = 0; d < Dim; ++d) {
            v.x0[d] = x0[d].data();
            v.u0[d] = u0[d].data();
            v.a[d] = a[d].data();
            v.xLow[d] = xLow[d].data();
            v.xLow0[d] = xLow0[d].data();
            v.uPrevious[d] = uPrevious[d].data();
        }
        v.rhoPrevious = rhoPrevious.data();
        v.order = order.data();
        v.rho0 = rho0.data();
        v.drho = drho.data();
        v.id = id.data();
        v.cell = cell.data();
        v.behindWall = behindWall.data();
        return v;
    }

    double position(int i, int d) const { return double(xRho[i].v[d]) + (compensated ? double(xLow[d][i]) : 0.0); }
    double velocity(int i, int d) const { return uP[i].v[d]; }
    double density(int i) const { return xRho[i].v[3]; }
};

// Rates with exact solutions, per component (each axis an independent oscillator or fall).
struct HarmonicWell {
    double omega, lambda;   // a = -omega^2 x, drho/dt = -lambda rho
    double acceleration(int, double x) const { return -omega * omega * x; }
    double densityRate(double rho) const { return -lambda * rho; }
    double position(int, double t, double x, double u) const { return x * std::cos(omega * t) + u / omega * std::sin(omega * t); }
    double velocity(int, double t, double x, double u) const { return -x * omega * std::sin(omega * t) + u * std::cos(omega * t); }
    double density(double t, double rho) const { return rho * std::exp(-lambda * t); }
};

struct FreeFall {
    std::array<double, 3> g;
    double acceleration(int d, double) const { return g[d]; }
    double densityRate(double) const { return 0; }
    double position(int d, double t, double x, double u) const { return x + u * t + 0.5 * g[d] * t * t; }
    double velocity(int d, double t, double, double u) const { return u + g[d] * t; }
    double density(double, double rho) const { return rho; }
};

// What EvaluateRates stores, from the current records (the start state, then the midpoint).
template <class Real, int Dim, class Motion>
void evaluateRates(HostFluid<Real, Dim>& f, const Motion& m) {
    ++f.evaluations;
    for (int i = 0; i < f.n; ++i) {
        for (int d = 0; d < Dim; ++d) f.a[d][i] = Real(m.acceleration(d, f.xRho[i].v[d]));
        f.drho[i] = Real(m.densityRate(f.xRho[i].v[3]));
    }
}

// Water's equation of state, c0 = 20 m/s: the predictor evaluates it at the midpoint (these rates ignore it).
template <class Real>
Tait<Real> water() {
    return Tait<Real>(1000, 1000 * 20.0 * 20.0 / 7, 7, 0);
}

// The start of a step as EngineImpl::step takes it: the sort makes the current state the start state (x0, u0,
// rho0; for an integrator that keeps the previous state the old start state becomes the previous one first, as
// EngineImpl::swapSortedSets), and the rates there.
template <bool keepsPreviousState, class Real, int Dim, class Motion>
void startStep(HostFluid<Real, Dim>& f, const Motion& m) {
    if (keepsPreviousState) {
        std::swap(f.u0, f.uPrevious);
        std::swap(f.rho0, f.rhoPrevious);
    }
    const FluidView<Real, Dim> v = f.view();
    const Tait<Real> eos = water<Real>();
    for (int i = 0; i < f.n; ++i) GatherSorted<Real, Dim>{v, f.order.data(), f.idSpare.data(), f.grid}(i);
    for (int i = 0; i < f.n; ++i) LoadStartState<Real, Dim>{v, eos}(i);
    evaluateRates(f, m);
}

// The first half of a two-stage step: the start, then the predictor to the midpoint.
template <class Real, int Dim, class Motion>
void predict(HostFluid<Real, Dim>& f, const Motion& m, double dt) {
    startStep<false>(f, m);
    for (int i = 0; i < f.n; ++i) PredictHalfStep<Real, Dim>{f.view(), Real(0.5 * dt), water<Real>()}(i);
}

// A whole step, as EngineImpl::step: the start, for two stages the predictor and the midpoint rates, then the
// integrator's corrector from the start state.
template <class Integrator, class Real, int Dim, class Motion>
void step(HostFluid<Real, Dim>& f, const Motion& m, double dt) {
    bool firstOrder = !f.previousHeld;
    if constexpr (Integrator::keepsPreviousState) firstOrder = firstOrder || Integrator::firstOrderAt(f.integratorCoeffs, f.steps);
    if (Integrator::evaluations == 2) predict(f, m, dt);
    else startStep<Integrator::keepsPreviousState>(f, m);
    if (Integrator::evaluations == 2) evaluateRates(f, m);
    const FluidView<Real, Dim> v = f.view();
    for (int i = 0; i < f.n; ++i) makeCorrector<Integrator>(v, Real(dt), firstOrder)(i);
    f.previousHeld = true;
    ++f.steps;
}

struct Errors {
    double position = 0, velocity = 0, density = 0;   // the largest over particles and components
};

template <class Integrator, class Real, int Dim, class Motion>
Errors errorsAt(double endTime, int steps, const Motion& m, const std::vector<StartState<Dim>>& start = startStates<Dim>(),
                const Coefficients& coeffs = Coefficients()) {
    HostFluid<Real, Dim> f(start);
    f.integratorCoeffs = coeffs;
    for (int n = 0; n < steps; ++n) step<Integrator>(f, m, endTime / steps);
    EXPECT_EQ(f.evaluations, Integrator::evaluations * steps) << Integrator::name;
    Errors e;
    for (int i = 0; i < f.n; ++i) {
        for (int d = 0; d < Dim; ++d) {
            const StartState<Dim>& s = start[i];
            e.position = std::max(e.position, std::abs(f.position(i, d) - m.position(d, endTime, s.x[d], s.u[d])));
            e.velocity = std::max(e.velocity, std::abs(f.velocity(i, d) - m.velocity(d, endTime, s.x[d], s.u[d])));
        }
        e.density = std::max(e.density, std::abs(f.density(i) - m.density(endTime, start[i].rho)));
    }
    return e;
}

// log2(e(dt)/e(dt/2)) within 2 +- 0.1 over dt, dt/2, dt/4, dt/8.
void expectSecondOrder(const std::vector<double>& errors, const std::string& what) {
    for (std::size_t k = 0; k + 1 < errors.size(); ++k) {
        const double slope = std::log2(errors[k] / errors[k + 1]);
        EXPECT_NEAR(slope, 2.0, 0.1) << what << ", halving " << k << ": errors " << errors[k] << ", " << errors[k + 1];
    }
}

// omega dt = 0.05 .. 0.00625 to t = 1 (two radians): well inside the asymptotic range, far above round-off.
template <class Integrator, int Dim>
void expectSecondOrderInTheWell(const Coefficients& coeffs = Coefficients()) {
    const HarmonicWell well{2.0, 0.8};
    std::vector<double> x, u, rho;
    for (int steps : {40, 80, 160, 320}) {
        const Errors e = errorsAt<Integrator, double, Dim>(1.0, steps, well, startStates<Dim>(), coeffs);
        x.push_back(e.position);
        u.push_back(e.velocity);
        rho.push_back(e.density);
    }
    const std::string what = std::string(Integrator::name) + " " + std::to_string(Dim) + "D";
    expectSecondOrder(x, what + " position");
    expectSecondOrder(u, what + " velocity");
    expectSecondOrder(rho, what + " density");
}

// Free fall from the particles' start states, an uneven number of steps (dt not a power of two, so it rounds).
template <class Integrator, class Real, int Dim>
Errors freeFallErrors() {
    return errorsAt<Integrator, Real, Dim>(0.9, 37, FreeFall{{0.3, -9.81, Dim == 3 ? -0.4 : 0.0}});
}

// The particles 4 m out, creeping (a few mm/s, falling at 1e-3 g): there a float's spacing is 4.8e-7 m, and each
// step of about 1e-4 m would lose up to half of it without the position's remainder (integrators/CompensatedSum.H).
template <class Integrator, class Real, int Dim>
Errors creepingFarOutErrors() {
    std::vector<StartState<Dim>> start = startStates<Dim>();
    for (StartState<Dim>& s : start)
        for (int d = 0; d < Dim; ++d) {
            s.x[d] += 4;
            s.u[d] *= 1e-2;
        }
    return errorsAt<Integrator, Real, Dim>(0.9, 37, FreeFall{{3e-4, -9.81e-3, Dim == 3 ? -4e-4 : 0.0}}, start);
}

// The predictor's midpoint, y + dt/2 rate(y), with the equation of state of its density in the (u, p) record and
// the sound speed in the record's spare slot (2D) or the c array (3D), where the midpoint rates read them.
template <int Dim>
void expectMidpointState() {
    const HarmonicWell well{2.0, 0.8};
    const double dt = 0.01;
    const std::vector<StartState<Dim>> start = startStates<Dim>();
    HostFluid<double, Dim> f(start);
    predict(f, well, dt);
    const Tait<double> eos = water<double>();
    const FluidView<double, Dim> v = f.view();
    for (int i = 0; i < f.n; ++i) {
        const StartState<Dim>& s = start[i];
        for (int d = 0; d < Dim; ++d) {
            EXPECT_DOUBLE_EQ(f.position(i, d), s.x[d] + 0.5 * dt * s.u[d]);
            EXPECT_DOUBLE_EQ(f.velocity(i, d), s.u[d] + 0.5 * dt * well.acceleration(d, s.x[d]));
        }
        const double rho = s.rho + 0.5 * dt * well.densityRate(s.rho);
        EXPECT_DOUBLE_EQ(f.density(i), rho);
        EXPECT_DOUBLE_EQ(f.uP[i].v[3], eos.pressure(rho)) << Dim << "D";
        EXPECT_DOUBLE_EQ(v.soundSpeed(f.uP[i], i), eos.soundSpeed(rho)) << Dim << "D";
    }
}

// dy/dt = -k y from y = 1 to t = 1: the error of Y(1) against exp(-k); the midpoint height each step is the
// predictor's, y + dt/2 rate(y), for both integrators (the midpoint rates see the body there).
template <class Integrator>
double heightError(int steps) {
    const double k = 1.3, dt = 1.0 / steps;
    const auto rate = [k](double y) { return -k * y; };
    double y = 1, mid = 0;
    for (int n = 0; n < steps; ++n) {
        const double before = y;
        y = Integrator::advanceHeight(y, dt, rate, mid);
        // The rates see the body at the midpoint (two stages) or at the start (one).
        EXPECT_DOUBLE_EQ(mid, Integrator::evaluations == 2 ? before + 0.5 * dt * rate(before) : before) << Integrator::name;
    }
    return std::abs(y - std::exp(-k));
}

template <class Integrator>
void expectSecondOrderHeight() {
    std::vector<double> errors;
    for (int steps : {10, 20, 40, 80}) errors.push_back(heightError<Integrator>(steps));
    expectSecondOrder(errors, std::string(Integrator::name) + " advanceHeight");
}

} // namespace

TEST(Integrators, RungeKutta2IsSecondOrderInAHarmonicWell) {
    expectSecondOrderInTheWell<RungeKutta2, 2>();
    expectSecondOrderInTheWell<RungeKutta2, 3>();
}

TEST(Integrators, SymplecticIsSecondOrderInAHarmonicWell) {
    expectSecondOrderInTheWell<Symplectic, 2>();
    expectSecondOrderInTheWell<Symplectic, 3>();
}

// Verlet without the periodic first-order step (a period beyond the run: only the first step is Euler's, which
// errs by dt^2 once) is second order; the start's Euler step and the leapfrog's second mode do not spoil it.
TEST(Integrators, VerletIsSecondOrderInAHarmonicWellWithoutItsPeriodicStep) {
    Coefficients coeffs;
    coeffs.numbers["period"] = 1e6;
    expectSecondOrderInTheWell<Verlet, 2>(coeffs);
    expectSecondOrderInTheWell<Verlet, 3>(coeffs);
}

// With the periodic first-order step every `period` steps the measured slopes (40..320 steps, period 40) are
// irregular: velocity 1.94-1.99, position and density 1.15-2.6 (the Euler step's share is fixed, 1/period, so
// asymptotically first order); what holds is that each error stays well below Euler's (period 1: Euler every step).
TEST(Integrators, VerletWithItsPeriodicStepIsFarBelowEuler) {
    Coefficients every40, every1;
    every40.numbers["period"] = 40;
    every1.numbers["period"] = 1;
    const HarmonicWell well{2.0, 0.8};
    for (int steps : {40, 80, 160, 320}) {
        const Errors verlet = errorsAt<Verlet, double, 2>(1.0, steps, well, startStates<2>(), every40);
        const Errors euler = errorsAt<Verlet, double, 2>(1.0, steps, well, startStates<2>(), every1);
        EXPECT_LT(verlet.velocity, 0.2 * euler.velocity) << steps << " steps";
        EXPECT_LT(verlet.position, 0.2 * euler.position) << steps << " steps";
    }
}

// The periodic step is at Time's step counts that are multiples of the period (step 0 included), and it is Euler's:
// one step from a known state with period 1 is u + dt a, rho + dt drho, x + dt u + dt^2/2 a exactly.
TEST(Integrators, VerletPeriodicStepIsFirstOrderAtMultiplesOfThePeriod) {
    Coefficients c;
    c.numbers["period"] = 40;
    EXPECT_TRUE(Verlet::firstOrderAt(c, 0));
    EXPECT_FALSE(Verlet::firstOrderAt(c, 1));
    EXPECT_FALSE(Verlet::firstOrderAt(c, 39));
    EXPECT_TRUE(Verlet::firstOrderAt(c, 80));
    EXPECT_TRUE(Verlet::firstOrderAt(Coefficients(), std::int64_t(Verlet::defaultPeriod)));
    const HarmonicWell well{2.0, 0.8};
    const double dt = 0.01;
    const std::vector<StartState<2>> start = startStates<2>();
    HostFluid<double, 2> euler(start);
    step<Verlet>(euler, well, dt);   // the first step is first order whatever the period
    for (int i = 0; i < euler.n; ++i) {
        const StartState<2>& s = start[i];
        for (int d = 0; d < 2; ++d) {
            const double a = well.acceleration(d, s.x[d]);
            EXPECT_DOUBLE_EQ(euler.velocity(i, d), s.u[d] + dt * a);
            EXPECT_DOUBLE_EQ(euler.position(i, d), s.x[d] + dt * (s.u[d] + 0.5 * dt * a));
        }
        EXPECT_DOUBLE_EQ(euler.density(i), s.rho + dt * well.densityRate(s.rho));
    }
    // The second step is the leapfrog from the first's start: u_2 = u_0 + 2 dt a_1.
    std::vector<double> x1(euler.n);
    for (int i = 0; i < euler.n; ++i) x1[i] = euler.position(i, 0);
    step<Verlet>(euler, well, dt);
    for (int i = 0; i < euler.n; ++i) EXPECT_DOUBLE_EQ(euler.velocity(i, 0), start[i].u[0] + 2 * dt * well.acceleration(0, x1[i]));
}

// Exact to round-off: 37 steps of positions about 1 m and velocities about 9 m/s, a few 1e-16 each (1e-15 seen).
TEST(Integrators, FreeFallIsExactForEveryScheme) {
    auto expectExact = [](const Errors& e, const std::string& what) {
        EXPECT_LT(e.position, 1e-13) << what;
        EXPECT_LT(e.velocity, 1e-13) << what;
        EXPECT_EQ(e.density, 0.0) << what;   // no density rate: rho_n (2 - 0)/(2 + 0) and rho_n + 0 are rho_n
    };
    expectExact(freeFallErrors<RungeKutta2, double, 2>(), "rungeKutta2 2D");
    expectExact(freeFallErrors<RungeKutta2, double, 3>(), "rungeKutta2 3D");
    expectExact(freeFallErrors<Symplectic, double, 2>(), "symplectic 2D");
    expectExact(freeFallErrors<Symplectic, double, 3>(), "symplectic 3D");
    expectExact(freeFallErrors<Verlet, double, 2>(), "verlet 2D");   // its first step, Euler's, too
    expectExact(freeFallErrors<Verlet, double, 3>(), "verlet 3D");
}

// In float the creeping fall 4 m out is exact to the velocity's round-off (|u| < 1e-2 m/s: at most 2.3e-10 a
// step, 37 steps, over 0.9 s; 3e-9 seen), far below the 4.8e-7 m a float position holds there.
TEST(Integrators, FloatCreepingFallFarOutIsExactToRoundOff) {
    for (const Errors& e : {creepingFarOutErrors<RungeKutta2, float, 2>(), creepingFarOutErrors<Symplectic, float, 3>(),
                            creepingFarOutErrors<Verlet, float, 2>()}) {
        EXPECT_LT(e.velocity, 2e-8);
        EXPECT_LT(e.position, 2e-8);
    }
}

TEST(Integrators, PredictorStoresTheMidpointAndItsEquationOfState) {
    expectMidpointState<2>();
    expectMidpointState<3>();
}

// One step of each as its header writes it, for dy/dt = -k y: RK2's y (1 - k dt + (k dt)^2/2), and the symplectic
// scheme's trapezoidal rule y (1 - k dt/2)/(1 + k dt/2), which its fixed-point iteration must reach (the explicit
// midpoint it starts from is second order too, so the order alone would not tell them apart).
TEST(Integrators, BodyHeightStepIsEachHeadersScheme) {
    const double k = 1.3, dt = 0.05, y = 0.8, kdt = k * dt;
    const auto rate = [k](double height) { return -k * height; };
    double mid = 0;
    EXPECT_NEAR(RungeKutta2::advanceHeight(y, dt, rate, mid), y * (1 - kdt + 0.5 * kdt * kdt), 1e-15);
    EXPECT_NEAR(Symplectic::advanceHeight(y, dt, rate, mid), y * (1 - 0.5 * kdt) / (1 + 0.5 * kdt), 1e-15);
    EXPECT_NEAR(Verlet::advanceHeight(y, dt, rate, mid), y * (1 - kdt + 0.5 * kdt * kdt), 1e-15);   // Heun = Taylor here
}

TEST(Integrators, BodyHeightIsSecondOrderForEveryScheme) {
    expectSecondOrderHeight<RungeKutta2>();
    expectSecondOrderHeight<Symplectic>();
    expectSecondOrderHeight<Verlet>();
}
