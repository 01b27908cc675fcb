// The generic engine on the CPU backend: conservation, the moving body's motion law, determinism.
#include <gtest/gtest.h>
#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>
#include "bodies/BodyMotion.H"
#include "solver/Engine.H"

using namespace sph;

namespace {

// A free fluid block (no walls, no gravity) with random velocities: only internal forces act.
PhysicsParameters freeBlockParameters(int dim) {
    PhysicsParameters p;
    p.dimension = dim;
    p.dp = 0.01;
    p.h = 1.3 * p.dp;
    p.rho0 = 1000;
    p.gamma = 7;
    p.P0 = 1000 * 20 * 20 / 7.0;
    p.mass = p.rho0 * std::pow(p.dp, dim);
    p.solidSpacing = p.dp;
    p.viscosityCoeffs.numbers["tau"] = 0.05;
    for (int d = 0; d < 3; ++d) {
        p.domainMin[d] = -0.5;
        p.domainMax[d] = 0.5;
    }
    return p;
}

CaseState freeBlock(int dim, int perSide, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-0.5, 0.5), rho(995, 1005);
    CaseState s;
    s.dimension = dim;
    int id = 0;
    for (int k = 0; k < (dim == 3 ? perSide : 1); ++k)
        for (int j = 0; j < perSide; ++j)
            for (int i = 0; i < perSide; ++i) {
                const int idx[3] = {i, j, k};
                for (int d = 0; d < dim; ++d) {
                    s.position[d].push_back(0.01 * (idx[d] - perSide / 2) + 0.001 * u(rng));
                    s.velocity[d].push_back(u(rng));
                }
                s.density.push_back(rho(rng));
                s.fluidId.push_back(id++);
            }
    return s;
}

void momentum(const CaseState& s, double m[3]) {
    for (int d = 0; d < 3; ++d) {
        m[d] = 0;
        for (std::size_t i = 0; i < s.fluidCount() && d < s.dimension; ++i) m[d] += s.velocity[d][i];
    }
}

void checkMomentum(int dim, int perSide, const std::string& integrator = "rungeKutta2",
                   const std::string& viscosity = "artificial") {
    PhysicsParameters p = freeBlockParameters(dim);
    p.integrator = integrator;
    p.viscosity = viscosity;
    if (viscosity == "laminar") p.viscosityCoeffs.numbers = {{"nu", 1e-6}};
    p.densityDiffusion = "deltaSPH";
    CaseState s = freeBlock(dim, perSide, 7);
    double before[3], after[3];
    momentum(s, before);
    auto engine = makeHostEngine(8, p);
    engine->upload(s);
    TimeStepControl control;
    for (int n = 0; n < 20; ++n) engine->step(control, 1e9);
    engine->download(s);
    momentum(s, after);
    double scale = 0;
    for (std::size_t i = 0; i < s.fluidCount(); ++i)
        for (int d = 0; d < dim; ++d) scale += std::abs(s.velocity[d][i]);
    for (int d = 0; d < dim; ++d) {
        EXPECT_NEAR(after[d], before[d], 1e-12 * scale) << "component " << d;
    }
    // The forces did act: the velocities changed substantially.
    CaseState initial = freeBlock(dim, perSide, 7);
    double changed = 0;
    for (std::size_t i = 0; i < s.fluidCount(); ++i) changed += std::abs(s.velocity[0][i] - initial.velocity[0][i]);
    EXPECT_GT(changed, 1e-3 * scale);
}

} // namespace

TEST(Engine, FreeFluidBlockConservesMomentum2D) { checkMomentum(2, 30); }
TEST(Engine, FreeFluidBlockConservesMomentum3D) { checkMomentum(3, 10); }
TEST(Engine, FreeFluidBlockConservesMomentumSymplecticLaminar) { checkMomentum(2, 20, "symplectic", "laminar"); }

TEST(Engine, FreeFluidBlockConservesMomentumVerlet) { checkMomentum(2, 20, "verlet"); }

