// mDBC walls (boundaries/MdbcWall.H): each wall particle's depth as sphMakeCase records it mirrors the particle
// through the face, edge or corner it stands for; the extrapolation from the ghost node reproduces a linear
// density field at the wall particle exactly (the property that makes mDBC first-order, and that the dummy walls'
// Shepard sum at the particle lacks), the same split over threads, with the free-slip velocity mirrored; a ghost
// node without fluid keeps the background; a case without depths is refused; a tank at rest stays at rest.
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>
#include "TestSupport.H"
#include "backends/HostBackend.H"
#include "boundaries/MdbcWall.H"
#include "caseio/CaseSettings.H"
#include "caseio/StateFile.H"
#include "kernels/CubicSpline.H"
#include "setup/MakeCase.H"

using namespace sph;
using namespace sphtest;

namespace {

// writeTankCase with `boundary mdbc;` and delta-SPH: without a density diffusion the first-order extrapolation
// feeds the fluid's density noise back into the walls, 2 d from the ghost node, and this tank's pressure error grows
// from 2 % at 0.25 s to 61 % at 1 s (measured; English et al. 2022 and DualSPHysics run mDBC with one too).
void writeMdbcTank(const std::string& c, double dp, double width, double depth, double endTime, double writeInterval) {
    writeTankCase(c, dp, width, depth, endTime, writeInterval);
    std::string schemes = readFile(c + "/system/sphSchemes");
    schemes.replace(schemes.find("boundary repulsive;"), 19,
                    "boundary mdbc;\nmdbcCoeffs { slip freeSlip; }\ndensityDiffusion deltaSPH;\ndeltaSPHCoeffs { delta 0.1; }");
    writeFile(c + "/system/sphSchemes", schemes);
}

constexpr double rho0 = 1000, dp = 0.01, side = 0.2;

// The density field of the extrapolation test: linear, above rho0 at every wall particle.
double linearDensity(double x, double y) { return rho0 * (1.01 + 0.02 * x / side - 0.03 * y / side); }

// A 2D fluid lattice filling [0, side]^2 with a linear density and a uniform velocity, sorted by cell, and wall
// particles of a tank's floor and its lower-left corner in the three layers of the dummy walls, with their depths.
struct Scene {
    PhysicsParameters p;
    CellGrid<double, 2> grid;
    std::vector<Packed4<double>> xRho, uP;
    std::vector<int> cellStart;
    std::vector<double> x[2], normal[2], depth, rho, pressure, c, u[2];
    std::vector<int> cornerParticle;   // 1 at the corner, 0 on the floor

    Scene() {
        p.dimension = 2;
        p.dp = dp;
        p.h = 1.3 * dp;
        p.mass = rho0 * dp * dp;
        p.P0 = rho0 * 20 * 20 / 7;
        const double lo[2] = {-0.05, -0.05}, hi[2] = {side + 0.05, side + 0.05};
        grid = CellGrid<double, 2>::forSupport(lo, hi, p.supportRadius(), 2);
        const int n = static_cast<int>(std::lround(side / dp));
        std::vector<Packed4<double>> records, velocities;
        std::vector<int> key;
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const double px = (i + 0.5) * dp, py = (j + 0.5) * dp;
                records.push_back({{px, py, 0, linearDensity(px, py)}});
                velocities.push_back({{0.3, -0.1, 0, 0}});
                key.push_back(grid.clampedIndex(Vec<double, 2>{{px, py}}));
            }
        cellStart.assign(grid.cellCount() + 1, 0);
        for (int k : key) ++cellStart[k + 1];
        for (int k = 0; k < grid.cellCount(); ++k) cellStart[k + 1] += cellStart[k];
        std::vector<int> next(cellStart.begin(), cellStart.end() - 1);
        xRho.resize(records.size());
        uP.resize(records.size());
        for (std::size_t m = 0; m < records.size(); ++m) {
            xRho[next[key[m]]] = records[m];
            uP[next[key[m]]++] = velocities[m];
        }
        for (int l = 0; l < 3; ++l) {
            const double o = (l + 0.5) * dp;
            for (int i = 5; i < n - 5; ++i) add(i * dp + 0.5 * dp, -o, 0, 1, o, 0);
            add(-o, -o, std::sqrt(0.5), std::sqrt(0.5), std::sqrt(2.0) * o, 1);
        }
        for (std::vector<double>* a : {&rho, &pressure, &c, &u[0], &u[1]}) a->assign(depth.size(), 0);
    }
    void add(double px, double py, double nx, double ny, double d, int corner) {
        x[0].push_back(px);
        x[1].push_back(py);
        normal[0].push_back(nx);
        normal[1].push_back(ny);
        depth.push_back(d);
        cornerParticle.push_back(corner);
    }

