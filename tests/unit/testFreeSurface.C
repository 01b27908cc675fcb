// Free-surface detection (Marrone et al. 2010, seed Eq. 14) on lattice blocks where the answer is known,
// and sphSurface end to end: its files, and every bad input rejected with a message naming the cause.
#include <gtest/gtest.h>
#include <cmath>
#include <filesystem>
#include "TestSupport.H"
#include "caseio/ParticleSnapshot.H"
#include "post/FreeSurface.H"
#include "post/SurfaceOutput.H"
#include "vtkio/VtkWriter.H"

namespace fs = std::filesystem;
using namespace sphtest;

namespace {

constexpr double dp = 0.01;

sph::PhysicsParameters latticeParameters(int dimension, const std::string& kernel = "cubicSpline") {
    sph::PhysicsParameters p;
    p.dimension = dimension;
    p.dp = dp;
    p.h = 1.3 * dp;
    p.rho0 = 1000;
    p.mass = p.rho0 * std::pow(dp, dimension);
    p.kernel = kernel;
    p.solidSpacing = dp / 2;
    return p;
}

void addParticle(sph::ParticleSnapshot& s, double x, double y, double z, sph::ParticleKind kind) {
    s.position.insert(s.position.end(), {x, y, z});
    s.velocity.insert(s.velocity.end(), {0, 0, 0});
    s.density.push_back(1000);
    s.pressure.push_back(0);
    s.kind.push_back(static_cast<int>(kind));
    s.id.push_back(static_cast<int>(s.kind.size()));
}

// An nx x ny block of fluid on a lattice of spacing dp filling [0, nx dp] x [0, ny dp]; with walls, a
// tank of boundary particles at spacing dp/2 along y = 0 and x = 0, nx dp up to twice the fluid depth.
sph::ParticleSnapshot block2D(int nx, int ny, bool walls) {
    sph::ParticleSnapshot s;
    s.dimension = 2;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) addParticle(s, (i + 0.5) * dp, (j + 0.5) * dp, 0, sph::ParticleKind::fluid);
    if (walls) {
        for (int k = 0; k <= 2 * nx; ++k) addParticle(s, k * dp / 2, 0, 0, sph::ParticleKind::wall);
        for (int k = 1; k <= 4 * ny; ++k) {
            addParticle(s, 0, k * dp / 2, 0, sph::ParticleKind::wall);
            addParticle(s, nx * dp, k * dp / 2, 0, sph::ParticleKind::wall);
        }
    }
    return s;
}

sph::ParticleSnapshot block3D(int n) {
    sph::ParticleSnapshot s;
    s.dimension = 3;
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i)
                addParticle(s, (i + 0.5) * dp, (j + 0.5) * dp, (k + 0.5) * dp, sph::ParticleKind::fluid);
    return s;
}

int latticeIndex(double x) { return static_cast<int>(std::floor(x / dp)); }

} // namespace

TEST(FreeSurface, BlockSurfaceIsExactlyItsOuterLayer) {
    const int nx = 24, ny = 12;
    for (const std::string kernel : {"cubicSpline", "wendlandC2"}) {
        const sph::ParticleSnapshot s = block2D(nx, ny, false);
        const sph::FreeSurface f = sph::detectFreeSurface(s, latticeParameters(2, kernel), {});
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                const int k = i + nx * j;
                const bool outer = i == 0 || j == 0 || i == nx - 1 || j == ny - 1;
                EXPECT_EQ(f.surface[k], outer ? 1 : 0) << kernel << " particle (" << i << ", " << j << ") lambda " << f.lambda[k];
                // Normals point out of the block: along the outward axis on the sides, diagonal at corners.
                const double nx_ = f.normal[3 * k], ny_ = f.normal[3 * k + 1];
                const double ex = i == 0 ? -1 : i == nx - 1 ? 1 : 0, ey = j == 0 ? -1 : j == ny - 1 ? 1 : 0;
                if (outer) {
                    EXPECT_GT((nx_ * ex + ny_ * ey) / std::hypot(ex, ey), 0.95) << kernel << " (" << i << ", " << j << ")";
                }
                // A full neighbourhood (more than 2h = 2.6 dp from every edge) renormalises to lambda = 1,
                // up to the lattice sum's departure from the integral at h = 1.3 dp (2.6% for Wendland).
                if (i >= 3 && j >= 3 && i < nx - 3 && j < ny - 3) {
                    EXPECT_NEAR(f.lambda[k], 1.0, 0.03) << kernel;
                }
            }
        EXPECT_EQ(f.surfaceCount, std::size_t(2 * (nx + ny) - 4)) << kernel;
    }
}