// A step makes its integrator's rate evaluations (the rates loop is what a step costs): Verlet one, the two-stage
// schemes two; and Verlet holds Dim + 1 reals a fluid particle more (u_{n-1}, rho_{n-1}), the others none.
TEST(Engine, EachStepMakesItsIntegratorsEvaluations) {
    CaseState s = freeBlock(3, 8, 5);
    std::size_t rk2Bytes = 0;
    for (const auto& [integrator, evaluations] : {std::pair{"rungeKutta2", 2}, std::pair{"symplectic", 2}, std::pair{"verlet", 1}}) {
        PhysicsParameters p = freeBlockParameters(3);
        p.integrator = integrator;
        auto engine = makeHostEngine(4, p);
        engine->upload(s);
        for (int n = 0; n < 3; ++n) EXPECT_EQ(engine->step(TimeStepControl(), 1e9).evaluations, evaluations) << integrator;
        if (!rk2Bytes) rk2Bytes = engine->deviceBytes();
        EXPECT_EQ(engine->deviceBytes() - rk2Bytes, std::string(integrator) == "verlet" ? s.fluidCount() * 4 * sizeof(float) : 0)
            << integrator;
    }
}

// Verlet restarts with a first-order step (no u_{n-1} in the state file), and its periodic first-order step falls on
// Time's step counts that are multiples of the period: so a restart written at such a step continues the run bit
// for bit, and one written elsewhere differs (its first step is first order) but stays close.
TEST(Engine, VerletRestartAtItsPeriodicStepContinuesExactly) {
    PhysicsParameters p = freeBlockParameters(2);
    p.integrator = "verlet";
    p.integratorCoeffs.numbers["period"] = 5;
    TimeStepControl control;
    auto runFor = [&](CaseState s, int steps) {
        auto engine = makeHostEngine(8, p);
        engine->upload(s);
        for (int n = 0; n < steps; ++n) engine->step(control, 1e9);
        engine->download(s);
        return s;
    };
    const CaseState start = freeBlock(2, 16, 11), whole = runFor(start, 13);
    const CaseState atPeriod = runFor(runFor(start, 10), 3), offPeriod = runFor(runFor(start, 8), 5);
    EXPECT_EQ(atPeriod.step, 13);
    EXPECT_EQ(atPeriod.position[0], whole.position[0]);
    EXPECT_EQ(atPeriod.velocity[1], whole.velocity[1]);
    EXPECT_EQ(atPeriod.density, whole.density);
    EXPECT_EQ(atPeriod.time, whole.time);
    EXPECT_NE(offPeriod.velocity[1], whole.velocity[1]);
    for (std::size_t i = 0; i < whole.fluidCount(); ++i) EXPECT_NEAR(offPeriod.velocity[1][i], whole.velocity[1][i], 0.05);
}

TEST(Engine, ReproducibleRunToRun) {
    const PhysicsParameters p = freeBlockParameters(2);
    CaseState a = freeBlock(2, 20, 3), b = a;
    TimeStepControl control;
    for (CaseState* s : {&a, &b}) {
        auto engine = makeHostEngine(4, p);
        engine->upload(*s);
        for (int n = 0; n < 10; ++n) engine->step(control, 1e9);
        engine->download(*s);
    }
    EXPECT_EQ(a.position[0], b.position[0]);
    EXPECT_EQ(a.velocity[1], b.velocity[1]);
    EXPECT_EQ(a.density, b.density);
    EXPECT_EQ(a.time, b.time);
}

