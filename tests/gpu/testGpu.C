// CPU against GPU on the same input, per field, after N steps (HOOMD-style _compare tests). Skipped
// (GTEST_SKIP) where no CUDA device is present; CI compiles them.
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <string>
#include <filesystem>
#include <map>
#include "../unit/TestSupport.H"
#include "DeviceMemory.H"
#include "caseio/CaseSettings.H"
#include "core/FatalError.H"
#include "setup/MakeCase.H"
#include "solver/Engine.H"

using namespace sph;

namespace {

struct FieldError {
    double position = 0, velocity = 0, density = 0;
};

// Largest difference per field, relative to the field's largest magnitude (positions: to the domain size).
FieldError compare(const CaseState& a, const CaseState& b, const PhysicsParameters& p) {
    std::map<int, std::size_t> where;
    for (std::size_t i = 0; i < b.fluidCount(); ++i) where[b.fluidId[i]] = i;
    FieldError e;
    double vmax = 1e-30, rmax = 1e-30, size = 0;
    for (int d = 0; d < p.dimension; ++d) size = std::max(size, p.domainMax[d] - p.domainMin[d]);
    for (std::size_t i = 0; i < a.fluidCount(); ++i) {
        const std::size_t j = where.at(a.fluidId[i]);
        for (int d = 0; d < p.dimension; ++d) {
            e.position = std::max(e.position, std::abs(a.position[d][i] - b.position[d][j]) / size);
            e.velocity = std::max(e.velocity, std::abs(a.velocity[d][i] - b.velocity[d][j]));
            vmax = std::max(vmax, std::abs(a.velocity[d][i]));
        }
        e.density = std::max(e.density, std::abs(a.density[i] - b.density[j]));
        rmax = std::max(rmax, std::abs(a.density[i]));
    }
    e.velocity /= vmax;
    e.density /= rmax;
    return e;
}

// A tutorial's particles at spacing dp, with its schemes (made in a scratch case folder, removed after).
MadeCase tutorialCase(const std::string& tutorial, double dp) {
    sphtest::TempDir dir("gpu_" + tutorial);
    sphtest::copyTutorial(tutorial, dir.path, 1, 1);
    MadeCase made = makeCase(dir.path, dp);
    readSchemes(dir.path, made.parameters);
    return made;
}

// decomposed: the engine calls a decomposed run makes (parallel/SlabPartition.C) without MPI: the
// fluid beyond mid-tank marked as ghosts (ids -(id + 1): left out of the maxima and the guards) and
// the fluid replaced after every step by what was downloaded (replaceFluid). gpuCutRows: the device's rows of
// cells (PhysicsParameters::cutRows; the CPU keeps its own choice).
FieldError cpuAgainstGpu(const std::string& tutorial, double dp, int precisionBytes, int steps, bool decomposed = false,
                         int gpuCutRows = -1) {
    MadeCase made = tutorialCase(tutorial, dp);
    if (decomposed) {
        const double middle = 0.5 * (made.parameters.domainMin[0] + made.parameters.domainMax[0]);
        for (std::size_t i = 0; i < made.state.fluidCount(); ++i)
            if (made.state.position[0][i] > middle) made.state.fluidId[i] = -(made.state.fluidId[i] + 1);
    }
    CaseState cpu = made.state, gpu = made.state;
    TimeStepControl control;
    control.maxDeltaT = 2e-5;  // the same dt on both sides (below the CFL limit), so trajectories compare
    for (auto [backend, state] : {std::pair{Backend::cpu, &cpu}, std::pair{Backend::cuda, &gpu}}) {
        PhysicsParameters p = made.parameters;
        if (backend == Backend::cuda) p.cutRows = gpuCutRows;
        auto engine = makeEngine(backend, precisionBytes, p);
        engine->upload(*state);
        if (decomposed) engine->setDecomposed([](double&, double&) {});
        for (int n = 0; n < steps; ++n) {
            engine->step(control, 1e30);
            if (!decomposed) continue;
            engine->download(*state);
            engine->replaceFluid(*state);
        }
        engine->download(*state);
    }
    EXPECT_EQ(cpu.time, gpu.time);
    EXPECT_EQ(cpu.bodyHeight, gpu.bodyHeight);
    return compare(cpu, gpu, made.parameters);
}

#define REQUIRE_GPU() \
    if (cudaDeviceCount() == 0) GTEST_SKIP() << "no CUDA device"

// Runs both backends and checks each field against its bound.
void expectClose(const std::string& tutorial, double dp, int precisionBytes, double positionBound,
                 double velocityBound, double densityBound, int gpuCutRows = -1) {
    const FieldError e = cpuAgainstGpu(tutorial, dp, precisionBytes, 200, false, gpuCutRows);
    EXPECT_LT(e.position, positionBound);
    EXPECT_LT(e.velocity, velocityBound);
    EXPECT_LT(e.density, densityBound);
    std::printf("%s %s%s, 200 steps: position %.3g velocity %.3g density %.3g\n", tutorial.c_str(),
                precisionBytes == 4 ? "float" : "double", gpuCutRows == 1 ? " (GPU rows cut to the support)" : "",
                e.position, e.velocity, e.density);
}

} // namespace

TEST(GpuCompare, ScottRussellDouble) {
    REQUIRE_GPU();
    expectClose("scottRussellWave2D", 0.01, 8, 1e-10, 1e-10, 1e-10);
}

TEST(GpuCompare, DamBreakDouble) {
    REQUIRE_GPU();
    expectClose("damBreak3D", 0.03, 8, 1e-10, 1e-10, 1e-10);
}

