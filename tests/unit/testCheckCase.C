// sphCheckCase (solver/CaseCheck.H): a made case's counts, an unmade case counted as sphMakeCase would make it,
// the warnings with their numbers, a spacing beyond the memory refused before anything is allocated, the disk and
// memory arithmetic against injected figures, and the engines' memory figure against what they hold.
#include <gtest/gtest.h>
#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>
#include "TestSupport.H"
#include "caseio/CaseChecks.H"
#include "caseio/CaseSettings.H"
#include "caseio/StateFile.H"
#include "setup/MakeCase.H"
#include "solver/Engine.H"

namespace fs = std::filesystem;
using namespace sphtest;

namespace {

// The value of a summary row ("    fluid                  200"): the word after its name's column.
std::string rowValue(const std::string& output, const std::string& name) {
    std::istringstream lines(output);
    std::string line;
    while (std::getline(lines, line)) {
        std::string column = line.substr(0, 27);
        column.erase(column.find_last_not_of(' ') + 1);
        if (column != "    " + name) continue;
        std::istringstream rest(line.substr(std::min(line.size(), std::size_t(27))));
        std::string value;
        rest >> value;
        return value;
    }
    ADD_FAILURE() << "no row '" << name << "' in\n" << output;
    return "";
}

std::size_t wallCount(const sph::CaseState& s) {
    return static_cast<std::size_t>(std::count(s.solidBody.begin(), s.solidBody.end(), -1));
}

} // namespace

