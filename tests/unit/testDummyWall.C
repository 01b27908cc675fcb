// The dummy-particle boundary (boundaries/DummyWall.H) and solids as geometry (setup/MakeCase.C): the layers
// sphMakeCase makes continue the fluid's lattice through the walls, a tank at rest stays at rest with its
// hydrostatic pressure, a particle inside a wall is caught by the guard, a solid standing in the tank is left
// out of the fill by dp/2 with its normals outward, and bad input is named by file and line. Expected values
// are the geometry's and hydrostatics', computed here.
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <utility>
#include <vector>
#include "TestSupport.H"
#include "caseio/CaseSettings.H"
#include "caseio/StateFile.H"
#include "core/FatalError.H"
#include "setup/MakeCase.H"
#include "boundaries/DummyWall.H"
#include "dictionary/Dictionary.H"

using namespace sph;
using namespace sphtest;

namespace {

// writeTankCase with `boundary dummy;` (slip as given) in system/sphSchemes.
void writeDummyTank(const std::string& c, double dp, double width, double depth, double endTime, double writeInterval,
                    const std::string& slip = "freeSlip") {
    writeTankCase(c, dp, width, depth, endTime, writeInterval);
    std::string schemes = readFile(c + "/system/sphSchemes");
    schemes.replace(schemes.find("boundary repulsive;"), 19, "boundary dummy;\ndummyCoeffs { slip " + slip + "; }");
    writeFile(c + "/system/sphSchemes", schemes);
}

double distance(const CaseState& s, std::size_t i, std::size_t k) {
    double r2 = 0;
    for (int d = 0; d < s.dimension; ++d) r2 += std::pow(s.position[d][i] - s.solidPosition[d][k], 2);
    return std::sqrt(r2);
}

// The fluid's Tait pressure from its density against rho0 g (top - y): mean and max over the particles, in rho0 g H.
struct PressureError {
    double mean = 0, max = 0;
};
PressureError pressureError(const CaseState& s, const PhysicsParameters& p, double top) {
    PressureError e;
    const double B = p.P0, g = p.gravityMagnitude(), H = top;
    for (std::size_t i = 0; i < s.fluidCount(); ++i) {
        const double pressure = B * (std::pow(s.density[i] / p.rho0, p.gamma) - 1);
        const double err = std::abs(pressure - p.rho0 * g * (top - s.position[1][i])) / (p.rho0 * g * H);
        e.mean += err / s.fluidCount();
        e.max = std::max(e.max, err);
    }
    return e;
}

} // namespace

TEST(DummyWall, LayersContinueTheFluidLatticeThroughTheWalls) {
    TempDir dir("dummyLayers");
    const double dp = 0.02;
    writeDummyTank(dir.path, dp, 0.4, 0.2, 0.1, 0.1);
    const MadeCase made = makeCase(dir.path, 0);
    const CaseState& s = made.state;
    // 2h = 2.6 dp: layers at 0.5, 1.5 and 2.5 dp behind the tank's faces (the support of a fluid particle dp/2
    // from the wall reaches 2.1 dp behind it).
    const int layers = 3;
    std::size_t expected = 0;
    for (int l = 0; l < layers; ++l) {
        const double o = (l + 0.5) * dp;
        // Floor and two side walls of the grown box [-o, 0.4 + o] x [-o, 0.4 + o], the top open.
        const long nx = std::lround((0.4 + 2 * o) / dp), ny = std::lround((0.4 + o + o) / dp);
        expected += (nx + 1) + 2 * ny;
    }
    EXPECT_EQ(s.solidCount(), expected);
    // Every wall particle lies outside the tank by (l + 1/2) dp along some face, and the nearest fluid particle to
    // the wall is dp away: one lattice.
    double nearest = 1e300;
    for (std::size_t k = 0; k < s.solidCount(); ++k) {
        const double x = s.solidPosition[0][k], y = s.solidPosition[1][k];
        const double behind = std::max({-x, x - 0.4, -y});
        EXPECT_GT(behind, 0.5 * dp - 1e-9) << "at (" << x << ", " << y << ")";
        EXPECT_LT(behind, 2.5 * dp + 1e-9);
        EXPECT_NEAR(std::fmod(behind / dp + 1e-9, 1.0), 0.5, 1e-6);
        for (std::size_t i = 0; i < s.fluidCount(); ++i) nearest = std::min(nearest, distance(s, i, k));
    }
    EXPECT_NEAR(nearest, dp, 1e-9);
    writeInitialCase(dir.path, made);
    EXPECT_NE(readFile(dir.path + "/constant/particleProperties").find("boundary        dummy;"), std::string::npos);
}