    // The wall state by MdbcWall's extrapolation, each wall particle split over `parts` threads.
    void extrapolate(int parts) {
        FluidView<double, 2> f{};
        f.n = static_cast<int>(xRho.size());
        f.xRho = xRho.data();
        f.uP = uP.data();
        SolidView<double, 2> s{};
        for (int d = 0; d < 2; ++d) {
            s.x[d] = x[d].data();
            s.normal[d] = normal[d].data();
            s.wallU[d] = u[d].data();
        }
        s.depth = depth.data();
        s.wallRho = rho.data();
        s.wallP = pressure.data();
        s.wallC = c.data();
        s.groups = 1;
        const Tait<double> eos(rho0, p.P0, 7, 0);
        using Extrapolation = MdbcWall<double, 2>::Extrapolation<CubicSpline<double, 2>>;
        // Gravity is given to show that mDBC takes none: the field is the fluid's alone.
        HostBackend::forEachSplit(static_cast<int>(depth.size()), parts,
                                  Extrapolation{f, grid, cellStart.data(), s, s.group[0], Vec<double, 2>{{0, -9.81}}, 0,
                                                CubicSpline<double, 2>(p.h), eos, MdbcWall<double, 2>(p), nullptr});
    }
};

} // namespace

TEST(MdbcWall, ExtrapolationReproducesALinearDensityAtTheWallParticle) {
    Scene scene;
    scene.extrapolate(1);
    const std::vector<double> whole = scene.rho;
    double worst = 0, ghostOnly = 0;
    for (std::size_t k = 0; k < scene.depth.size(); ++k) {
        const double expected = linearDensity(scene.x[0][k], scene.x[1][k]);
        worst = std::max(worst, std::abs(scene.rho[k] - expected) / rho0);
        // What the ghost node's own value would give: off by 2 depth grad rho . n.
        const double gx = scene.x[0][k] + 2 * scene.depth[k] * scene.normal[0][k], gy = scene.x[1][k] + 2 * scene.depth[k] * scene.normal[1][k];
        ghostOnly = std::max(ghostOnly, std::abs(linearDensity(gx, gy) - expected) / rho0);
        // Free slip: the fluid's uniform (0.3, -0.1) with its normal part reversed.
        const double un = 0.3 * scene.normal[0][k] - 0.1 * scene.normal[1][k];
        EXPECT_NEAR(scene.u[0][k], 0.3 - 2 * un * scene.normal[0][k], 1e-12) << k;
        EXPECT_NEAR(scene.u[1][k], -0.1 - 2 * un * scene.normal[1][k], 1e-12) << k;
        EXPECT_NEAR(scene.pressure[k], scene.p.P0 * (std::pow(scene.rho[k] / rho0, 7) - 1), 1e-9 * scene.p.P0) << k;
    }
    std::printf("linear density at %zu wall particles (3 at the corner): worst %.2e of rho0; the ghost's own value "
                "would be off by up to %.2e\n", scene.depth.size(), worst, ghostOnly);
    EXPECT_LT(worst, 1e-10);
    EXPECT_GT(ghostOnly, 1e-3);
    // The same sums split over 4 threads a wall particle, added in the device's tree.
    scene.extrapolate(4);
    for (std::size_t k = 0; k < whole.size(); ++k) EXPECT_NEAR(scene.rho[k], whole[k], 1e-11 * rho0) << k;
}

TEST(MdbcWall, GhostNodeWithoutFluidKeepsTheBackground) {
    Scene scene;
    for (double& d : scene.depth) d += 1.0;   // every ghost node a metre above the water
    scene.extrapolate(1);
    for (std::size_t k = 0; k < scene.depth.size(); ++k) {
        EXPECT_DOUBLE_EQ(scene.pressure[k], 0.0) << k;
        EXPECT_NEAR(scene.rho[k], rho0, 1e-9) << k;
        EXPECT_DOUBLE_EQ(scene.u[0][k], 0.0) << k;
    }
}

