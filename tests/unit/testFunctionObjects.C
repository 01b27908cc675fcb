// Function objects in sphSolve (functionObjects/): fieldMinMax's series on a small tank (header, one line every
// executeInterval steps, values equal to the written particles' to round-off), bad entries rejected naming the
// file and line (the types listed from the table), a restart continuing the series as the uninterrupted run
// wrote it, and a run without function objects writing nothing more and unchanged by them.
#include <gtest/gtest.h>
#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include "FunctionObjectSupport.H"
#include "caseio/CaseSettings.H"
#include "caseio/StateFile.H"
#include "caseio/TimeDirectories.H"
#include "eos/Tait.H"
#include "functionObjects/FunctionObject.H"

namespace fs = std::filesystem;
using namespace sphtest;

namespace {

std::string fieldMinMax(int executeInterval) {
    return "        type fieldMinMax;\n        executeInterval " + std::to_string(executeInterval) + ";\n";
}

} // namespace

TEST(FunctionObjects, FieldMinMaxWritesItsHeaderAndALineEveryExecuteInterval) {
    TempDir dir("fieldMinMax");
    makeTank(dir.path);
    addFunctions(dir.path, {{"minMax", fieldMinMax(7)}});
    const RunResult r = solve(dir.path);
    EXPECT_NE(r.output.find("Functions  : minMax (fieldMinMax, every 7 steps)"), std::string::npos) << r.output;
    const long steps = stepsTaken(r);
    ASSERT_GT(steps, 20);
    // One series, named by the start time.
    std::vector<std::string> folders;
    for (const auto& e : fs::directory_iterator(dir.path + "/postProcessing/minMax")) folders.push_back(e.path().filename());
    EXPECT_EQ(folders, std::vector<std::string>{"0"});
    const Series s = readSeries(seriesPath(dir.path, "minMax", "0"));
    ASSERT_EQ(s.header.size(), 2u);
    EXPECT_EQ(s.header[1], "# Time\tstep\tmin(rho)\tmax(rho)\tmin(p)\tmax(p)\tmax(|U|)");
    // The start state, every 7th step, and the last step (off the schedule unless a multiple of 7).
    std::vector<double> expected;
    for (long step = 0; step <= steps; step += 7) expected.push_back(step);
    if (steps % 7) expected.push_back(steps);
    std::vector<double> recorded;
    for (const std::vector<double>& row : s.rows) {
        ASSERT_EQ(row.size(), 7u);
        recorded.push_back(row[1]);
    }
    EXPECT_EQ(recorded, expected);
    EXPECT_EQ(s.rows.front()[0], 0.0);
    EXPECT_EQ(s.rows.back()[0], 0.1);
    for (std::size_t i = 1; i < s.rows.size(); ++i) EXPECT_GT(s.rows[i][0], s.rows[i - 1][0]);
}

// At each write time the line of that step holds the ranges of the particles written then, computed here in
// double: equal to the reduction's round-off (min rho is 1 / max(1/rho); a float run reduces in float).
TEST(FunctionObjects, FieldMinMaxAgreesWithTheWrittenParticles) {
    for (const std::string precision : {"double", "float"}) {
        TempDir dir("fieldMinMaxValues");
        makeTank(dir.path, precision);
        addFunctions(dir.path, {{"minMax", fieldMinMax(1)}});
        solve(dir.path);
        const Series s = readSeries(seriesPath(dir.path, "minMax", "0"));
        const sph::PhysicsParameters p = sph::readPhysics(dir.path);
        const sph::Tait<double> eos(p.rho0, p.P0, p.gamma, p.chi);
        const double tolerance = 4 * (precision == "float" ? FLT_EPSILON : DBL_EPSILON);
        for (const std::string time : {"0", "0.05", "0.1"}) {
            SCOPED_TRACE(precision + " at " + time);
            const sph::CaseState state = sph::readStateFile(dir.path + "/" + time + "/" + sph::stateFileName);
            double minRho = INFINITY, maxRho = 0, maxSpeed = 0;
            for (std::size_t i = 0; i < state.fluidCount(); ++i) {
                minRho = std::min(minRho, state.density[i]);
                maxRho = std::max(maxRho, state.density[i]);
                double u2 = 0;
                for (int d = 0; d < state.dimension; ++d) u2 += state.velocity[d][i] * state.velocity[d][i];
                maxSpeed = std::max(maxSpeed, std::sqrt(u2));
            }
            const auto row = std::find_if(s.rows.begin(), s.rows.end(), [&](const std::vector<double>& r) { return r[0] == state.time; });
            ASSERT_NE(row, s.rows.end());
            EXPECT_EQ((*row)[1], double(state.step));
            EXPECT_NEAR((*row)[2], minRho, tolerance * minRho);
            EXPECT_NEAR((*row)[3], maxRho, tolerance * maxRho);
            // The pressures carry the densities' tolerance through the equation of state.
            for (const auto& [column, rho] : {std::pair{4, minRho}, std::pair{5, maxRho}})
                EXPECT_NEAR((*row)[column], eos.pressure(rho), std::abs(eos.pressure(rho * (1 + tolerance)) - eos.pressure(rho)));
            EXPECT_NEAR((*row)[6], maxSpeed, tolerance * maxSpeed + 1e-300);
        }
        EXPECT_GT(s.rows.back()[6], 0.0);   // the tank moves: a speed to compare
    }
}

