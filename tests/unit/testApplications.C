// The applications end to end on small cases: results, restart, signals, and every bad input of the
// issue list (clear message naming file/line/keyword, non-zero exit, existing results untouched).
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <thread>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>
#include "TestSupport.H"
#include "caseio/CaseSettings.H"
#include "caseio/StateFile.H"
#include "caseio/TimeDirectories.H"
#include "eos/Tait.H"

namespace fs = std::filesystem;
using namespace sphtest;

namespace {

// A tank case with its 0/ made and a solved time 0.05, as the starting point for bad-input tests.
struct SolvedTank {
    TempDir dir{"tank"};
    std::string c = dir.path;
    SolvedTank() {
        writeTankCase(c);
        setEntry(c + "/system/controlDict", "endTime", "0.05");
        EXPECT_EQ(runApp("sphMakeCase", "-case " + c).exitCode, 0);
        const RunResult r = runApp("sphSolve", "-case " + c);
        EXPECT_EQ(r.exitCode, 0) << r.output;
    }
};

// sphSolve on the case in the background, its stdout and stderr into `log`: the caller signals or waits for it.
pid_t startSolve(const std::string& caseDir, const std::string& log) {
    const pid_t pid = fork();
    if (pid == 0) {
        const std::string exe = std::string(SPH_BIN_DIR) + "/sphSolve";
        freopen(log.c_str(), "w", stdout);
        freopen(log.c_str(), "a", stderr);
        execl(exe.c_str(), "sphSolve", "-case", caseDir.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    return pid;
}

} // namespace

TEST(Applications, MakeCaseWritesVtkThatVtkReads) {
    TempDir dir("vtk");
    writeTankCase(dir.path, 0.02, 0.4, 0.2);
    const RunResult r = runApp("sphMakeCase", "-case " + dir.path);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("fluid particles : 200"), std::string::npos) << r.output;  // 20 x 10 lattice
    const sph::CaseState s = sph::readStateFile(dir.path + "/0/particles.bin");
    auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    reader->SetFileName((dir.path + "/0/particles.vtp").c_str());
    reader->Update();
    vtkPolyData* poly = reader->GetOutput();
    EXPECT_EQ(poly->GetNumberOfPoints(), static_cast<vtkIdType>(s.fluidCount() + s.solidCount()));
    for (const char* field : {"velocity", "density", "pressure", "kind", "id"})
        EXPECT_NE(poly->GetPointData()->GetArray(field), nullptr) << field;
    EXPECT_EQ(poly->GetPointData()->GetArray("velocity")->GetNumberOfComponents(), 3);
    // Hydrostatic start: the deepest fluid particle carries about rho0 g depth.
    double pmax = poly->GetPointData()->GetArray("pressure")->GetRange()[1];
    EXPECT_NEAR(pmax, 1000 * 9.81 * 0.19, 1000 * 9.81 * 0.011);
    const std::string pvd = readFile(dir.path + "/" + fs::path(dir.path).filename().string() + ".pvd");
    EXPECT_NE(pvd.find("0/particles.vtp"), std::string::npos);
    // -dp overrides the dictionary's spacing.
    ASSERT_EQ(runApp("sphMakeCase", "-case " + dir.path + " -dp 0.01").exitCode, 0);
    EXPECT_EQ(sph::readStateFile(dir.path + "/0/particles.bin").fluidCount(), 800u);
}

TEST(Applications, HydrostaticTankSettles) {
    // A 2D tank 0.4 m wide and 0.2 m deep at dp = 0.01, one second. Settled means: the pressure grows
    // with depth at rho0 g within 5% (least-squares slope over the interior), it vanishes within 2 dp
    // of the free surface (mean of the column tops), the fluid is nearly at rest, and no particle
    // crosses a wall.
    TempDir dir("hydro");
    writeTankCase(dir.path, 0.01, 0.4, 0.2, 1.0, 0.5);
    ASSERT_EQ(runApp("sphMakeCase", "-case " + dir.path).exitCode, 0);
    const RunResult r = runApp("sphSolve", "-case " + dir.path);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const sph::CaseState s = sph::readStateFile(dir.path + "/1/particles.bin");
    const sph::PhysicsParameters p = sph::readPhysics(dir.path);
    const sph::Tait<double> eos(p.rho0, p.P0, p.gamma, p.chi);
    std::vector<double> columnTop(20, -1);
    double sy = 0, sp = 0, syy = 0, syp = 0, kinetic = 0;
    int n = 0;
    for (std::size_t i = 0; i < s.fluidCount(); ++i) {
        const double x = s.position[0][i], y = s.position[1][i];
        EXPECT_GT(x, 0.0);
        EXPECT_LT(x, 0.4);
        EXPECT_GT(y, 0.0);
        const int column = std::min(19, std::max(0, static_cast<int>(x / 0.02)));
        columnTop[column] = std::max(columnTop[column], y);
        kinetic += 0.5 * (s.velocity[0][i] * s.velocity[0][i] + s.velocity[1][i] * s.velocity[1][i]);
        if (x > 0.05 && x < 0.35 && y > 0.03 && y < 0.17) {
            const double pressure = eos.pressure(s.density[i]);
            sy += y;
            sp += pressure;
            syy += y * y;
            syp += y * pressure;
            ++n;
        }
    }
    ASSERT_GT(n, 100);
    const double slope = (n * syp - sy * sp) / (n * syy - sy * sy), intercept = (sp - slope * sy) / n;
    double surface = 0;
    for (double top : columnTop) surface += top / columnTop.size();
    surface += 0.5 * p.dp;
    EXPECT_NEAR(-slope, 1000 * 9.81, 0.05 * 1000 * 9.81);
    EXPECT_NEAR(-intercept / slope, surface, 2 * p.dp);
    // Mean speed well under 1% of the sound speed.
    EXPECT_LT(std::sqrt(2 * kinetic / s.fluidCount()), 0.2);
}

TEST(Applications, RestartEqualsUninterruptedRun) {
    TempDir a("straight"), b("restart");
    for (const std::string& c : {a.path, b.path}) {
        writeTankCase(c, 0.02, 0.4, 0.2, 0.1, 0.05, "float");
        ASSERT_EQ(runApp("sphMakeCase", "-case " + c).exitCode, 0);
    }
    ASSERT_EQ(runApp("sphSolve", "-case " + a.path).exitCode, 0);
    setEntry(b.path + "/system/controlDict", "endTime", "0.05");
    ASSERT_EQ(runApp("sphSolve", "-case " + b.path).exitCode, 0);
    setEntry(b.path + "/system/controlDict", "endTime", "0.1");
    const RunResult r = runApp("sphSolve", "-case " + b.path);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("Start      : Time = 0.05"), std::string::npos) << r.output;
    // Bit for bit: the particle files are identical.
    EXPECT_EQ(readFile(a.path + "/0.1/particles.bin"), readFile(b.path + "/0.1/particles.bin"));
    EXPECT_GT(readFile(a.path + "/0.1/particles.bin").size(), 1000u);
}