// Rows cut to the support sphere on the device visit the same pairs in the same order as the CPU's full
// rows: the double bound holds.
TEST(GpuCompare, CutRowsMatchTheCpu) {
    REQUIRE_GPU();
    expectClose("scottRussellWave2D", 0.01, 8, 1e-10, 1e-10, 1e-10, 1);
    expectClose("damBreak3D", 0.03, 8, 1e-10, 1e-10, 1e-10, 1);
}

// Float: the two backends round differently (fused multiply-adds on the device), and the differences
// grow with the steps; bounded here at 200 steps by 1e-5 of the domain in position, 1e-2 of the
// largest speed in velocity and 1e-5 in density.
TEST(GpuCompare, ScottRussellFloat) {
    REQUIRE_GPU();
    expectClose("scottRussellWave2D", 0.01, 4, 1e-5, 1e-2, 1e-5);
}

TEST(GpuCompare, DamBreakFloat) {
    REQUIRE_GPU();
    expectClose("damBreak3D", 0.03, 4, 1e-5, 1e-2, 1e-5);
}

// The device side of a decomposed run: ghosts skipped in the maxima and the guards, the fluid replaced
// every step. Same bounds as the plain double comparison.
TEST(GpuEngine, DecomposedEngineCallsMatchTheCpu) {
    REQUIRE_GPU();
    const FieldError e = cpuAgainstGpu("scottRussellWave2D", 0.0233, 8, 200, true);
    EXPECT_LT(e.position, 1e-10);
    EXPECT_LT(e.velocity, 1e-10);
    EXPECT_LT(e.density, 1e-10);
}

TEST(GpuEngine, RestartIsBitForBitOnTheDevice) {
    REQUIRE_GPU();
    MadeCase made = tutorialCase("scottRussellWave2D", 0.02);
    TimeStepControl control;
    CaseState straight = made.state, restarted = made.state;
    auto a = makeEngine(Backend::cuda, 4, made.parameters);
    a->upload(straight);
    for (int n = 0; n < 100; ++n) a->step(control, 1e30);
    a->download(straight);
    auto b = makeEngine(Backend::cuda, 4, made.parameters);
    b->upload(restarted);
    for (int n = 0; n < 50; ++n) b->step(control, 1e30);
    b->download(restarted);
    b = makeEngine(Backend::cuda, 4, made.parameters);
    b->upload(restarted);
    for (int n = 0; n < 50; ++n) b->step(control, 1e30);
    b->download(restarted);
    EXPECT_EQ(straight.position[0], restarted.position[0]);
    EXPECT_EQ(straight.velocity[1], restarted.velocity[1]);
    EXPECT_EQ(straight.density, restarted.density);
}

// A step's guards are read with the next step's CFL maxima: on the device the next step's sort and rates
// are already queued when the failure is seen, and must change nothing. A density band too narrow for the
// first step fails it; the next step reports it and leaves the failed state; the restore gives back the
// start, as uploaded (double: exactly).
TEST(GpuEngine, FailedStepIsReportedByTheNextAndUndone) {
    REQUIRE_GPU();
    MadeCase made = tutorialCase("scottRussellWave2D", 0.02);
    made.parameters.densityBand = 1e-9;
    TimeStepControl control;
    auto engine = makeEngine(Backend::cuda, 8, made.parameters);
    engine->upload(made.state);
    EXPECT_EQ(engine->step(control, 1e30).earlierGuard, 0);
    EXPECT_EQ(engine->guard(), 1);
    CaseState failed, still, restored;
    engine->download(failed);
    EXPECT_EQ(engine->step(control, 1e30).earlierGuard, 1);
    engine->download(still);
    EXPECT_EQ(still.position[0], failed.position[0]);
    EXPECT_EQ(still.velocity[1], failed.velocity[1]);
    EXPECT_EQ(still.density, failed.density);
    EXPECT_EQ(still.fluidId, failed.fluidId);
    engine->restorePreviousStep();
    engine->download(restored);
    std::map<int, std::size_t> uploaded;
    for (std::size_t i = 0; i < made.state.fluidCount(); ++i) uploaded[made.state.fluidId[i]] = i;
    ASSERT_EQ(restored.fluidCount(), made.state.fluidCount());
    for (std::size_t i = 0; i < restored.fluidCount(); ++i) {
        const std::size_t k = uploaded.at(restored.fluidId[i]);
        ASSERT_EQ(restored.position[0][i], made.state.position[0][k]);
        ASSERT_EQ(restored.position[1][i], made.state.position[1][k]);
        ASSERT_EQ(restored.velocity[1][i], made.state.velocity[1][k]);
        ASSERT_EQ(restored.density[i], made.state.density[k]);
    }
    EXPECT_EQ(restored.time, made.state.time);
    EXPECT_EQ(engine->guard(), 0);
}

TEST(GpuEngine, OutOfMemoryIsAClearError) {
    REQUIRE_GPU();
    MadeCase made = tutorialCase("damBreak3D", 0.01);  // about 75 000 fluid particles: several MiB on the device
    std::vector<void*> hog = sphtest::hogDeviceMemory(std::size_t(2) << 20);
    std::string message;
    try {
        auto engine = makeEngine(Backend::cuda, 8, made.parameters);
        engine->upload(made.state);
    } catch (const FatalError& e) {
        message = e.what();
    }
    sphtest::releaseDeviceMemory(hog);
    EXPECT_NE(message.find("out of device memory"), std::string::npos) << message;
    EXPECT_NE(message.find(std::to_string(made.state.fluidCount()) + " fluid"), std::string::npos) << message;
    EXPECT_NE(message.find("bytes of cuda memory needed"), std::string::npos) << message;
}
