// Decomposed runs (sphDecompose, mpirun -np N sphSolve -parallel, sphReconstruct) against the serial
// run, and their bad input. Skipped where mpirun or the MPI build is missing.
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include "TestSupport.H"
#include "caseio/StateFile.H"
#include "parallel/SlabDecomposition.H"
#include "vtkio/VtkWriter.H"

namespace fs = std::filesystem;
using namespace sphtest;

namespace {

const std::string decomposeParDict =
    "FoamFile { version 2.0; format ascii; class dictionary; location \"system\"; object decomposeParDict; }\n";

// The Scott Russell tutorial at dp 0.0233 (1526 fluid particles) to 0.1 s in double, made once.
void makeScottRussell(const std::string& dir) {
    copyTutorial("scottRussellWave2D", dir, 0.1, 0.05);
    // Its wave gauges and forces: decomposed runs refuse function objects (NOTES).
    std::string control = readFile(dir + "/system/controlDict");
    const std::size_t functions = control.find("\nfunctions\n");
    control.erase(functions, control.find("\n}\n", functions) + 2 - functions);
    writeFile(dir + "/system/controlDict", control);
    setEntry(dir + "/system/controlDict", "precision", "double");
    setEntry(dir + "/system/controlDict", "backend", "cpu");
    ASSERT_EQ(runApp("sphMakeCase", "-case " + dir + " -dp 0.0233").exitCode, 0);
}

void decompose(const std::string& dir, const std::string& entries) {
    writeFile(dir + "/system/decomposeParDict", decomposeParDict + entries);
    const RunResult r = runApp("sphDecompose", "-case " + dir + " -force");
    ASSERT_EQ(r.exitCode, 0) << r.output;
}

sph::CaseState stateAt(const std::string& dir, const std::string& time) {
    sph::CaseState s = sph::readStateFile(dir + "/" + time + "/" + sph::stateFileName);
    return sph::ownedPart(s, sph::SlabDecomposition{}, 0);   // one slab: every particle, in id order
}

struct Difference {
    double position = 0, velocity = 0, density = 0;
};

Difference largestDifference(const sph::CaseState& a, const sph::CaseState& b) {
    EXPECT_EQ(a.fluidId, b.fluidId);
    Difference d;
    for (std::size_t i = 0; i < a.fluidCount() && a.fluidId == b.fluidId; ++i) {
        for (int k = 0; k < a.dimension; ++k) {
            d.position = std::max(d.position, std::abs(a.position[k][i] - b.position[k][i]));
            d.velocity = std::max(d.velocity, std::abs(a.velocity[k][i] - b.velocity[k][i]));
        }
        d.density = std::max(d.density, std::abs(a.density[i] - b.density[i]));
    }
    return d;
}

} // namespace

// One case, decomposed on 1, 2 and 4 ranks; the 4-rank cut at x = 0.2 runs through the falling box
// (x 0 .. 0.3), whose push moves fluid across it. 1, 2 and 4 ranks agree bit for bit (same neighbour
// order); the serial run differs by the summation order inside a cell only.
TEST(Parallel, DecomposedRunsMatchTheSerialRun) {
    if (!mpiAvailable()) GTEST_SKIP() << "no mpirun or no MPI build";
    TempDir tmp("parallel");
    const std::string serial = tmp.path + "/serial";
    makeScottRussell(serial);
    std::map<int, sph::CaseState> result;
    for (int ranks : {1, 2, 4}) {
        const std::string dir = tmp.path + "/np" + std::to_string(ranks);
        fs::copy(serial, dir, fs::copy_options::recursive);
        decompose(dir, "numberOfSubdomains " + std::to_string(ranks) + ";\nmethod slabs;\n" +
                           (ranks == 4 ? "cuts (0.2 1.0 2.5);\n" : ""));
        const RunResult run = runMpi(ranks, "sphSolve", "-parallel -case " + dir);
        ASSERT_EQ(run.exitCode, 0) << run.output;
        EXPECT_NE(run.output.find("Load balance (" + std::to_string(ranks) + " ranks)"), std::string::npos) << run.output;
        const RunResult joined = runApp("sphReconstruct", "-case " + dir + " -latestTime");
        ASSERT_EQ(joined.exitCode, 0) << joined.output;
        result[ranks] = stateAt(dir, "0.1");
        if (ranks == 2) {
            // The walls are in every rank's state but only processor0's .vtp shows them.
            const sph::CaseState part1 = sph::readStateFile(dir + "/processor1/0.1/" + sph::stateFileName);
            EXPECT_EQ(sph::readVtp(dir + "/processor1/0.1/" + sph::vtkFileName).size(), part1.fluidCount());
            EXPECT_EQ(sph::readVtp(dir + "/processor0/0.1/" + sph::vtkFileName).size(),
                      sph::readStateFile(dir + "/processor0/0.1/" + sph::stateFileName).fluidCount() + part1.solidCount());
        }
        if (ranks == 4) {
            // Particles crossed the cut through the box in both directions or one: owners changed.
            const sph::SlabDecomposition d = sph::readDecomposition(dir, 0);
            const sph::CaseState start = stateAt(dir, "0");
            int moved = 0;
            for (std::size_t i = 0; i < start.fluidCount(); ++i)
                moved += d.owner(start.position[0][i]) != d.owner(result[4].position[0][i]);
            EXPECT_GT(moved, 0) << "no particle crossed a slab edge: the test would not test migration";
            EXPECT_TRUE(fs::exists(dir + "/np4-parallel.pvd"));
        }
    }
    ASSERT_EQ(runApp("sphSolve", "-case " + serial).exitCode, 0);
    const sph::CaseState reference = stateAt(serial, "0.1");
    ASSERT_EQ(reference.fluidCount(), result[1].fluidCount());
    for (int ranks : {2, 4}) {
        const Difference d = largestDifference(result[1], result[ranks]);
        EXPECT_EQ(d.position, 0) << ranks << " ranks";
        EXPECT_EQ(d.velocity, 0) << ranks << " ranks";
        EXPECT_EQ(d.density, 0) << ranks << " ranks";
    }
    // Round-off of a different summation order, grown over 350 steps: measured 8.9e-16 m, 1.5e-14 m/s and
    // 3.4e-13 kg/m3 (2026-12-15, NOTES.md); the bounds allow a thousand times that.
    const Difference d = largestDifference(reference, result[1]);
    EXPECT_LT(d.position, 1e-12);
    EXPECT_LT(d.velocity, 1e-11);
    EXPECT_LT(d.density, 1e-9);
    std::cout << "serial against 1 rank after 350 steps: position " << d.position << " m, velocity " << d.velocity
              << " m/s, density " << d.density << " kg/m3\n";
}