// Time directories written several at once beside the loop (sphSolve -writers, a GPU run's default): the same
// directories with the same bytes as one writer's, the series listing each once in time order, no temporary left;
// a count that is not a whole number from 1 to 64 is refused naming the option.
TEST(Applications, WritersSideBySideWriteWhatOneWriterWrites) {
    TempDir one("oneWriter"), three("threeWriters");
    for (const std::string& c : {one.path, three.path}) {
        writeTankCase(c, 0.02, 0.4, 0.2, 0.1, 0.005, "float");
        ASSERT_EQ(runApp("sphMakeCase", "-case " + c).exitCode, 0);
    }
    const RunResult a = runApp("sphSolve", "-case " + one.path + " -writers 1");
    const RunResult b = runApp("sphSolve", "-case " + three.path + " -writers 3");
    ASSERT_EQ(a.exitCode, 0) << a.output;
    ASSERT_EQ(b.exitCode, 0) << b.output;
    EXPECT_NE(a.output.find("Writes     : beside the loop, 1 at a time"), std::string::npos) << a.output;
    EXPECT_NE(b.output.find("Writes     : beside the loop, 3 at a time"), std::string::npos) << b.output;
    const std::vector<sph::TimeDirectory> times = sph::listTimes(one.path), timesThree = sph::listTimes(three.path);
    ASSERT_EQ(times.size(), 21u);
    ASSERT_EQ(timesThree.size(), times.size());
    for (std::size_t k = 0; k < times.size(); ++k) {
        EXPECT_EQ(timesThree[k].name, times[k].name);
        EXPECT_EQ(readFile(three.path + "/" + times[k].name + "/particles.bin"),
                  readFile(one.path + "/" + times[k].name + "/particles.bin")) << times[k].name;
    }
    const std::string series = readFile(three.path + "/" + fs::path(three.path).filename().string() + ".pvd");
    std::size_t at = 0;
    for (const sph::TimeDirectory& t : times) {
        const std::size_t found = series.find("file=\"" + t.name + "/particles.vtp\"", at);
        ASSERT_NE(found, std::string::npos) << t.name << " missing or out of order in\n" << series;
        at = found + 1;
    }
    for (const auto& entry : fs::directory_iterator(three.path))
        EXPECT_NE(entry.path().filename().string()[0], '.') << "left behind: " << entry.path();
    for (const char* bad : {"0", "-2", "1.5", "many"}) {
        const RunResult r = runApp("sphSolve", "-case " + three.path + " -writers " + bad);
        EXPECT_NE(r.exitCode, 0) << bad;
        EXPECT_NE(r.output.find("-writers"), std::string::npos) << r.output;
    }
}