TEST(Engine, MovingBodyFollowsScottRussellLaw) {
    // A body with no fluid nearby: its height must follow seed Eq. 12, dY/dt = -A sqrt(g d) (Y/d) sqrt(1 - Y/d),
    // here compared with a fine RK4 integration of the same ODE.
    PhysicsParameters p = freeBlockParameters(2);
    BodyMotion m;
    m.A = 0.7;
    m.depth = 0.21;
    m.bottom = -0.5;
    m.gravity = 9.81;
    m.initialHeight = 0.205;
    p.bodies.push_back(m);
    p.gravity[1] = -9.81;
    CaseState s = freeBlock(2, 4, 1);
    for (double x : {0.3, 0.31, 0.32}) {
        s.solidPosition[0].push_back(x);
        s.solidPosition[1].push_back(-0.5 + 0.205);
        s.solidNormal[0].push_back(0);
        s.solidNormal[1].push_back(-1);
        s.solidBody.push_back(0);
        s.solidId.push_back(100 + static_cast<int>(s.solidId.size()));
    }
    s.bodyHeight = {m.initialHeight};
    auto engine = makeHostEngine(8, p);
    engine->upload(s);
    TimeStepControl control;
    control.maxDeltaT = 1e-3;
    while (engine->time() < 0.5) engine->step(control, 0.5);
    engine->download(s);

    double y = m.initialHeight, t = 0;
    const double dt = 1e-5;
    auto f = [&](double Y) { return m.heightRate(Y); };
    while (t < 0.5 - 1e-12) {
        const double k1 = f(y), k2 = f(y + 0.5 * dt * k1), k3 = f(y + 0.5 * dt * k2), k4 = f(y + dt * k3);
        y += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
        t += dt;
    }
    ASSERT_EQ(s.bodyHeight.size(), 1u);
    EXPECT_NEAR(s.bodyHeight[0], y, 1e-6);
    EXPECT_LT(s.bodyHeight[0], 0.9 * m.initialHeight);  // it fell
    // The law itself: V = A sqrt(g d) (Y/d) sqrt(1 - Y/d).
    EXPECT_NEAR(-m.heightRate(0.105), 0.7 * std::sqrt(9.81 * 0.21) * 0.5 * std::sqrt(0.5), 1e-12);
    // It stops at its clearance above the bottom (and only there).
    m.clearance = 0.01;
    EXPECT_EQ(m.heightRate(0.01), 0.0);
    EXPECT_EQ(m.heightRate(0.005), 0.0);
    EXPECT_LT(m.heightRate(0.011), -0.05);
}

TEST(TimeStep, CflLimitsGrowthAndWriteLanding) {
    TimeStepControl c;
    c.maxCFL = 0.2;
    const double h = 0.013;
    EXPECT_NEAR(c.choose(h, 20, 0, 0, 1), 0.2 * h / 20, 1e-15);
    EXPECT_NEAR(c.choose(h, 1e-9, 100, 0, 1), 0.2 * std::sqrt(h / 100), 1e-15);
    EXPECT_NEAR(c.choose(h, 20, 0, 1e-5, 1), 1.2e-5, 1e-18);          // growth at most 20%
    EXPECT_DOUBLE_EQ(c.choose(h, 20, 0, 0, 1e-4), 1e-4);               // lands on the write time
    EXPECT_DOUBLE_EQ(c.choose(h, 20, 0, 0, 1.5 * 0.2 * h / 20), 0.75 * 0.2 * h / 20);  // two even steps
}

TEST(Engine, GuardFlagsAParticleBehindAWall) {
    // A row of wall particles along y = 0 (normals +y, into the fluid above) and two fluid particles:
    // one above the wall, one 0.6 spacings below it (it has crossed). The guard names only the latter.
    PhysicsParameters p = freeBlockParameters(2);
    CaseState s;
    s.dimension = 2;
    const double ys[2] = {0.006, -0.006};
    for (int i = 0; i < 2; ++i) {
        s.position[0].push_back(0.0);
        s.position[1].push_back(ys[i]);
        s.velocity[0].push_back(0.0);
        s.velocity[1].push_back(0.0);
        s.density.push_back(1000);
        s.fluidId.push_back(i);
    }
    for (int k = -5; k <= 5; ++k) {
        s.solidPosition[0].push_back(k * p.solidSpacing);
        s.solidPosition[1].push_back(0.0);
        s.solidNormal[0].push_back(0.0);
        s.solidNormal[1].push_back(1.0);
        s.solidBody.push_back(-1);
        s.solidId.push_back(10 + k);
    }
    auto engine = makeHostEngine(8, p);
    engine->upload(s);
    EXPECT_EQ(engine->step(TimeStepControl(), 1e9).earlierGuard, 0);
    EXPECT_EQ(engine->guard(), 2);
    EXPECT_EQ(engine->particlesBehindWalls(), std::vector<int>{1});
    // The next step reports that failure and does nothing: the failed state and its wall flags stay for
    // the diagnosis, its start for the restore.
    CaseState failed, still, restored;
    engine->download(failed);
    EXPECT_EQ(engine->step(TimeStepControl(), 1e9).earlierGuard, 2);
    engine->download(still);
    EXPECT_EQ(still.position[1], failed.position[1]);
    EXPECT_EQ(still.velocity[1], failed.velocity[1]);
    EXPECT_EQ(still.fluidId, failed.fluidId);
    EXPECT_EQ(still.time, failed.time);
    EXPECT_GT(failed.time, 0.0);
    EXPECT_EQ(engine->particlesBehindWalls(), std::vector<int>{1});
    engine->restorePreviousStep();
    engine->download(restored);
    EXPECT_EQ(restored.time, 0.0);
    for (std::size_t i = 0; i < restored.fluidCount(); ++i) {
        const int k = restored.fluidId[i];
        EXPECT_EQ(restored.position[1][i], ys[k]);
        EXPECT_EQ(restored.velocity[1][i], 0.0);
        EXPECT_EQ(restored.density[i], 1000.0);
    }
    EXPECT_EQ(engine->guard(), 0);
    // Without the crossed particle every guard passes.
    for (auto* v : {&s.position[0], &s.position[1], &s.velocity[0], &s.velocity[1], &s.density}) v->pop_back();
    s.fluidId.pop_back();
    engine->upload(s);
    EXPECT_EQ(engine->step(TimeStepControl(), 1e9).earlierGuard, 0);
    EXPECT_EQ(engine->guard(), 0);
}