TEST(DummyWall, StillTankStaysStillWithHydrostaticPressure) {
    for (const std::string slip : {"freeSlip", "noSlip"}) {
        TempDir dir("dummyStill");
        const double dp = 0.02;
        writeDummyTank(dir.path, dp, 0.4, 0.2, 1.0, 1.0, slip);
        ASSERT_EQ(runApp("sphMakeCase", "-case " + dir.path).exitCode, 0);
        const RunResult r = runApp("sphSolve", "-case " + dir.path);
        ASSERT_EQ(r.exitCode, 0) << r.output;
        const PhysicsParameters p = readPhysics(dir.path);
        const CaseState s0 = readStateFile(dir.path + "/0/particles.bin"), s = readStateFile(dir.path + "/1/particles.bin");
        double maxSpeed = 0, meanSpeed = 0, lowest = 1e300, left = 1e300, right = -1e300;
        for (std::size_t i = 0; i < s.fluidCount(); ++i) {
            const double speed = std::hypot(s.velocity[0][i], s.velocity[1][i]);
            maxSpeed = std::max(maxSpeed, speed);
            meanSpeed += speed / s.fluidCount();
            lowest = std::min(lowest, s.position[1][i]);
            left = std::min(left, s.position[0][i]);
            right = std::max(right, s.position[0][i]);
        }
        // The repulsive walls of the same tank: 0.05-0.2 m/s near the walls and the water lifted by dp/2 (NOTES).
        EXPECT_LT(meanSpeed, 0.005) << slip;
        EXPECT_LT(maxSpeed, 0.03) << slip;
        EXPECT_NEAR(lowest / dp, 0.5, 0.1) << slip;
        EXPECT_NEAR(left / dp, 0.5, 0.1) << slip;
        EXPECT_NEAR((0.4 - right) / dp, 0.5, 0.1) << slip;
        const PressureError e = pressureError(s, p, 0.2), e0 = pressureError(s0, p, 0.2);
        std::printf("%s at 1 s: speed mean %.5f max %.5f m/s, gaps floor %.3f left %.3f right %.3f dp, pressure error "
                    "mean %.4f max %.4f of rho0 g H\n", slip.c_str(), meanSpeed, maxSpeed, lowest / dp, left / dp,
                    (0.4 - right) / dp, e.mean, e.max);
        EXPECT_LT(e0.max, 1e-9);
        EXPECT_LT(e.mean, 0.02) << slip;
    }
}