TEST(FunctionObjects, UnknownTypeIsRejectedNamingTheFileLineAndTheRegisteredTypes) {
    TempDir dir("unknownFunctionType");
    makeTank(dir.path);
    addFunctions(dir.path, {{"gauge", "        type waveGuage;\n"}});
    const std::string control = dir.path + "/system/controlDict", before = resultsDigest(dir.path);
    std::vector<std::string> mentions = {control + ":" + std::to_string(lineOf(control, "waveGuage")) + ":",
                                         "keyword 'type'", "waveGuage"};
    const std::vector<std::string> names = sph::FunctionObjectTable::names();
    ASSERT_NE(std::find(names.begin(), names.end(), "fieldMinMax"), names.end());
    mentions.insert(mentions.end(), names.begin(), names.end());
    expectRejected(runApp("sphSolve", "-case " + dir.path), mentions);
    EXPECT_EQ(resultsDigest(dir.path), before);
}

// A bad entry after a good one: rejected before the good one writes anything.
TEST(FunctionObjects, UnknownKeywordOrBadIntervalIsRejectedNamingTheFileAndLine) {
    TempDir dir("unknownFunctionKeyword");
    makeTank(dir.path);
    const std::string control = dir.path + "/system/controlDict", plain = readFile(control), before = resultsDigest(dir.path);
    addFunctions(dir.path, {{"good", fieldMinMax(1)}, {"bad", "        type fieldMinMax;\n        executeIntervall 10;\n"}});
    expectRejected(runApp("sphSolve", "-case " + dir.path),
                   {control + ":" + std::to_string(lineOf(control, "executeIntervall")) + ":", "unknown keyword 'executeIntervall'",
                    "functions.bad", "type, executeInterval, enabled"});
    EXPECT_FALSE(fs::exists(dir.path + "/postProcessing"));
    writeFile(control, plain);
    addFunctions(dir.path, {{"good", fieldMinMax(1)}, {"bad", fieldMinMax(0)}});
    expectRejected(runApp("sphSolve", "-case " + dir.path),
                   {control + ":" + std::to_string(lineOf(control, "executeInterval 0")) + ":", "executeInterval", "at least 1"});
    writeFile(control, plain);
    addFunctions(dir.path, {{"good", fieldMinMax(1) + "        enabled maybe;\n"}});
    expectRejected(runApp("sphSolve", "-case " + dir.path), {control + ":" + std::to_string(lineOf(control, "maybe")) + ":", "enabled"});
    EXPECT_EQ(resultsDigest(dir.path), before);
}