TEST(FreeSurface, WallsAreNotFreeSurface) {
    // The same block in a tank: only the top layer is surface; the layers against the bottom and the
    // side walls, and the two top corners touching a wall that rises above them, are not.
    const int nx = 24, ny = 12;
    const sph::ParticleSnapshot s = block2D(nx, ny, true);
    const sph::FreeSurface f = sph::detectFreeSurface(s, latticeParameters(2), {});
    for (int k = 0; k < nx * ny; ++k) {
        const int i = latticeIndex(s.position[3 * k]), j = latticeIndex(s.position[3 * k + 1]);
        const bool top = j == ny - 1 && i > 0 && i < nx - 1;
        EXPECT_EQ(f.surface[k], top ? 1 : 0) << "particle (" << i << ", " << j << ") lambda " << f.lambda[k];
        if (top) {
            EXPECT_GT(f.normal[3 * k + 1], 0.95);
        }
    }
    for (std::size_t k = nx * ny; k < s.size(); ++k) {
        EXPECT_EQ(f.surface[k], 0);
        EXPECT_EQ(f.lambda[k], -1.0);  // boundary particles are not classified
    }
    // Without the scan region the lambda threshold alone also takes the layers against the walls.
    sph::FreeSurfaceSettings noScan;
    noScan.scanRegion = false;
    EXPECT_GT(sph::detectFreeSurface(s, latticeParameters(2), noScan).surfaceCount, f.surfaceCount);
}

TEST(FreeSurface, IsolatedParticleAndCubeIn3D) {
    sph::ParticleSnapshot s = block3D(8);
    addParticle(s, 0.5, 0.5, 0.5, sph::ParticleKind::fluid);  // a droplet far from the cube
    const sph::FreeSurface f = sph::detectFreeSurface(s, latticeParameters(3), {});
    const std::size_t droplet = s.size() - 1;
    EXPECT_EQ(f.surface[droplet], 1);
    EXPECT_EQ(f.lambda[droplet], 0.0);
    for (int k = 0; k < 8 * 8 * 8; ++k) {
        const int i = k % 8, j = (k / 8) % 8, l = k / 64;
        const bool outer = i == 0 || j == 0 || l == 0 || i == 7 || j == 7 || l == 7;
        EXPECT_EQ(f.surface[k], outer ? 1 : 0) << "(" << i << ", " << j << ", " << l << ") lambda " << f.lambda[k];
        if (l == 7 && i > 0 && j > 0 && i < 7 && j < 7) {
            EXPECT_GT(f.normal[3 * k + 2], 0.95);
        }
    }
    EXPECT_EQ(f.surfaceCount, std::size_t(8 * 8 * 8 - 6 * 6 * 6 + 1));
}

TEST(FreeSurface, ElevationProfileTakesTheHighestParticlePerBin) {
    std::vector<sph::SurfacePoint> points(4);
    points[0].x[0] = 0.004, points[0].x[1] = 0.20;
    points[1].x[0] = 0.006, points[1].x[1] = 0.22;
    points[2].x[0] = 0.031, points[2].x[1] = 0.25;
    points[3].x[0] = -0.001, points[3].x[1] = 0.1;
    const auto profile = sph::elevationProfile(points, 0.0, 0.01);
    ASSERT_EQ(profile.size(), 3u);
    EXPECT_NEAR(profile[0].x, -0.005, 1e-12);
    EXPECT_NEAR(profile[1].x, 0.005, 1e-12);
    EXPECT_EQ(profile[1].height, 0.22);
    EXPECT_NEAR(profile[2].x, 0.035, 1e-12);
}

