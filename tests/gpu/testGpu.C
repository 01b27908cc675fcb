// CPU against GPU on the same input, per field, after N steps (HOOMD-style _compare tests), and the device
// engine's own behaviour. Skipped (GTEST_SKIP) where no CUDA device is present; CI compiles them. Every scheme
// combination against the CPU: testGpuSchemes.C.
#include <gtest/gtest.h>
#include <map>
#include <random>
#include <string>
#include <utility>
#include <vector>
#include "DeviceMemory.H"
#include "DeviceSort.H"
#include "GpuComparison.H"
#include "core/FatalError.H"

using namespace sph;
using namespace sphtest;

namespace {

// Runs both backends for 200 steps and checks each field against its precision's bound; onDevice and `choice`:
// the device's own choices and what they are.
void expectClose(const std::string& tutorial, double dp, int precisionBytes,
                 const std::function<void(PhysicsParameters&)>& onDevice = {}, const std::string& choice = "") {
    const FieldError e = cpuAgainstGpu(tutorialCase(tutorial, dp), precisionBytes, 200, false, onDevice);
    expectWithin(e, boundFor(precisionBytes),
                 tutorial + (precisionBytes == 4 ? " float" : " double") + (choice.empty() ? "" : " (" + choice + ")") + ", 200 steps");
}
void cutRows(PhysicsParameters& p) { p.cutRows = 1; }
void pairsOnce(PhysicsParameters& p) { p.pairsOnce = true; }

} // namespace

TEST(GpuCompare, ScottRussellDouble) {
    REQUIRE_GPU();
    expectClose("scottRussellWave2D", 0.01, 8);
}

TEST(GpuCompare, DamBreakDouble) {
    REQUIRE_GPU();
    expectClose("damBreak3D", 0.03, 8);
}

// Rows cut to the support sphere on the device visit the same pairs in the same order as the CPU's full
// rows: the double bound holds.
TEST(GpuCompare, CutRowsMatchTheCpu) {
    REQUIRE_GPU();
    expectClose("scottRussellWave2D", 0.01, 8, cutRows, "GPU rows cut to the support");
    expectClose("damBreak3D", 0.03, 8, cutRows, "GPU rows cut to the support");
}

// Each pair once on the device (solver/PairOnceRates.H) against the CPU's pairs from both particles: the same sums
// in an order the atomics choose, within each precision's bound.
TEST(GpuCompare, PairsOnceMatchTheCpu) {
    REQUIRE_GPU();
    for (int bytes : {8, 4}) {
        expectClose("scottRussellWave2D", 0.01, bytes, pairsOnce, "GPU pairs once");
        expectClose("damBreak3D", 0.03, bytes, pairsOnce, "GPU pairs once");
    }
}

// Float: the backends round differently, so the bound is looser (floatBound, GpuComparison.H).
TEST(GpuCompare, ScottRussellFloat) {
    REQUIRE_GPU();
    expectClose("scottRussellWave2D", 0.01, 4);
}

TEST(GpuCompare, DamBreakFloat) {
    REQUIRE_GPU();
    expectClose("damBreak3D", 0.03, 4);
}

// The device side of a decomposed run: ghosts skipped in the maxima and the guards, the fluid replaced
// every step. Same bounds as the plain double comparison.
TEST(GpuEngine, DecomposedEngineCallsMatchTheCpu) {
    REQUIRE_GPU();
    const FieldError e = cpuAgainstGpu(tutorialCase("scottRussellWave2D", 0.0233), 8, 200, true);
    expectWithin(e, doubleBound, "scottRussellWave2D double, decomposed engine calls, 200 steps");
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

// The device's counting sort gives the host's order exactly (ties in index order) and the same cell starts: random
// keys with many ties, one key holding a tenth of the elements (a crowded cell), empty keys, and no elements.
TEST(GpuEngine, DeviceSortIsTheHostSortExactly) {
    REQUIRE_GPU();
    std::mt19937 random(7);
    for (const auto& [n, nKeys] : std::vector<std::pair<int, int>>{{0, 5}, {1, 1}, {1000, 37}, {100003, 250000}, {300000, 4096}}) {
        std::vector<int> key(n);
        std::uniform_int_distribution<int> anyKey(0, nKeys - 1);
        for (int i = 0; i < n; ++i) key[i] = i % 10 == 3 ? nKeys / 2 : anyKey(random);
        const SortResult device = deviceSortByKey(key, nKeys), host = hostSortByKey(key, nKeys);
        EXPECT_EQ(device.order, host.order) << n << " keys below " << nKeys;
        EXPECT_EQ(device.cellStart, host.cellStart) << n << " keys below " << nKeys;
    }
}