// A run to 0.05 (its last step off the 7-step schedule, so its end line is not the uninterrupted run's), the
// leftovers of a run killed after it (a whole line of a later step and a half-written one), then a restart to
// 0.1: the same file as the run to 0.1 in one go, in the same startTime folder.
TEST(FunctionObjects, RestartedSeriesEqualsTheUninterruptedOne) {
    TempDir whole("seriesWhole"), split("seriesSplit");
    for (const std::string& c : {whole.path, split.path}) {
        makeTank(c);
        addFunctions(c, {{"minMax", fieldMinMax(7)}});
    }
    solve(whole.path);
    setEntry(split.path + "/system/controlDict", "endTime", "0.05");
    const long firstSteps = stepsTaken(solve(split.path));
    const std::string path = seriesPath(split.path, "minMax", "0");
    ASSERT_EQ(readSeries(path).rows.back()[1], double(firstSteps));   // the end line of the first run
    writeFile(path, readFile(path) + "0.07\t99999\t1000\t1000\t0\t0\t0\n0.071\t100000\t10");
    setEntry(split.path + "/system/controlDict", "endTime", "0.1");
    const RunResult restarted = solve(split.path);
    ASSERT_NE(restarted.output.find("Start      : Time = 0.05"), std::string::npos) << restarted.output;
    EXPECT_EQ(readFile(path), readFile(seriesPath(whole.path, "minMax", "0")));
    EXPECT_NE(firstSteps % 7, 0) << "the test wants the first run to end off the schedule";
    std::vector<std::string> folders;
    for (const auto& e : fs::directory_iterator(split.path + "/postProcessing/minMax")) folders.push_back(e.path().filename());
    EXPECT_EQ(folders, std::vector<std::string>{"0"});
}

// A series whose header is not the function object's (another type once had the name) is not continued.
TEST(FunctionObjects, ASeriesWithAnotherHeaderIsNotContinued) {
    TempDir dir("seriesHeader");
    makeTank(dir.path);
    addFunctions(dir.path, {{"minMax", fieldMinMax(7)}});
    setEntry(dir.path + "/system/controlDict", "endTime", "0.05");
    solve(dir.path);
    const std::string path = seriesPath(dir.path, "minMax", "0"), series = readFile(path);
    writeFile(path, "# probes minMax\n# Time\tstep\tp(0.1 0.1)\n" + series.substr(series.find("\n0\t") + 1));
    setEntry(dir.path + "/system/controlDict", "endTime", "0.1");
    const std::string before = resultsDigest(dir.path);
    expectRejected(runApp("sphSolve", "-case " + dir.path), {path + ":1:", "header", "minMax"});
    EXPECT_EQ(resultsDigest(dir.path), before);
}

// Added at a restart (no series started at or before it): a new series named by the restart time, with the
// uninterrupted run's lines from the restart's step on.
TEST(FunctionObjects, AddedAtARestartStartsASeriesAtTheRestartTime) {
    TempDir whole("seriesWhole"), late("seriesLate");
    makeTank(whole.path);
    addFunctions(whole.path, {{"minMax", fieldMinMax(7)}});
    solve(whole.path);
    makeTank(late.path);
    setEntry(late.path + "/system/controlDict", "endTime", "0.05");
    const long firstSteps = stepsTaken(solve(late.path));
    setEntry(late.path + "/system/controlDict", "endTime", "0.1");
    addFunctions(late.path, {{"minMax", fieldMinMax(7)}});
    solve(late.path, "-latestTime");
    const Series all = readSeries(seriesPath(whole.path, "minMax", "0")), later = readSeries(seriesPath(late.path, "minMax", "0.05"));
    EXPECT_EQ(later.header, all.header);
    std::vector<std::vector<double>> expected;
    for (const std::vector<double>& row : all.rows)
        if (row[1] >= firstSteps) expected.push_back(row);
    EXPECT_EQ(later.rows, expected);
    EXPECT_FALSE(fs::exists(late.path + "/postProcessing/minMax/0"));
}