TEST(CheckCase, MadeTankIsOkWithTheCountsOfItsState) {
    TempDir dir("check");
    writeTankCase(dir.path);
    ASSERT_EQ(runApp("sphMakeCase", "-case " + dir.path).exitCode, 0);
    const RunResult r = runApp("sphCheckCase", "-case " + dir.path);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const sph::CaseState s = sph::readStateFile(dir.path + "/0/particles.bin");
    EXPECT_EQ(rowValue(r.output, "fluid block water"), "200") << r.output;   // the 20 x 10 lattice
    EXPECT_EQ(rowValue(r.output, "fluid"), std::to_string(s.fluidCount()));
    EXPECT_EQ(rowValue(r.output, "walls"), std::to_string(wallCount(s)));
    EXPECT_EQ(rowValue(r.output, "bodies"), "0");
    EXPECT_EQ(rowValue(r.output, "total"), std::to_string(s.fluidCount() + s.solidCount()));
    EXPECT_EQ(rowValue(r.output, "dp"), "0.02");
    EXPECT_EQ(rowValue(r.output, "h"), "0.026");
    EXPECT_EQ(rowValue(r.output, "mass"), "0.4");
    // 0.2 x 0.026 / 20 m/s; 0.1 s of it; writes at 0.05 and 0.1.
    EXPECT_EQ(rowValue(r.output, "first time step"), "0.00026");
    EXPECT_EQ(rowValue(r.output, "steps to endTime"), "385");
    EXPECT_EQ(rowValue(r.output, "writes"), "2");
    EXPECT_NE(r.output.find("run time               about "), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("SPH Warning"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("\nCase OK.\n"), std::string::npos) << r.output;
}

TEST(CheckCase, UnmadeTankIsCountedAsSphMakeCaseMakesIt) {
    TempDir dir("unmade");
    writeTankCase(dir.path, 0.01);
    const RunResult r = runApp("sphCheckCase", "-case " + dir.path);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("not made yet"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("not estimated"), std::string::npos) << r.output;   // no particles to time
    EXPECT_FALSE(fs::exists(dir.path + "/0")) << "nothing is written";
    ASSERT_EQ(runApp("sphMakeCase", "-case " + dir.path).exitCode, 0);
    const sph::CaseState s = sph::readStateFile(dir.path + "/0/particles.bin");
    EXPECT_EQ(rowValue(r.output, "fluid"), std::to_string(s.fluidCount()));
    EXPECT_EQ(rowValue(r.output, "walls"), std::to_string(wallCount(s)));
}

TEST(CheckCase, AbsurdSpeedOfSoundIsWarnedWithItsTimeStep) {
    TempDir dir("c0");
    writeTankCase(dir.path);
    setEntry(dir.path + "/constant/fluidProperties", "speedOfSound", "1e9");
    ASSERT_EQ(runApp("sphMakeCase", "-case " + dir.path).exitCode, 0);
    const RunResult r = runApp("sphCheckCase", "-case " + dir.path);
    EXPECT_EQ(r.exitCode, 0) << "a warning does not stop a run\n" << r.output;
    EXPECT_NE(r.output.find("--> SPH Warning : speedOfSound 1e+09 m/s is 5.05e+08 x the expected flow speed 1.98 m/s"),
              std::string::npos) << r.output;
    EXPECT_NE(r.output.find("the time step 5.2e-12 s"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("steps to endTime 0.1"), std::string::npos) << r.output;   // about 1.9e10 of them
    EXPECT_NE(r.output.find("--> SPH Warning : the estimated run time is"), std::string::npos) << r.output;
}

TEST(CheckCase, SpacingBeyondTheMemoryIsRefusedWithoutFilling) {
    TempDir dir("dp");
    writeTankCase(dir.path);
    setEntry(dir.path + "/system/sphMakeCaseDict", "dp", "1e-6");   // 4e5 x 2e5 lattice points
    // Under a 4 GB address space: filling 8e10 particles would fail at once instead of printing the summary.
    const RunResult r = runCommand("ulimit -v 4000000; " + std::string(SPH_BIN_DIR) + "/sphCheckCase -case " + dir.path);
    EXPECT_NE(r.exitCode, 0) << r.output;
    EXPECT_EQ(rowValue(r.output, "fluid"), "80000000000") << r.output;
    EXPECT_NE(r.output.find(" ***memory (the cpu engine's particle data): "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("more than the 2147483647 an engine counts"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(" ***disk ("), std::string::npos) << r.output;   // 2 writes of about 9 TB
    EXPECT_NE(r.output.find("*** Case has problems: 3"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir.path + "/0"));
}

TEST(CheckCase, WritesBeyondTheFreeDiskAreAProblemAndNearlySoAWarning) {
    sph::ControlSettings control;
    control.endTime = 1;
    control.writeInterval = 1e-4;
    EXPECT_EQ(sph::writesToEndTime(control, 0), 10000);
    const double write = 1e6, writes = sph::writesToEndTime(control, 0);
    const auto judged = [&](double freeBytes) {
        sph::CaseFindings findings;
        sph::judgeResource({"disk", writes * write, freeBytes}, findings);
        return findings;
    };
    sph::CaseFindings f = judged(5e9);
    ASSERT_EQ(f.problems.size(), 1u);
    EXPECT_EQ(f.problems[0], "disk: 9.3 GiB needed, more than the 4.7 GiB available");
    f = judged(11e9);
    ASSERT_EQ(f.warnings.size(), 1u);
    EXPECT_TRUE(f.problems.empty());
    EXPECT_EQ(f.warnings[0], "disk: 9.3 GiB needed, 90.9 % of the 10.2 GiB available (80 % is the limit)");
    f = judged(20e9);
    EXPECT_TRUE(f.warnings.empty() && f.problems.empty());
}

TEST(CheckCase, WritesAreCountedAsTheTimeLoopLandsOnThem) {
    sph::ControlSettings control;
    control.endTime = 0.2;
    control.writeInterval = 0.05;
    EXPECT_EQ(sph::writesToEndTime(control, 0), 4);      // 0.05 0.1 0.15 0.2
    EXPECT_EQ(sph::writesToEndTime(control, 0.05), 3);   // a restart from a write
    EXPECT_EQ(sph::writesToEndTime(control, 0.04), 4);   // 0.05 0.1 0.15 0.2
    EXPECT_EQ(sph::writesToEndTime(control, 0.17), 1);   // 0.2, which is endTime
    control.endTime = 0.21;
    EXPECT_EQ(sph::writesToEndTime(control, 0.04), 5);   // and endTime 0.21
    EXPECT_EQ(sph::writesToEndTime(control, 0.21), 0);
}

TEST(CheckCase, MissingOrBadDictionariesAreFatalErrorsNamingTheFile) {
    TempDir dir("missing");
    writeTankCase(dir.path);
    fs::remove(dir.path + "/system/sphMakeCaseDict");
    expectRejected(runApp("sphCheckCase", "-case " + dir.path), {"system/sphMakeCaseDict"});
    writeTankCase(dir.path);
    fs::remove(dir.path + "/system/controlDict");
    expectRejected(runApp("sphCheckCase", "-case " + dir.path), {"system/controlDict"});
    writeTankCase(dir.path);
    setEntry(dir.path + "/system/sphSchemes", "kernel", "gaussian");
    expectRejected(runApp("sphCheckCase", "-case " + dir.path), {"system/sphSchemes", "gaussian", "cubicSpline"});
    writeTankCase(dir.path);
    setEntry(dir.path + "/system/sphMakeCaseDict", "dp", "1");   // no lattice point fits the 0.4 x 0.2 block
    expectRejected(runApp("sphCheckCase", "-case " + dir.path), {"system/sphMakeCaseDict", "no fluid particles"});
}

// The memory figure sphCheckCase judges is what the engine holds once it has stepped: exact without moving bodies
// (their bounding grids are left out), within a few cells' ints with them.
TEST(CheckCase, EngineBytesAreWhatTheEngineHolds) {
    TempDir tank("bytes"), wave("bytesWave"), dam("bytesDam");
    writeTankCase(tank.path);
    copyTutorial("scottRussellWave2D", wave.path, 0.1, 0.05);
    copyTutorial("damBreak3D", dam.path, 0.1, 0.05);
    std::vector<sph::Backend> backends = {sph::Backend::cpu};
    if (sph::cudaDeviceCount() > 0) backends.push_back(sph::Backend::cuda);
    for (const auto& [caseDir, dp, exact] : {std::tuple{tank.path, 0.0, true}, std::tuple{wave.path, 0.0, false},
                                             std::tuple{dam.path, 0.06, true}})
        for (const sph::Backend backend : backends)
            for (const int precision : {4, 8})
              for (const char* integrator : {"rungeKutta2", "verlet"})   // Verlet keeps Dim + 1 reals more
              for (const bool pairsOnce : {false, true}) {   // each pair once: a record of sums a particle, and room
                sph::MadeCase made = sph::makeCase(caseDir, dp);
                sph::readSchemes(caseDir, made.parameters);
                made.parameters.integrator = integrator;
                made.parameters.pairsOnce = pairsOnce;
                const auto engine = sph::makeEngine(backend, precision, made.parameters);
                made.state.precisionBytes = precision;
                engine->upload(made.state);
                engine->step(sph::TimeStepControl(), 1e30);
                const double held = double(engine->deviceBytes());
                const double figure = sph::engineBytes(backend, precision, made.parameters, double(made.state.fluidCount()),
                                                       double(made.state.solidCount()));
                if (exact) {
                    EXPECT_EQ(figure, held) << caseDir << " precision " << precision << " " << integrator << (pairsOnce ? " pairs once" : "");
                } else {
                    EXPECT_NEAR(figure, held, 0.01 * held) << caseDir << " precision " << precision;
                }
                if (backend == sph::Backend::cpu) {
                    EXPECT_LE(figure, held) << "only the bodies' cells are left out";
                }
            }
}
