// Each pair evaluated once (sphSchemes `neighbourSearch { pairs once; }`, solver/PairOnceRates.H): a particle takes
// the later half of its neighbour ranges and gives each partner its share by an atomic addition. The same sums in
// another order: after 20 double steps the state is the default's to rounding, with each wall kind, in 2D (the
// diffusion in the record's spare slot) and 3D (in its own array), with delta-SPH, the laminar viscosity's velocity
// term and a moving body.
#include <gtest/gtest.h>
#include <string>
#include "TestSupport.H"
#include "caseio/CaseSettings.H"
#include "setup/MakeCase.H"
#include "solver/Engine.H"

using namespace sph;
using namespace sphtest;

namespace {

CaseState stepped(const MadeCase& made, PhysicsParameters p, bool pairsOnce, int steps) {
    p.pairsOnce = pairsOnce;
    return hostSteps(made, p, steps, [&](const Engine& engine) {
        EXPECT_EQ(engine.describe().find("each pair once") != std::string::npos, pairsOnce) << engine.describe();
    });
}

} // namespace

TEST(PairsOnce, GiveTheRatesOfEachPairTwiceWithEachSchemeAndWallKind) {
    struct Scene { const char* tutorial; const char* boundary; double dp; bool deltaSPH, laminar; };
    for (const Scene scene : {Scene{"scottRussellWave2D", "repulsive", 0.04, false, false},
                              Scene{"scottRussellWave2D", "dummy", 0.02, true, false},
                              Scene{"scottRussellWave2D", "mdbc", 0.02, true, true},
                              Scene{"damBreak3D", "repulsive", 0.05, false, false},
                              Scene{"damBreak3D", "repulsive", 0.05, true, false},
                              Scene{"damBreakObstacle3D", "dummy", 0.04, true, false}}) {
        TempDir dir("pairsOnce");
        copyTutorial(scene.tutorial, dir.path, 0.1, 0.1);
        const std::string schemes = dir.path + "/system/sphSchemes";
        setEntry(schemes, "boundary", scene.boundary);
        if (scene.laminar) {
            setEntry(schemes, "viscosity", "laminar");
            writeFile(schemes, readFile(schemes) + "\nlaminarCoeffs { nu 1e-4; }\n");
        }
        if (readFile(schemes).find("\ndensityDiffusion") != std::string::npos)
            setEntry(schemes, "densityDiffusion", scene.deltaSPH ? "deltaSPH" : "none");
        else if (scene.deltaSPH)
            writeFile(schemes, readFile(schemes) + "\ndensityDiffusion deltaSPH;\n");
        const MadeCase made = makeCase(dir.path, scene.dp);
        PhysicsParameters p = made.parameters;
        readSchemes(dir.path, p);
        const std::string what = std::string(scene.tutorial) + ", " + scene.boundary + (scene.deltaSPH ? ", delta-SPH" : "") +
                                 (scene.laminar ? ", laminar" : "");
        const CaseState twice = stepped(made, p, false, 20), once = stepped(made, p, true, 20);
        EXPECT_GT(stateDifference(twice, made.state, p).position, 1e-4) << what << ": the particles moved";
        const StateDifference d = stateDifference(once, twice, p);
        EXPECT_LT(d.position, 1e-11) << what;
        EXPECT_LT(d.velocity, 1e-9) << what;
        EXPECT_LT(d.density, 1e-11) << what;
    }
}

TEST(PairsOnce, SchemesTakeOnceOrTwiceAndNothingElse) {
    TempDir dir("pairsOnceBad");
    copyTutorial("damBreak3D", dir.path, 0.1, 0.1);
    PhysicsParameters p = makeCase(dir.path, 0.05).parameters;
    const std::string schemes = dir.path + "/system/sphSchemes";
    const std::string original = readFile(schemes);
    writeFile(schemes, original + "\nneighbourSearch { pairs once; }\n");
    readSchemes(dir.path, p);
    EXPECT_TRUE(p.pairsOnce);
    writeFile(schemes, original + "\nneighbourSearch { pairs twice; }\n");
    readSchemes(dir.path, p);
    EXPECT_FALSE(p.pairsOnce);
    writeFile(schemes, original + "\nneighbourSearch { pairs thrice; }\n");
    const std::string message = errorOf([&] { readSchemes(dir.path, p); });
    EXPECT_NE(message.find("sphSchemes"), std::string::npos) << message;
    EXPECT_NE(message.find("pairs"), std::string::npos) << message;
    EXPECT_NE(message.find("thrice"), std::string::npos) << message;
}