// No functions dictionary (or its entries disabled): no postProcessing folder; with fieldMinMax, probes and wave
// gauges every step (a guard wait, two reductions and two re-binnings a step) the particles are bit for bit those
// of the run without.
TEST(FunctionObjects, WithoutFunctionsNothingIsWrittenAndTheRunIsTheSame) {
    TempDir plain("functionsNone"), disabled("functionsDisabled"), every("functionsEvery");
    for (const std::string& c : {plain.path, disabled.path, every.path}) makeTank(c, "float");
    addFunctions(disabled.path, {{"minMax", fieldMinMax(1) + "        enabled no;\n"}});
    addFunctions(every.path, {{"minMax", fieldMinMax(1)},
                              {"p1", "        type probes;\n        fields (p U);\n        probeLocations ((0.2 0.1) (0.1 0.15));\n"},
                              {"g1", "        type waveGauges;\n        gaugeLocations ((0.2));\n"},
                              {"f1", "        type forces;\n        walls yes;\n"}});
    for (const std::string& c : {plain.path, disabled.path, every.path}) {
        const RunResult r = solve(c);
        EXPECT_EQ(r.output.find("Functions  :") == std::string::npos, c != every.path) << r.output;
    }
    EXPECT_FALSE(fs::exists(plain.path + "/postProcessing"));
    EXPECT_FALSE(fs::exists(disabled.path + "/postProcessing"));
    EXPECT_TRUE(fs::exists(seriesPath(every.path, "minMax", "0")));
    for (const std::string time : {"0.05", "0.1"}) {
        const std::string file = "/" + time + "/" + sph::stateFileName;
        EXPECT_EQ(readFile(every.path + file), readFile(plain.path + file)) << time;
        EXPECT_EQ(readFile(disabled.path + file), readFile(plain.path + file)) << time;
    }
}

// A step's guards are read with the next step's unless someone waits: a function object due after a step waits
// for them, so nothing records a failed state. Water falling up out of an open tank (testApplications' guard
// case): the series ends at or before the last good state the solver writes, and at it when every step is due.
TEST(FunctionObjects, NothingIsRecordedAfterAStepThatFailedItsGuards) {
    for (int interval : {1, 4}) {
        SCOPED_TRACE("executeInterval " + std::to_string(interval));
        TempDir dir("functionsGuard");
        writeTankCase(dir.path, 0.02, 0.4, 0.2, 1.0, 0.1);
        setEntry(dir.path + "/constant/fluidProperties", "gravity", "(0 9.81)");
        ASSERT_EQ(runApp("sphMakeCase", "-case " + dir.path).exitCode, 0);
        addFunctions(dir.path, {{"minMax", fieldMinMax(interval)}});
        const RunResult r = runApp("sphSolve", "-case " + dir.path);
        ASSERT_EQ(r.exitCode, 3) << r.output;
        const std::vector<sph::TimeDirectory> times = sph::listTimes(dir.path);
        const sph::CaseState lastGood = sph::readStateFile(dir.path + "/" + times.back().name + "/" + sph::stateFileName);
        const Series s = readSeries(seriesPath(dir.path, "minMax", "0"));
        ASSERT_FALSE(s.rows.empty());
        EXPECT_LE(s.rows.back()[1], double(lastGood.step));
        EXPECT_GT(s.rows.back()[1], double(lastGood.step - interval));
        if (interval == 1) {
            EXPECT_EQ(s.rows.back()[0], lastGood.time);
        }
    }
}

// A decomposed run refuses enabled function objects for now (set-up agreed over the ranks, nothing written).
TEST(FunctionObjects, DecomposedRunRefusesThem) {
    if (!mpiAvailable()) GTEST_SKIP() << "no mpirun or no MPI build";
    TempDir dir("functionsParallel");
    makeTank(dir.path);
    writeFile(dir.path + "/system/decomposeParDict",
              "FoamFile { version 2.0; format ascii; class dictionary; location \"system\"; object decomposeParDict; }\n"
              "numberOfSubdomains 2;\nmethod slabs;\n");
    ASSERT_EQ(runApp("sphDecompose", "-case " + dir.path).exitCode, 0);
    addFunctions(dir.path, {{"minMax", fieldMinMax(1)}});
    const std::string control = dir.path + "/system/controlDict", before = resultsDigest(dir.path);
    expectRejected(runMpi(2, "sphSolve", "-parallel -case " + dir.path),
                   {control + ":" + std::to_string(lineOf(control, "minMax")) + ":", "decomposed run (-parallel)", "enabled no"});
    EXPECT_EQ(resultsDigest(dir.path), before);
}