TEST(Applications, SignalWritesCurrentTimeAndExitsNonZero) {
    TempDir dir("signal");
    writeTankCase(dir.path, 0.005, 0.4, 0.2, 10.0, 5.0);
    ASSERT_EQ(runApp("sphMakeCase", "-case " + dir.path).exitCode, 0);
    const std::string log = dir.path + "/log";
    const pid_t pid = startSolve(dir.path, log);
    // Wait until the time loop runs, then interrupt.
    for (int i = 0; i < 200 && readFile(log).find("Starting time loop") == std::string::npos; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    kill(pid, SIGINT);
    int status = 0;
    waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_NE(WEXITSTATUS(status), 0);
    EXPECT_NE(readFile(log).find("stopped by signal SIGINT"), std::string::npos) << readFile(log);
    int times = 0;
    for (const auto& e : fs::directory_iterator(dir.path))
        if (e.is_directory() && e.path().filename() != "0" && fs::exists(e.path() / "particles.bin")) ++times;
    EXPECT_EQ(times, 1);
    // No half-written directory is left behind.
    for (const auto& e : fs::directory_iterator(dir.path)) EXPECT_EQ(e.path().filename().string().find(".writing"), std::string::npos);
}

TEST(BadInput, MissingCaseFolder) {
    expectRejected(runApp("sphSolve", "-case /nonexistent/case"), {"/nonexistent/case", "does not exist"});
    expectRejected(runApp("sphMakeCase", "-case /nonexistent/case"), {"/nonexistent/case"});
}

TEST(BadInput, UnknownOption) { expectRejected(runApp("sphSolve", "-cas x"), {"cas", "valid options"}); }

TEST(BadInput, MissingDictionary) {
    SolvedTank t;
    const std::string before = resultsDigest(t.c);
    fs::remove(t.c + "/system/sphSchemes");
    expectRejected(runApp("sphSolve", "-case " + t.c), {"system/sphSchemes"});
    EXPECT_EQ(resultsDigest(t.c), before);
}

TEST(BadInput, MalformedDictionary) {
    SolvedTank t;
    const std::string before = resultsDigest(t.c);
    writeFile(t.c + "/system/controlDict", readFile(t.c + "/system/controlDict") + "endTime 0.1\n");
    expectRejected(runApp("sphSolve", "-case " + t.c), {"system/controlDict:", "endTime"});
    writeFile(t.c + "/system/sphMakeCaseDict", "dimension 2;\ndp 0.02;\ndomain { min (0 0);\n");
    expectRejected(runApp("sphMakeCase", "-case " + t.c), {"system/sphMakeCaseDict:3:", "domain"});
    EXPECT_EQ(resultsDigest(t.c), before);
}

TEST(BadInput, UnknownKeywordAndBadValue) {
    SolvedTank t;
    const std::string before = resultsDigest(t.c);
    const std::string control = readFile(t.c + "/system/controlDict");
    writeFile(t.c + "/system/controlDict", control + "endTme 3;\n");
    expectRejected(runApp("sphSolve", "-case " + t.c), {"system/controlDict:", "endTme", "valid keywords", "endTime"});
    writeFile(t.c + "/system/controlDict", control);
    setEntry(t.c + "/system/sphSchemes", "kernel", "gaussian");
    expectRejected(runApp("sphSolve", "-case " + t.c), {"system/sphSchemes:", "kernel", "gaussian", "cubicSpline or wendlandC2"});
    setEntry(t.c + "/system/sphSchemes", "kernel", "cubicSpline");
    const std::string schemes = readFile(t.c + "/system/sphSchemes");
    writeFile(t.c + "/system/sphSchemes", schemes + "neighbourSearch { cellsPerSupport 3; }\n");
    expectRejected(runApp("sphSolve", "-case " + t.c), {"system/sphSchemes:", "cellsPerSupport", "expected 1 or 2, got 3"});
    writeFile(t.c + "/system/sphSchemes", schemes + "neighbourSearch { chunk 33; }\n");
    expectRejected(runApp("sphSolve", "-case " + t.c), {"system/sphSchemes:", "chunk", "got 33"});
    writeFile(t.c + "/system/sphSchemes", schemes + "neighbourSearch { rows circle; }\n");
    expectRejected(runApp("sphSolve", "-case " + t.c), {"system/sphSchemes:", "rows", "circle", "full or sphere"});
    writeFile(t.c + "/system/sphSchemes", schemes + "repulsiveCoeffs { coefficient 1; strength stiff; }\n");
    expectRejected(runApp("sphSolve", "-case " + t.c), {"system/sphSchemes:", "strength", "soundSpeed or hydrostatic"});
    EXPECT_EQ(resultsDigest(t.c), before);
}

TEST(BadInput, NonPositiveSpacingOrSmoothingLength) {
    SolvedTank t;
    const std::string before = resultsDigest(t.c);
    expectRejected(runApp("sphMakeCase", "-case " + t.c + " -dp -0.01"), {"-dp", "positive"});
    expectRejected(runApp("sphMakeCase", "-case " + t.c + " -dp 0"), {"-dp", "positive"});
    setEntry(t.c + "/system/sphMakeCaseDict", "dp", "-0.02");
    expectRejected(runApp("sphMakeCase", "-case " + t.c), {"sphMakeCaseDict:", "'dp'", "positive"});
    setEntry(t.c + "/system/sphMakeCaseDict", "dp", "0.02");
    setEntry(t.c + "/system/sphMakeCaseDict", "hOverDp", "0");
    expectRejected(runApp("sphMakeCase", "-case " + t.c), {"sphMakeCaseDict:", "hOverDp", "positive"});
    setEntry(t.c + "/system/sphMakeCaseDict", "hOverDp", "1.3");
    // A dimension that an int would read as 2 (2^32 + 2) is refused as what it is.
    setEntry(t.c + "/system/sphMakeCaseDict", "dimension", "4294967298");
    expectRejected(runApp("sphMakeCase", "-case " + t.c), {"sphMakeCaseDict:", "dimension", "got 4294967298"});
    EXPECT_EQ(resultsDigest(t.c), before);
}

TEST(BadInput, FluidBlockOutsideDomain) {
    SolvedTank t;
    const std::string before = resultsDigest(t.c);
    const std::string dict = readFile(t.c + "/system/sphMakeCaseDict");
    std::string bad = dict;
    bad.replace(bad.find("max (0.4 0.2)"), 13, "max (0.4 5.0)");
    writeFile(t.c + "/system/sphMakeCaseDict", bad);
    expectRejected(runApp("sphMakeCase", "-case " + t.c), {"sphMakeCaseDict:", "water", "outside the domain"});
    EXPECT_EQ(resultsDigest(t.c), before);
}

TEST(BadInput, NoFluidParticles) {
    SolvedTank t;
    const std::string before = resultsDigest(t.c);
    std::string bad = readFile(t.c + "/system/sphMakeCaseDict");
    bad.replace(bad.find("max (0.4 0.2)"), 13, "max (0.4 0.001)");
    writeFile(t.c + "/system/sphMakeCaseDict", bad);
    expectRejected(runApp("sphMakeCase", "-case " + t.c), {"sphMakeCaseDict", "no fluid particles"});
    EXPECT_EQ(resultsDigest(t.c), before);
}

TEST(BadInput, TimeDirectoryThatIsNotThere) {
    SolvedTank t;
    const std::string before = resultsDigest(t.c);
    expectRejected(runApp("sphSolve", "-case " + t.c + " -time 0.7"), {"0.7", "available times: 0 0.05"});
    EXPECT_EQ(resultsDigest(t.c), before);
}

TEST(BadInput, TruncatedOrCorruptParticleFile) {
    SolvedTank t;
    const std::string file = t.c + "/0.05/particles.bin";
    const std::string good = readFile(file);
    writeFile(file, good.substr(0, good.size() / 2));
    std::string before = resultsDigest(t.c);
    expectRejected(runApp("sphSolve", "-case " + t.c), {"0.05/particles.bin", "truncated"});
    EXPECT_EQ(resultsDigest(t.c), before);
    std::string corrupt = good;
    corrupt[corrupt.size() - 10] ^= 0x5a;
    writeFile(file, corrupt);
    before = resultsDigest(t.c);
    expectRejected(runApp("sphSolve", "-case " + t.c), {"0.05/particles.bin", "corrupt"});
    writeFile(file, "garbage");
    expectRejected(runApp("sphSolve", "-case " + t.c), {"0.05/particles.bin", "not a particle file"});
    writeFile(file, corrupt);
    EXPECT_EQ(resultsDigest(t.c), before);
}

TEST(Guards, ParticleLeavingTheDomainStopsWithLastGoodState) {
    // Gravity pointing up in an open-top tank: the water falls out through the top and leaves the
    // domain (0.3 m above it) within 0.3 s.
    TempDir dir("guard");
    writeTankCase(dir.path, 0.02, 0.4, 0.2, 1.0, 0.1);
    setEntry(dir.path + "/constant/fluidProperties", "gravity", "(0 9.81)");
    ASSERT_EQ(runApp("sphMakeCase", "-case " + dir.path).exitCode, 0);
    const RunResult r = runApp("sphSolve", "-case " + dir.path);
    EXPECT_EQ(r.exitCode, 3) << r.output;
    EXPECT_NE(r.output.find("guard failed"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("left the domain"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("particle id"), std::string::npos) << r.output;
    // The last good state is a complete time directory after the last regular write, inside the domain.
    std::vector<double> times;
    for (const auto& e : fs::directory_iterator(dir.path))
        if (e.is_directory() && fs::exists(e.path() / "particles.bin")) times.push_back(std::stod(e.path().filename().string()));
    std::sort(times.begin(), times.end());
    ASSERT_FALSE(times.empty());
    EXPECT_GT(times.back(), 0.1);
    EXPECT_LT(times.back(), 0.3);
    EXPECT_GT(std::abs(times.back() / 0.1 - std::round(times.back() / 0.1)), 1e-6);  // not a regular write
    const sph::PhysicsParameters p = sph::readPhysics(dir.path);
    const sph::CaseState s = sph::readStateFile(dir.path + "/" + sph::timeName(times.back()) + "/particles.bin");
    for (std::size_t i = 0; i < s.fluidCount(); ++i) EXPECT_LE(s.position[1][i], p.domainMax[1]);
}

TEST(Guards, DensityBandIsEnforced) {
    TempDir dir("band");
    writeTankCase(dir.path, 0.02, 0.4, 0.2, 0.2, 0.1);
    writeFile(dir.path + "/system/controlDict",
              readFile(dir.path + "/system/controlDict") + "guards { densityBand 1e-6; }\n");
    ASSERT_EQ(runApp("sphMakeCase", "-case " + dir.path).exitCode, 0);
    const RunResult r = runApp("sphSolve", "-case " + dir.path);
    EXPECT_EQ(r.exitCode, 3) << r.output;
    EXPECT_NE(r.output.find("density outside rho0 (1 +- 0.000001)"), std::string::npos) << r.output;
}

// A value whose consequence is absurd runs, but the log says so with the numbers (caseio/CaseChecks.H).
TEST(Warnings, AbsurdSpeedOfSoundIsReportedWithItsTimeStep) {
    TempDir dir("c0");
    writeTankCase(dir.path, 0.02, 0.4, 0.2, 1e-10, 1e-10);
    setEntry(dir.path + "/constant/fluidProperties", "speedOfSound", "1e9");
    ASSERT_EQ(runApp("sphMakeCase", "-case " + dir.path).exitCode, 0);
    const RunResult r = runApp("sphSolve", "-case " + dir.path);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    // c0 = 1e9 m/s against sqrt(2 g 0.2) = 1.98 m/s, and a first step of 0.2 x 0.026 / 1e9 = 5.2e-12 s.
    EXPECT_NE(r.output.find("--> SPH Warning : speedOfSound 1e+09 m/s is 5.05e+08 x the expected flow speed 1.98 m/s"),
              std::string::npos) << r.output;
    EXPECT_NE(r.output.find("the time step 5.2e-12 s"), std::string::npos) << r.output;
}

TEST(Warnings, SlowSpeedOfSoundIsReportedAndTenTimesTheFlowSpeedIsNot) {
    TempDir dir("slow");
    writeTankCase(dir.path, 0.02, 0.4, 0.2, 0.01, 0.01);
    setEntry(dir.path + "/constant/fluidProperties", "speedOfSound", "7");
    ASSERT_EQ(runApp("sphMakeCase", "-case " + dir.path).exitCode, 0);
    RunResult r = runApp("sphSolve", "-case " + dir.path);
    EXPECT_NE(r.output.find("speedOfSound 7 m/s is only 3.53 x the expected flow speed 1.98 m/s"), std::string::npos)
        << r.output;
    setEntry(dir.path + "/constant/fluidProperties", "speedOfSound", "20");
    ASSERT_EQ(runApp("sphMakeCase", "-case " + dir.path).exitCode, 0);
    r = runApp("sphSolve", "-case " + dir.path);
    EXPECT_EQ(r.output.find("SPH Warning"), std::string::npos) << r.output;
}

// runTimeModifiable: controlDict is read again at each write time. A bad edit is reported and the old values
// kept; a good one (a shorter endTime) takes effect. The edits are made while the run is between writes.
TEST(Applications, ControlDictIsReadAgainAtWriteTimes) {
    TempDir dir("modifiable");
    writeTankCase(dir.path, 0.01, 0.4, 0.2, 10.0, 0.02);
    ASSERT_EQ(runApp("sphMakeCase", "-case " + dir.path).exitCode, 0);
    const std::string log = dir.path + "/log", controlDict = dir.path + "/system/controlDict";
    const pid_t pid = startSolve(dir.path, log);
    auto waitFor = [&](const std::string& text) {
        for (int i = 0; i < 1200 && readFile(log).find(text) == std::string::npos; ++i)
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
        return readFile(log).find(text) != std::string::npos;
    };
    EXPECT_TRUE(waitFor("Writing 0.02")) << readFile(log);
    setEntry(controlDict, "maxCFL", "7");
    EXPECT_TRUE(waitFor("controlDict not re-read")) << readFile(log);
    setEntry(controlDict, "maxCFL", "0.2");
    setEntry(controlDict, "endTime", "0.2");
    int status = 0;
    waitpid(pid, &status, 0);
    const std::string output = readFile(log);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << output;
    EXPECT_NE(output.find("keyword 'maxCFL': must be at most 1"), std::string::npos) << output;
    EXPECT_NE(output.find("controlDict: endTime 10 -> 0.2"), std::string::npos) << output;
    EXPECT_NE(output.find("End of run"), std::string::npos) << output;
    EXPECT_TRUE(fs::exists(dir.path + "/0.2/particles.bin"));
    EXPECT_FALSE(fs::exists(dir.path + "/0.22"));
}
