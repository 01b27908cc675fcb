// The rates split over several threads a particle (backends' max2IntoSplit: the device's choice for a scene too
// small to fill it). Each thread takes every parts-th candidate of each range of cells, and the shares are added
// in a fixed tree, so a split run is the whole-particle run regrouped: equal to rounding, with each wall kind, a
// moving body, 2D and 3D, the plain and the chunked loop; and it repeats itself bit for bit. The dummy walls'
// extrapolation splits the same way (backends' forEachSplit): a wall particle's shares dropped but the first fail
// 36 checks of the dummy scenes. So does mDBC's, from the ghost nodes (boundaries/MdbcWall.H). The chunked loop
// (the device's) gives the plain loop's results bit for bit, over the fluid and over the walls' particles.
#include <gtest/gtest.h>
#include <map>
#include <string>
#include "TestSupport.H"
#include "backends/Combinators.H"
#include "caseio/CaseSettings.H"
#include "setup/MakeCase.H"
#include "solver/Engine.H"

using namespace sph;
using namespace sphtest;

namespace {

// steps double-precision CPU steps of a made case with the rates split `parts` ways and the rates loop's chunk.
CaseState stepped(const MadeCase& made, PhysicsParameters p, int parts, int chunk, int steps) {
    p.threadsPerParticle = parts;
    p.neighbourChunk = chunk;
    return hostSteps(made, p, steps, [&](const Engine& engine) { EXPECT_EQ(engine.threadsPerParticle(), parts); });
}

} // namespace

TEST(SplitRates, SharesOfAParticleAddUpToItsWholeSumsWithEachWallKind) {
    struct Scene { const char* tutorial; const char* boundary; double dp; };
    for (const Scene scene : {Scene{"scottRussellWave2D", "repulsive", 0.04}, Scene{"scottRussellWave2D", "dummy", 0.015},
                              Scene{"scottRussellWave2D", "mdbc", 0.02}, Scene{"damBreak3D", "repulsive", 0.05},
                              Scene{"damBreakObstacle3D", "dummy", 0.04}}) {
        TempDir dir("splitRates");
        copyTutorial(scene.tutorial, dir.path, 0.1, 0.1);
        setEntry(dir.path + "/system/sphSchemes", "boundary", scene.boundary);
        const MadeCase made = makeCase(dir.path, scene.dp);
        PhysicsParameters p = made.parameters;
        readSchemes(dir.path, p);
        const std::string what = std::string(scene.tutorial) + ", " + scene.boundary;
        // The plain loop's results by the number of shares: the chunked loop over the fluid and the walls' particles
        // (grid/CandidateChunks.H) only regroups the candidates, so it must give them bit for bit.
        std::map<int, CaseState> plain;
        const auto expectPlain = [&](const CaseState& s, int chunk, int parts, const std::string& where) {
            if (chunk == 1) {
                plain[parts] = s;
                return;
            }
            for (int k = 0; k < s.dimension; ++k) EXPECT_EQ(s.position[k], plain[parts].position[k]) << where << ": against the plain loop";
            EXPECT_EQ(s.velocity[0], plain[parts].velocity[0]) << where << ": against the plain loop";
            EXPECT_EQ(s.density, plain[parts].density) << where << ": against the plain loop";
        };
        for (int chunk : {1, 32}) {
            const CaseState whole = stepped(made, p, 1, chunk, 20);
            EXPECT_GT(stateDifference(whole, made.state, p).position, 1e-4) << what << ": the particles moved";
            expectPlain(whole, chunk, 1, what + ", chunk " + std::to_string(chunk));
            for (int parts : {2, 8, 32}) {
                const CaseState split = stepped(made, p, parts, chunk, 20);
                expectPlain(split, chunk, parts, what + ", chunk " + std::to_string(chunk) + ", " + std::to_string(parts) + " shares");
                const StateDifference d = stateDifference(split, whole, p);
                const std::string where = what + ", chunk " + std::to_string(chunk) + ", " + std::to_string(parts) + " shares";
                EXPECT_LT(d.position, 1e-11) << where;
                EXPECT_LT(d.velocity, 1e-9) << where;
                EXPECT_LT(d.density, 1e-11) << where;
                if (parts == 8) {
                    const CaseState again = stepped(made, p, parts, chunk, 20);
                    EXPECT_EQ(again.position[0], split.position[0]) << where;
                    EXPECT_EQ(again.velocity[1], split.velocity[1]) << where;
                    EXPECT_EQ(again.density, split.density) << where;
                }
            }
        }
    }
}

TEST(SplitRates, SchemesRefuseAThreadCountThatIsNotAPowerOfTwo) {
    TempDir dir("splitRatesBad");
    copyTutorial("damBreak3D", dir.path, 0.1, 0.1);
    PhysicsParameters p = makeCase(dir.path, 0.05).parameters;
    const std::string schemes = dir.path + "/system/sphSchemes";
    writeFile(schemes, readFile(schemes) + "\nneighbourSearch { threadsPerParticle 3; }\n");
    const std::string message = errorOf([&] { readSchemes(dir.path, p); });
    EXPECT_NE(message.find("sphSchemes"), std::string::npos) << message;
    EXPECT_NE(message.find("threadsPerParticle"), std::string::npos) << message;
    EXPECT_NE(message.find("got 3"), std::string::npos) << message;
}

// The device's choice by the fluid count, on an H100's 132 x 2048 resident threads: the counts measured there
// (NOTES: threads per particle) get the thread count that was fastest for them.
TEST(SplitRates, DeviceChoiceIsTheFastestMeasuredOnAnH100) {
    const long long h100 = 132LL * 2048;
    EXPECT_EQ(threadsPerParticleFor(21881, h100), 4);    // 0.120 / 0.107 / 0.099 / 0.102 ms at 1 / 2 / 4 / 8
    EXPECT_EQ(threadsPerParticleFor(30118, h100), 4);    // 0.381 / 0.265 / 0.212 / 0.234
    EXPECT_EQ(threadsPerParticleFor(61852, h100), 2);    // 0.376 / 0.295 / 0.305
    EXPECT_EQ(threadsPerParticleFor(121835, h100), 1);   // 0.472 / 0.465 / 0.489: one is within 1.5 %
    EXPECT_EQ(threadsPerParticleFor(240944, h100), 1);   // 0.655 / 0.718
    EXPECT_EQ(threadsPerParticleFor(988604, h100), 1);   // 1.836 / 2.392
    EXPECT_EQ(threadsPerParticleFor(1, h100), 4);
}