TEST(Engine, FloatPositionsTakeSmallStepsFarFromTheOrigin) {
    // A lone particle at x = 3.9 m drifting at 1 mm/s: each step moves it 1e-7 m, below half the float
    // spacing there (2.4e-7 m), so a plain float position would never move. The compensated position
    // (RungeKutta2.H) must follow x0 + u t as the double engine does.
    for (const int precision : {4, 8}) {
        PhysicsParameters p = freeBlockParameters(2);
        p.domainMin[0] = 0;
        p.domainMax[0] = 4;
        CaseState s;
        s.dimension = 2;
        s.position[0] = {3.9};
        s.position[1] = {0.0};
        s.velocity[0] = {1e-3};
        s.velocity[1] = {0.0};
        s.density = {1000};
        s.fluidId = {0};
        auto engine = makeHostEngine(precision, p);
        engine->upload(s);
        TimeStepControl control;
        control.maxDeltaT = 1e-4;
        for (int n = 0; n < 1000; ++n) engine->step(control, 1e9);
        engine->download(s);
        const double travelled = s.position[0][0] - 3.9;
        EXPECT_NEAR(travelled, 1e-3 * engine->time(), 1e-3 * 1e-3 * engine->time()) << precision << "-byte reals";
        EXPECT_NEAR(engine->time(), 0.1, 1e-9);
        // Plain float arithmetic would not have moved it at all.
        float plain = 3.9f;
        for (int n = 0; n < 1000; ++n) plain += 1e-4f * 1e-3f;
        EXPECT_EQ(plain, 3.9f);
    }
}

// The chunked rates loop (the GPU's default, 32) only regroups the plain loop's candidates, and rows cut to
// the support sphere only drop candidates outside it: the same pairs in the same order, so every variant
// gives the plain loop's result bit for bit, with cells of h and of 2h.
TEST(Engine, ChunkedRatesLoopEqualsThePlainLoop) {
    for (int dim : {2, 3})
        for (int cellsPerSupport : {1, 2}) {
            PhysicsParameters p = freeBlockParameters(dim);
            p.densityDiffusion = "deltaSPH";
            p.cellsPerSupport = cellsPerSupport;
            CaseState plain = freeBlock(dim, dim == 2 ? 24 : 9, 5);
            auto run = [&](CaseState& s, int chunk, int cutRows) {
                p.neighbourChunk = chunk;
                p.cutRows = cutRows;
                TimeStepControl control;
                auto engine = makeHostEngine(2, p);
                engine->upload(s);
                for (int n = 0; n < 5; ++n) engine->step(control, 1e9);
                engine->download(s);
            };
            const CaseState initial = plain;
            run(plain, 1, 0);
            for (const auto& [chunk, cutRows] : std::vector<std::pair<int, int>>{{5, 0}, {16, 0}, {32, 0}, {1, 1}, {32, 1}}) {
                CaseState variant = initial;
                run(variant, chunk, cutRows);
                const std::string where = std::to_string(dim) + "D, cells of support/" + std::to_string(cellsPerSupport) +
                                          ", chunk " + std::to_string(chunk) + (cutRows ? ", rows cut" : "");
                EXPECT_EQ(variant.position[0], plain.position[0]) << where;
                EXPECT_EQ(variant.velocity[dim - 1], plain.velocity[dim - 1]) << where;
                EXPECT_EQ(variant.density, plain.density) << where;
            }
            EXPECT_NE(plain.density, initial.density);
        }
}
