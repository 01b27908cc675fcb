// The dummy wall's backstop (boundaries/DummyWall.H, interact): a fluid particle in front of the wall's surface
// feels nothing from it, one past the surface is pushed along the normal by c^2 backstop (depth past the surface)
// / dp^2, shared out along a row of wall particles by a hat that sums to one wherever the particle stands, from
// every layer it is past the surface of; the coefficient scales it and 0 turns it off. The fluid particle and the
// wall particles carry the background pressure and no velocity, and the scheme has no viscosity, so the pair's
// own terms are zero and what is left is the backstop alone. Expected values are the formula's, computed here.
#include <gtest/gtest.h>
#include <cmath>
#include <vector>
#include "boundaries/DummyWall.H"
#include "diffusion/NoDiffusion.H"
#include "interactions/FluidPair.H"
#include "interactions/Scheme.H"
#include "kernels/CubicSpline.H"
#include "viscosity/NoViscosity.H"

using namespace sph;

namespace {

constexpr double dp = 0.02, c0 = 17.3;
using Wall = DummyWall<double, 2>;
using Pair = FluidPair<double, 2, Scheme<CubicSpline<double, 2>, NoViscosity<double, 2>, NoDiffusion<double, 2>, Wall>>;

PhysicsParameters parameters(double backstop) {
    PhysicsParameters p;
    p.dimension = 2;
    p.dp = dp;
    p.h = 1.3 * dp;
    p.mass = p.rho0 * dp * dp;
    p.P0 = p.rho0 * c0 * c0 / p.gamma;
    if (backstop >= 0) p.boundaryCoeffs.numbers["backstop"] = backstop;
    return p;
}

// A floor (surface y = 0, normal +y) in three layers at y = -dp/2, -3dp/2, -5dp/2, wall particles every dp in x.
struct Floor {
    std::vector<double> x, y, nx, ny, rho, p, c, ux, uy;
    SolidView<double, 2> view{};
    Floor() {
        for (int layer = 0; layer < 3; ++layer)
            for (int i = -8; i <= 8; ++i) {
                x.push_back(i * dp);
                y.push_back(-(layer + 0.5) * dp);
                nx.push_back(0);
                ny.push_back(1);
                rho.push_back(1000);
                p.push_back(0);
                c.push_back(c0);
                ux.push_back(0);
                uy.push_back(0);
            }
        view.x[0] = x.data(), view.x[1] = y.data();
        view.normal[0] = nx.data(), view.normal[1] = ny.data();
        view.wallRho = rho.data(), view.wallP = p.data(), view.wallC = c.data();
        view.wallU[0] = ux.data(), view.wallU[1] = uy.data();
        view.groups = 1;
    }
};

struct Result {
    Vec<double, 2> acceleration;
    bool behind;
};

// Every wall particle's interact on a fluid particle at rest at (x, y) with the background pressure.
Result push(const PhysicsParameters& p, double x, double y) {
    const Floor floor;
    const Wall wall(p);
    const Pair pair(p);
    Pair::Particle pi;
    pi.x = Vec<double, 2>{{x, y}};
    pi.u = Vec<double, 2>::zero();
    pi.rho = 1000;
    pi.p = 0;
    pi.c = c0;
    Result r{Vec<double, 2>::zero(), false};
    double densitySum = 0;
    for (std::size_t k = 0; k < floor.x.size(); ++k)
        r.behind |= wall.interact(pair, pi, pi.x, pi.u, floor.view, static_cast<int>(k), 0.0, densitySum, r.acceleration);
    EXPECT_EQ(densitySum, 0);
    return r;
}

} // namespace

TEST(DummyWallBackstop, NothingInFrontOfTheSurface) {
    for (double y : {0.5 * dp, 0.25 * dp, 1e-6 * dp})
        for (double x : {0.0, 0.3 * dp, 0.5 * dp}) {
            const Result r = push(parameters(-1), x, y);
            EXPECT_EQ(r.acceleration[0], 0) << x << " " << y;
            EXPECT_EQ(r.acceleration[1], 0) << x << " " << y;
            EXPECT_FALSE(r.behind);
        }
}

TEST(DummyWallBackstop, PushGrowsWithTheDepthPastTheSurfaceFromEachLayer) {
    const double scale = c0 * c0 / (dp * dp);
    // depth: the particle's depth below the surface; expected push: the sum over the layers it is past the
    // surface of (the first layer's surface is y = 0, the second's y = -dp, the third's -2 dp), each
    // c^2 (depth past that layer's surface) / dp^2 times the row's hats (summing to one).
    for (double x : {0.0, 0.3 * dp, 0.5 * dp, -0.85 * dp})
        for (double depth : {0.2 * dp, 0.8 * dp, 1.2 * dp, 2.3 * dp}) {
            double expected = 0;
            for (int layer = 0; layer < 3; ++layer) expected += std::max(depth - layer * dp, 0.0);
            const Result r = push(parameters(-1), x, -depth);
            EXPECT_NEAR(r.acceleration[0], 0, 1e-9 * scale * dp) << x << " " << depth;
            EXPECT_NEAR(r.acceleration[1], scale * expected, 1e-9 * scale * expected) << x << " " << depth;
            // The guard's flag: more than dp/2 past a layer's particle, i.e. a spacing past the surface.
            EXPECT_EQ(r.behind, depth > dp) << x << " " << depth;
        }
}

TEST(DummyWallBackstop, CoefficientScalesItAndZeroTurnsItOff) {
    const Result one = push(parameters(-1), 0.3 * dp, -0.4 * dp);
    const Result two = push(parameters(2.5), 0.3 * dp, -0.4 * dp);
    const Result off = push(parameters(0), 0.3 * dp, -0.4 * dp);
    EXPECT_NEAR(one.acceleration[1], c0 * c0 * 0.4 / dp, 1e-9 * c0 * c0 / dp);
    EXPECT_NEAR(two.acceleration[1], 2.5 * one.acceleration[1], 1e-9 * one.acceleration[1]);
    EXPECT_EQ(off.acceleration[1], 0);
}