TEST(Parallel, BadInputIsRejectedAndLeavesResultsUntouched) {
    if (!mpiAvailable()) GTEST_SKIP() << "no mpirun or no MPI build";
    TempDir tmp("parallelBad");
    const std::string dir = tmp.path + "/case";
    makeScottRussell(dir);
    decompose(dir, "numberOfSubdomains 2;\nmethod slabs;\n");
    const std::string before = resultsDigest(dir);

    expectRejected(runMpi(3, "sphSolve", "-parallel -case " + dir), {"decomposed into 2 subdomains", "3 ranks"});
    expectRejected(runApp("sphDecompose", "-case " + dir), {"processor folder", "-force"});
    writeFile(dir + "/system/decomposeParDict", decomposeParDict + "numberOfSubdomains 3;\nmethod slabs;\ncuts (0.2 0.25);\n");
    expectRejected(runApp("sphDecompose", "-case " + dir + " -force"), {"decomposeParDict", "cuts", "halo width"});
    writeFile(dir + "/system/decomposeParDict", decomposeParDict + "numberOfSubdomains 2;\nmethod scotch;\n");
    expectRejected(runApp("sphDecompose", "-case " + dir + " -force"), {"decomposeParDict", "method", "slabs"});
    EXPECT_EQ(resultsDigest(dir), before);

    fs::rename(dir + "/processor1", dir + "/hidden");
    expectRejected(runMpi(2, "sphSolve", "-parallel -case " + dir), {"processor1", "sphDecompose"});
    fs::rename(dir + "/hidden", dir + "/processor1");
    fs::remove_all(dir + "/processor1/0");
    const std::string withoutPart = resultsDigest(dir);
    expectRejected(runApp("sphReconstruct", "-case " + dir), {"processor1", "time 0"});
    EXPECT_EQ(resultsDigest(dir), withoutPart);
}

// A decomposed run stopped at a write time and restarted with -latestTime ends where the
// uninterrupted one does, bit for bit; processor folders at different latest times are rejected.
TEST(Parallel, RestartEqualsUninterruptedRun) {
    if (!mpiAvailable()) GTEST_SKIP() << "no mpirun or no MPI build";
    TempDir tmp("parallelRestart");
    const std::string whole = tmp.path + "/whole", split = tmp.path + "/split";
    makeScottRussell(whole);
    decompose(whole, "numberOfSubdomains 2;\nmethod slabs;\n");
    fs::copy(whole, split, fs::copy_options::recursive);
    ASSERT_EQ(runMpi(2, "sphSolve", "-parallel -case " + whole).exitCode, 0);
    setEntry(split + "/system/controlDict", "endTime", "0.05");
    ASSERT_EQ(runMpi(2, "sphSolve", "-parallel -case " + split).exitCode, 0);
    setEntry(split + "/system/controlDict", "endTime", "0.1");
    const RunResult restarted = runMpi(2, "sphSolve", "-parallel -latestTime -case " + split);
    ASSERT_EQ(restarted.exitCode, 0) << restarted.output;
    for (int k = 0; k < 2; ++k) {
        const std::string part = "/processor" + std::to_string(k) + "/0.1/" + sph::stateFileName;
        const sph::CaseState a = sph::readStateFile(whole + part), b = sph::readStateFile(split + part);
        const Difference d = largestDifference(a, b);
        EXPECT_EQ(d.position, 0) << "processor" << k;
        EXPECT_EQ(d.velocity, 0) << "processor" << k;
        EXPECT_EQ(d.density, 0) << "processor" << k;
    }
    fs::remove_all(split + "/processor1/0.1");
    expectRejected(runMpi(2, "sphSolve", "-parallel -latestTime -case " + split), {"different times", "0.05", "0.1"});
}