TEST(MdbcWall, DepthsMirrorEachParticleThroughItsFaceOrCorner) {
    TempDir dir("mdbcDepths");
    writeMdbcTank(dir.path, 0.02, 0.4, 0.2, 0.1, 0.1);
    const MadeCase made = makeCase(dir.path, 0);
    const CaseState& s = made.state;
    ASSERT_EQ(s.solidDepth.size(), s.solidCount());
    int corners = 0, besideCorners = 0;
    for (std::size_t k = 0; k < s.solidCount(); ++k) {
        const double x = s.solidPosition[0][k], y = s.solidPosition[1][k], d = s.solidDepth[k];
        const double nx = s.solidNormal[0][k], ny = s.solidNormal[1][k];
        const bool besideCorner = (x < 0 || x > 0.4) && y < 0 && std::abs(std::abs(nx) - std::abs(ny)) > 0.5;
        if (besideCorner) {
            // Beside a corner on a face's normal line that misses the tank (the floor's layer 1 at x = -dp/2): the
            // depth stays the layer's offset, and the ghost node lies in the other wall's layers, where the corrected
            // interpolation still reaches the fluid (a linear field stays exact, test above).
            ++besideCorners;
            EXPECT_NEAR(std::fmod(d / 0.02 + 1e-9, 1.0), 0.5, 1e-6) << "particle at (" << x << ", " << y << ")";
            continue;
        }
        // The tank's faces x = 0, x = 0.4 and y = 0: the ghost is the particle reflected through each face it lies behind.
        const double gx = x + 2 * d * nx, gy = y + 2 * d * ny;
        const double mx = x < 0 ? -x : x > 0.4 ? 0.8 - x : x, my = y < 0 ? -y : y;
        EXPECT_NEAR(gx, mx, 1e-9) << "particle at (" << x << ", " << y << ")";
        EXPECT_NEAR(gy, my, 1e-9) << "particle at (" << x << ", " << y << ")";
        corners += (x < 0 || x > 0.4) && y < 0;
    }
    EXPECT_EQ(corners, 6);         // three layers at each lower corner, mirrored through it
    EXPECT_EQ(besideCorners, 12);  // 0, 2 and 4 in the three layers at each
    // The depths travel with the particle file.
    writeInitialCase(dir.path, made);
    EXPECT_EQ(readStateFile(dir.path + "/0/particles.bin").solidDepth, s.solidDepth);
}

TEST(MdbcWall, CaseWithoutDepthsIsRefused) {
    TempDir dir("mdbcNoDepths");
    writeMdbcTank(dir.path, 0.02, 0.4, 0.2, 0.02, 0.02);
    ASSERT_EQ(runApp("sphMakeCase", "-case " + dir.path).exitCode, 0);
    CaseState s = readStateFile(dir.path + "/0/particles.bin");
    s.solidDepth.assign(s.solidCount(), 0.0);   // as a particle file of format version 2 reads
    writeStateFile(dir.path + "/0/particles.bin", s);
    const RunResult r = runApp("sphSolve", "-case " + dir.path);
    expectRejected(r, {"system/sphSchemes", "boundary mdbc", "run sphMakeCase again"});
}

TEST(MdbcWall, StillTankStaysStillWithHydrostaticPressure) {
    TempDir dir("mdbcStill");
    const double spacing = 0.02;
    writeMdbcTank(dir.path, spacing, 0.4, 0.2, 1.0, 1.0);
    ASSERT_EQ(runApp("sphMakeCase", "-case " + dir.path).exitCode, 0);
    const RunResult r = runApp("sphSolve", "-case " + dir.path);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const PhysicsParameters p = readPhysics(dir.path);
    const CaseState s = readStateFile(dir.path + "/1/particles.bin");
    double maxSpeed = 0, meanSpeed = 0, lowest = 1e300, meanError = 0;
    for (std::size_t i = 0; i < s.fluidCount(); ++i) {
        const double speed = std::hypot(s.velocity[0][i], s.velocity[1][i]);
        maxSpeed = std::max(maxSpeed, speed);
        meanSpeed += speed / s.fluidCount();
        lowest = std::min(lowest, s.position[1][i]);
        const double pressure = p.P0 * (std::pow(s.density[i] / p.rho0, p.gamma) - 1);
        meanError += std::abs(pressure - p.rho0 * p.gravityMagnitude() * (0.2 - s.position[1][i])) /
                     (p.rho0 * p.gravityMagnitude() * 0.2) / s.fluidCount();
    }
    std::printf("mdbc at 1 s: speed mean %.5f max %.5f m/s, floor gap %.3f dp, pressure error mean %.4f of rho0 g H\n",
                meanSpeed, maxSpeed, lowest / spacing, meanError);
    // Issue 18's targets for a boundary that carries the pressure (the dummy walls' test has the same bounds).
    EXPECT_LT(meanSpeed, 0.005);
    EXPECT_LT(maxSpeed, 0.03);
    EXPECT_NEAR(lowest / spacing, 0.5, 0.1);
    EXPECT_LT(meanError, 0.015);
}