TEST(DummyWall, ParticleInsideTheFloorIsCaught) {
    TempDir dir("dummyGuard");
    const double dp = 0.02;
    writeDummyTank(dir.path, dp, 0.4, 0.2, 0.05, 0.05);
    ASSERT_EQ(runApp("sphMakeCase", "-case " + dir.path).exitCode, 0);
    // One fluid particle moved 1.2 dp into the floor, 0.7 dp past the first layer's centres.
    CaseState s = readStateFile(dir.path + "/0/particles.bin");
    std::size_t moved = 0;
    for (std::size_t i = 0; i < s.fluidCount(); ++i)
        if (s.position[1][i] < s.position[1][moved] || (s.position[1][i] == s.position[1][moved] && s.position[0][i] > 0.1 &&
                                                        s.position[0][moved] < 0.1))
            moved = i;
    s.position[1][moved] = -1.2 * dp;
    writeStateFile(dir.path + "/0/particles.bin", s);
    const RunResult r = runApp("sphSolve", "-case " + dir.path);
    EXPECT_EQ(r.exitCode, 3) << r.output;
    EXPECT_NE(r.output.find("crossed a wall"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("over an open wall"), std::string::npos) << r.output;   // it went through the floor
}

// Spray that goes over an open tank's wall lands behind the wall's layers above them, which the crossing guard
// flags (SPHERIC test 2 at dp 0.0133, NOTES): the message says it went over the top, not through the wall.
TEST(DummyWall, ParticleOverTheWallsTopIsToldApartFromOneThroughIt) {
    TempDir dir("dummyOverTop");
    const double dp = 0.02;
    writeDummyTank(dir.path, dp, 0.4, 0.2, 0.05, 0.05);
    std::string make = readFile(dir.path + "/system/sphMakeCaseDict");   // room behind the left wall
    make.replace(make.find("min (-0.05 -0.05)"), 17, "min (-0.2 -0.05)");
    writeFile(dir.path + "/system/sphMakeCaseDict", make);
    ASSERT_EQ(runApp("sphMakeCase", "-case " + dir.path).exitCode, 0);
    // The left wall's outermost layer (its smallest x) and that layer's top row; one fluid particle a spacing
    // behind it, a third of a spacing above the row, falling.
    CaseState s = readStateFile(dir.path + "/0/particles.bin");
    double outer = 1e9, top = -1e9;
    for (std::size_t k = 0; k < s.solidCount(); ++k) outer = std::min(outer, s.solidPosition[0][k]);
    for (std::size_t k = 0; k < s.solidCount(); ++k)
        if (s.solidPosition[0][k] < outer + 1e-9) top = std::max(top, s.solidPosition[1][k]);
    s.position[0][0] = outer - dp;
    s.position[1][0] = top + dp / 3;
    s.velocity[0][0] = 0;
    s.velocity[1][0] = -0.5;
    writeStateFile(dir.path + "/0/particles.bin", s);
    const RunResult r = runApp("sphSolve", "-case " + dir.path);
    EXPECT_EQ(r.exitCode, 3) << r.output;
    EXPECT_NE(r.output.find("crossed a wall"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("over an open wall's top, not through it"), std::string::npos) << r.output;
}

TEST(DummyWall, CaseMadeForAnotherBoundaryIsRefused) {
    TempDir dir("dummyMismatch");
    writeTankCase(dir.path, 0.02, 0.4, 0.2, 0.05, 0.05);
    ASSERT_EQ(runApp("sphMakeCase", "-case " + dir.path).exitCode, 0);
    writeDummyTank(dir.path, 0.02, 0.4, 0.2, 0.05, 0.05);
    expectRejected(runApp("sphSolve", "-case " + dir.path), {"system/sphSchemes", "boundary", "run sphMakeCase again"});
}

// Solids: an obstacle standing on the tank's floor, for both boundary kinds.
namespace {

void writeObstacleTank(const std::string& c, bool dummy, const std::string& solid) {
    if (dummy) writeDummyTank(c, 0.02, 0.4, 0.2, 0.05, 0.05);
    else writeTankCase(c, 0.02, 0.4, 0.2, 0.05, 0.05);
    writeFile(c + "/system/sphMakeCaseDict", readFile(c + "/system/sphMakeCaseDict") + "solids\n{\n    " + solid + "\n}\n");
}

} // namespace

// dummyCoeffs' slip: partialSlip takes valueFraction (0 free slip .. 1 no slip, OpenFOAM's partialSlip), which no
// other slip reads; a missing, misplaced or out-of-range fraction is named with the file and line.
TEST(DummyWall, PartialSlipNeedsItsFractionAndOnlyItReadsIt) {
    const PhysicsParameters p;
    for (const auto& [text, expected] : std::vector<std::pair<std::string, std::string>>{
             {"slip partialSlip;", "partialSlip needs `valueFraction`"},
             {"slip noSlip;\nvalueFraction 0.5;", "is read only with `slip partialSlip;`"},
             {"valueFraction 0.5;", "is read only with `slip partialSlip;`"},
             {"slip partialSlip;\nvalueFraction 1.5;", "must be at most 1"},
             {"slip partialSlip;\nvalueFraction -0.1;", "must not be negative"},
             {"slip sticky;", "sticky"}}) {
        Coefficients c;
        try {
            DummyWall<double, 2>::read(Dictionary::parse(text, "system/sphSchemes"), p, c);
            ADD_FAILURE() << "accepted: " << text;
        } catch (const FatalError& e) {
            const std::string message = e.what();
            EXPECT_NE(message.find("system/sphSchemes:"), std::string::npos) << message;
            EXPECT_NE(message.find(expected), std::string::npos) << message;
        }
    }
    PhysicsParameters q;
    DummyWall<double, 2>::read(Dictionary::parse("slip partialSlip;\nvalueFraction 0.25;", "system/sphSchemes"), q, q.boundaryCoeffs);
    using Wall = DummyWall<double, 2>;
    EXPECT_EQ(Wall::noSlipShareOf(q), 0.25);
    q.boundaryCoeffs.words["slip"] = "noSlip";
    EXPECT_EQ(Wall::noSlipShareOf(q), 1);
    q.boundaryCoeffs.words["slip"] = "freeSlip";
    EXPECT_EQ(Wall::noSlipShareOf(q), 0);
}

TEST(Solids, ObstacleIsLeftOutOfTheFillByHalfASpacingWithOutwardNormals) {
    for (const bool dummy : {false, true}) {
        TempDir dir("solid");
        const double dp = 0.02;
        // A repulsive block resting on the floor leaves its bottom open: those particles would face into the
        // floor's and flag the fluid at the block's foot as behind them. Dummy layers lie inside the block.
        writeObstacleTank(dir.path, dummy, std::string("block { type box; min (0.2 0); max (0.28 0.1); ") +
                                               (dummy ? "}" : "open (yMin); }"));
        const MadeCase made = makeCase(dir.path, 0);
        const CaseState& s = made.state;
        // The fluid lattice (i + 1/2) dp keeps every point at least dp/2 from the block, and those dp/2 from it stay.
        std::size_t besideFace = 0;
        for (std::size_t i = 0; i < s.fluidCount(); ++i) {
            const double x = s.position[0][i], y = s.position[1][i];
            const double dx = std::max({0.2 - x, x - 0.28, 0.0}), dy = std::max(y - 0.1, 0.0);
            EXPECT_GE(std::hypot(dx, dy), 0.5 * dp - 1e-9) << "fluid at (" << x << ", " << y << ")";
            besideFace += std::abs(x - 0.19) < 1e-9 && y < 0.1;
        }
        EXPECT_EQ(besideFace, 5u);   // the column at x = 0.19 beside the block's left face, y = 0.01 .. 0.09
        // 0.4 x 0.2 of water less the block's 0.08 x 0.1: 200 - 20 lattice points.
        EXPECT_EQ(s.fluidCount(), 180u);
        // The block's particles: normals out of it (their offset from its centre along the normal is positive).
        std::size_t blockParticles = 0;
        for (std::size_t k = 0; k < s.solidCount(); ++k) {
            const double x = s.solidPosition[0][k], y = s.solidPosition[1][k];
            if (x < 0.2 - 1e-9 || x > 0.28 + 1e-9 || y < (dummy ? -1e-9 : 1e-9) || y > 0.1 + 1e-9) continue;
            ++blockParticles;
            EXPECT_GT((x - 0.24) * s.solidNormal[0][k] + (y - 0.05) * s.solidNormal[1][k], 0);
            EXPECT_EQ(s.solidBody[k], -1);
        }
        EXPECT_GT(blockParticles, 0u);
        if (dummy) {
            // Layers at 0.5 and 1.5 dp inside the 4 x 5 dp block (2.5 dp does not fit in its half-width of 2 dp):
            // the perimeters of 3 x 4 and 1 x 2 dp, 14 + 6 points, which fill the block's 4 x 5 lattice.
            EXPECT_EQ(blockParticles, 20u);
        }
    }
}

TEST(Solids, BadSolidsAreNamedByFileAndLine) {
    const struct {
        const char* solid;
        std::vector<std::string> mentions;
    } cases[] = {
        {"block { type box; min (0.3 0.05); max (0.44 0.1); }", {"sphMakeCaseDict:", "cuts wall 'tank'"}},
        {"block { type box; min (0.2 0.05); max (0.3 2); }", {"sphMakeCaseDict:", "solid 'block'", "outside the domain"}},
        {"block { type box; min (0 0); max (0.4 0.3); }", {"sphMakeCaseDict:", "fluid block 'water'", "wholly inside"}},
    };
    for (const auto& c : cases) {
        TempDir dir("badSolid");
        writeObstacleTank(dir.path, false, c.solid);
        expectRejected(runApp("sphMakeCase", "-case " + dir.path), c.mentions);
        EXPECT_FALSE(std::ifstream(dir.path + "/0/particles.bin")) << c.solid;
    }
}