namespace {

const char* surfaceDict =
    "FoamFile { format ascii; class dictionary; location \"system\"; object sphSurfaceDict; }\n"
    "lambdaSurface 0.2;\nlambdaInterior 0.75;\nscanRegion on;\nelevationBinWidth 1;\n";

// A 2D tank (0.4 m x 0.2 m at dp = 0.02) with its 0/ time directory and a sphSurfaceDict.
struct MadeTank {
    TempDir dir{"surface"};
    std::string c = dir.path;
    MadeTank() {
        writeTankCase(c);
        writeFile(c + "/system/sphSurfaceDict", surfaceDict);
        const RunResult r = runApp("sphMakeCase", "-case " + c);
        EXPECT_EQ(r.exitCode, 0) << r.output;
    }
};

} // namespace

TEST(FreeSurface, SphSurfaceWritesCsvVtpElevationAndSeries) {
    MadeTank t;
    const RunResult r = runApp("sphSurface", "-case " + t.c);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const std::string out = t.c + "/postProcessing/sphSurface";
    // 20 columns; the top particles of the two end columns touch the tank walls and are not surface.
    const auto points = sph::readSurfaceCsv(out + "/0/surface.csv", 2);
    EXPECT_EQ(points.size(), 18u) << r.output;
    for (const auto& q : points) {
        EXPECT_NEAR(q.x[1], 0.19, 1e-9);
        EXPECT_GT(q.normal[1], 0.9);
    }
    EXPECT_EQ(sph::readElevationCsv(out + "/0/elevation.csv").size(), 18u);
    const sph::ParticleSnapshot v = sph::readVtp(out + "/0/surface.vtp");
    ASSERT_EQ(v.extraScalars.size(), 2u);
    EXPECT_EQ(v.extraScalars[0].first, "freeSurface");
    EXPECT_EQ(v.extraScalars[1].first, "lambda");
    double flagged = 0;
    for (double x : v.extraScalars[0].second) flagged += x;
    EXPECT_EQ(flagged, 18);
    EXPECT_NE(readFile(out + "/sphSurface.pvd").find("0/surface.vtp"), std::string::npos);
}

TEST(FreeSurface, SphSurface3DCaseHasNoElevation) {
    TempDir dir("surface3d");
    copyTutorial("damBreak3D", dir.path, 0.1, 0.05);
    writeFile(dir.path + "/system/sphSurfaceDict", surfaceDict);
    ASSERT_EQ(runApp("sphMakeCase", "-case " + dir.path + " -dp 0.1").exitCode, 0);
    const RunResult r = runApp("sphSurface", "-case " + dir.path + " -latestTime");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const std::string out = dir.path + "/postProcessing/sphSurface/0/";
    EXPECT_FALSE(sph::readSurfaceCsv(out + "surface.csv", 3).empty());
    EXPECT_FALSE(fs::exists(out + "elevation.csv"));
}

TEST(FreeSurface, SphSurfaceRejectsBadInput) {
    MadeTank t;
    const std::string dict = t.c + "/system/sphSurfaceDict";
    expectRejected(runApp("sphSurface", "-case " + t.c + " -time 0.5"), {"-time 0.5", "available times: 0"});
    writeFile(dict, std::string(surfaceDict) + "scanRadius 2;\n");
    expectRejected(runApp("sphSurface", "-case " + t.c), {"sphSurfaceDict:6", "unknown keyword 'scanRadius'"});
    writeFile(dict, std::string(surfaceDict).replace(std::string(surfaceDict).find("0.75"), 4, "0.1"));
    expectRejected(runApp("sphSurface", "-case " + t.c), {"lambdaInterior", "larger than lambdaSurface"});
    writeFile(dict, std::string(surfaceDict).replace(std::string(surfaceDict).find("scanRegion on;"), 14, ""));
    expectRejected(runApp("sphSurface", "-case " + t.c), {"scanRegion", "missing"});
    fs::remove(dict);
    expectRejected(runApp("sphSurface", "-case " + t.c), {dict, "cannot open"});
    writeFile(dict, surfaceDict);
    fs::remove_all(t.c + "/0");
    expectRejected(runApp("sphSurface", "-case " + t.c), {"no time directories"});
}
