// The repulsive boundary force (boundaries/RepulsiveWall.H) on flat walls against Monaghan & Kos (1999) as the
// header writes it, evaluated here from scratch: f = n R(psi) P(xi) strength, R(psi) = A (1 - q)/sqrt(q) with
// q = max(psi/2h, 0.02), P(xi) = (1 + cos(pi xi/db))/2, strength = max(eps(z) + eps(u_perp), the full-strength
// ramp within one boundary spacing). Also the two strength scales, the crossing flag (the wall guard) and the
// partition of unity along a wall. Corners (diagonal normals) are left out: their tangential split is known
// to be approximate.
#include <gtest/gtest.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>
#include "boundaries/RepulsiveWall.H"

using namespace sph;

namespace {

constexpr double pi = 3.14159265358979323846;
// The still water 0.21 m deep over a floor at 0.04 m, and c0 not 20 m/s: level and depth differ, and so do
// c0 and eps(u_perp)'s 20, so that one cannot stand for the other.
constexpr double h = 0.013, db = 0.005, c0 = 17.3, g = 9.81, stillWaterLevel = 0.25, depth = 0.21;

// A still-water case: gravity along -y (2D) or -z (3D), the boundary strength as `strength` and `coefficient`
// say (each left out when empty or negative, to get the defaults).
template <int Dim>
PhysicsParameters wallParameters(const std::string& strength, double coefficient) {
    PhysicsParameters p;
    p.dimension = Dim;
    p.h = h;
    p.solidSpacing = db;
    p.P0 = p.rho0 * c0 * c0 / p.gamma;
    p.gravity[Dim - 1] = -g;
    p.stillWaterLevel = stillWaterLevel;
    p.stillWaterDepth = depth;
    if (!strength.empty()) p.boundaryCoeffs.words["strength"] = strength;
    if (coefficient >= 0) p.boundaryCoeffs.numbers["coefficient"] = coefficient;
    return p;
}

// Monaghan & Kos (1999), with the header's additions (the qMin clamp, the ramp to full strength).
struct MonaghanKos {
    double A;   // coefficient c0^2/h or coefficient g h0/h

    static double R(double A, double psi) {
        double q = std::abs(psi) / (2 * h);
        if (q >= 1) return 0;
        q = std::max(q, 0.02);
        return A * (1 - q) / std::sqrt(q);
    }
    static double P(double xi) { return std::abs(xi) < db ? 0.5 * (1 + std::cos(pi * xi / db)) : 0.0; }
    // eps(u_perp): approaching walls only, 20 |u_perp|/c0 up to 1.
    static double epsApproach(double uPerp) { return uPerp < 0 ? std::min(1.0, 20 * std::abs(uPerp) / c0) : 0.0; }
    // Full strength at the boundary particle and behind it, falling linearly to none one spacing in front.
    static double ramp(double psi) { return std::clamp(1 - psi / db, 0.0, 1.0); }
    // The force per unit mass along n at normal distance psi (signed: negative behind the wall), tangential
    // offsets xi (one in 2D, two in 3D) and normal velocity uPerp.
    template <std::size_t T>
    double force(double psi, const std::array<double, T>& xi, double uPerp, double depthEps) const {
        double weight = 1;
        for (double x : xi) weight *= P(x);
        return R(A, psi) * weight * std::max(depthEps + epsApproach(uPerp), ramp(psi));
    }
};

// A flat wall: its normal (into the fluid) and tangent axes.
template <int Dim>
struct FlatWall {
    Vec<double, Dim> n;
    std::array<Vec<double, Dim>, Dim - 1> t;
};

// 2D: a floor, a tilted wall and a right-hand wall; 3D: the six axis-aligned faces.
template <int Dim>
std::vector<FlatWall<Dim>> flatWalls() {
    if constexpr (Dim == 2) {
        return {{{{0, 1}}, {{{{1, 0}}}}}, {{{0.6, 0.8}}, {{{{-0.8, 0.6}}}}}, {{{-1, 0}}, {{{{0, 1}}}}}};
    } else {
        std::vector<FlatWall<3>> walls;
        for (int axis = 0; axis < 3; ++axis)
            for (double sign : {1.0, -1.0}) {
                FlatWall<3> w{Vec<double, 3>::zero(), {Vec<double, 3>::zero(), Vec<double, 3>::zero()}};
                w.n[axis] = sign;
                w.t[0][(axis + 1) % 3] = 1;
                w.t[1][(axis + 2) % 3] = 1;
                walls.push_back(w);
            }
        return walls;
    }
}

// Tangential offsets inside, at the edge of and outside one boundary particle's footprint.
template <int Dim>
std::vector<std::array<double, Dim - 1>> tangentialOffsets() {
    if constexpr (Dim == 2) return {{0.0}, {0.3 * db}, {-0.7 * db}, {1.1 * db}};
    else return {{0.0, 0.0}, {0.3 * db, -0.2 * db}, {-0.7 * db, 0.45 * db}, {0.3 * db, 1.05 * db}};
}

// Offset d of the fluid particle from the boundary particle, and its velocity relative to the wall.
template <int Dim>
Vec<double, Dim> onWall(const FlatWall<Dim>& w, double normal, const std::array<double, Dim - 1>& tangential) {
    Vec<double, Dim> v = normal * w.n;
    for (int k = 0; k < Dim - 1; ++k) v += tangential[k] * w.t[k];
    return v;
}

// accumulate's acceleration (from zero) and flag against n * reference force and `behind`.
template <int Dim>
void expectForce(const RepulsiveWall<double, Dim>& wall, const FlatWall<Dim>& w, const Vec<double, Dim>& d,
                 const Vec<double, Dim>& u, double depthEps, double expected, bool behind, const std::string& what) {
    Vec<double, Dim> acceleration = Vec<double, Dim>::zero();
    EXPECT_EQ(wall.accumulate(d, w.n, u, depthEps, acceleration), behind) << what;
    for (int k = 0; k < Dim; ++k)
        EXPECT_NEAR(acceleration[k], expected * w.n[k], 1e-12 * std::abs(expected)) << what << " component " << k;
}

// Every flat wall, normal distance (behind the wall, within the ramp, across the support, just outside it),
// tangential offset, normal velocity (receding, approaching slowly, approaching faster than c0/20) and depth
// factor, in front of the wall or less than half a spacing behind it (no crossing).
template <int Dim>
void checkFlatWalls(const PhysicsParameters& p, double A) {
    const RepulsiveWall<double, Dim> wall(p);
    const MonaghanKos reference{A};
    for (const FlatWall<Dim>& w : flatWalls<Dim>())
        for (double psi : {-0.3 * db, 0.3 * db, 0.8 * db, 1.5 * db, 0.5 * 2 * h, 0.95 * 2 * h, 1.02 * 2 * h})
            for (const auto& xi : tangentialOffsets<Dim>())
                for (double uPerp : {0.5, -0.2, -1.5})
                    for (double depthEps : {0.02, 0.6}) {
                        const std::array<double, Dim - 1> slide{0.7};   // along the first tangent
                        const std::string what = std::to_string(Dim) + "D, normal (" + std::to_string(w.n[0]) + ", " +
                                                 std::to_string(w.n[1]) + ", ...), psi/db " + std::to_string(psi / db) +
                                                 ", xi/db " + std::to_string(xi[0] / db) + ", u_perp " +
                                                 std::to_string(uPerp) + ", eps(z) " + std::to_string(depthEps);
                        expectForce<Dim>(wall, w, onWall<Dim>(w, psi, xi), onWall<Dim>(w, uPerp, slide), depthEps,
                                         reference.force(psi, xi, uPerp, depthEps), false, what);
                    }
}

double soundSpeedScale() { return c0 * c0 / h; }
double hydrostaticScale() { return g * depth / h; }

} // namespace

TEST(RepulsiveWall, FlatWallForceIsMonaghanKosWithTheirStrengthByDefault) {
    checkFlatWalls<2>(wallParameters<2>("", -1), 0.01 * soundSpeedScale());
    checkFlatWalls<3>(wallParameters<3>("", -1), 0.01 * soundSpeedScale());
}

TEST(RepulsiveWall, FlatWallForceWithSoundSpeedStrengthIsCoefficientC0SquaredOverH) {
    checkFlatWalls<2>(wallParameters<2>("soundSpeed", 0.3), 0.3 * soundSpeedScale());
    checkFlatWalls<3>(wallParameters<3>("soundSpeed", 0.3), 0.3 * soundSpeedScale());
}

TEST(RepulsiveWall, FlatWallForceWithHydrostaticStrengthIsCoefficientGDepthOverH) {
    checkFlatWalls<2>(wallParameters<2>("hydrostatic", 0.5), 0.5 * hydrostaticScale());
    checkFlatWalls<3>(wallParameters<3>("hydrostatic", 0.5), 0.5 * hydrostaticScale());
}

// Close to the boundary particle (and just behind it) q is held at 0.02: the push there is A 0.98/sqrt(0.02),
// finite; beyond q = 0.02 the formula itself applies.
TEST(RepulsiveWall, QIsHeldAtQMinCloseToTheWall) {
    const double A = 0.5 * hydrostaticScale();
    const RepulsiveWall<double, 2> wall(wallParameters<2>("hydrostatic", 0.5));
    const FlatWall<2> floor = flatWalls<2>()[0];
    const Vec<double, 2> still = Vec<double, 2>::zero();
    const double clamped = A * (1 - 0.02) / std::sqrt(0.02);
    // depth factor 1: full strength whatever the ramp, so the force is R alone
    for (double q : {0.0, 0.005, 0.0199, -0.015})
        expectForce<2>(wall, floor, onWall<2>(floor, q * 2 * h, {0.0}), still, 1.0, clamped, false,
                       "q " + std::to_string(q));
    expectForce<2>(wall, floor, onWall<2>(floor, 0.03 * 2 * h, {0.0}), still, 1.0, A * 0.97 / std::sqrt(0.03), false,
                   "q 0.03");
}

// The guard's flag: behind the wall by more than half a spacing AND within the particle's footprint (|xi| < db,
// |psi| < 2h); there the wall pushes back at full strength.
TEST(RepulsiveWall, CrossingFlagOnlyBeyondHalfASpacingBehindWithinTheFootprint) {
    const double A = 0.5 * hydrostaticScale();
    const PhysicsParameters p = wallParameters<2>("hydrostatic", 0.5);
    const RepulsiveWall<double, 2> wall(p);
    const RepulsiveWall<double, 3> wall3(wallParameters<3>("hydrostatic", 0.5));
    const Vec<double, 2> still = Vec<double, 2>::zero();
    struct Case {
        double psi, xi;
        bool behind;
    };
    for (const FlatWall<2>& w : flatWalls<2>())
        for (const Case& c : {Case{-0.4 * db, 0, false}, Case{-0.6 * db, 0, true}, Case{-0.6 * db, 0.7 * db, true},
                              Case{-1.5 * db, -0.2 * db, true}, Case{-0.6 * db, 1.1 * db, false},
                              Case{-1.01 * 2 * h, 0, false}, Case{0.6 * db, 0, false}})
            expectForce<2>(wall, w, onWall<2>(w, c.psi, {c.xi}), still, 0.02,
                           MonaghanKos{A}.force(c.psi, std::array<double, 1>{c.xi}, 0, 0.02), c.behind,
                           "psi/db " + std::to_string(c.psi / db) + ", xi/db " + std::to_string(c.xi / db));
    // 3D: outside the footprint along either tangent axis clears the flag.
    for (const FlatWall<3>& w : flatWalls<3>())
        for (const auto& [xi, behind] : {std::pair{std::array<double, 2>{0.3 * db, -0.5 * db}, true},
                                         std::pair{std::array<double, 2>{1.1 * db, 0.0}, false},
                                         std::pair{std::array<double, 2>{0.0, -1.1 * db}, false}})
            expectForce<3>(wall3, w, onWall<3>(w, -0.6 * db, xi), Vec<double, 3>::zero(), 0.02,
                           MonaghanKos{A}.force(-0.6 * db, xi, 0, 0.02), behind, "3D behind the wall");
}

// The header's claim: P over a row (3D: a square lattice) of boundary particles at spacing db sums to one for any
// tangential offset, so a particle sliding along a flat wall feels a constant push, R(psi) eps.
TEST(RepulsiveWall, TangentialWeightsAlongAFlatWallSumToOne) {
    const double A = 0.5 * hydrostaticScale(), psi = 1.5 * db, depthEps = 0.6;
    const double expected = MonaghanKos::R(A, psi) * depthEps;
    const std::vector<double> offsets = {0.0, 0.13 * db, 0.5 * db, 0.77 * db, 2.31 * db, -0.9 * db};
    const RepulsiveWall<double, 2> wall2(wallParameters<2>("hydrostatic", 0.5));
    for (const FlatWall<2>& w : flatWalls<2>())
        for (double s : offsets) {
            Vec<double, 2> total = Vec<double, 2>::zero();
            for (int k = -6; k <= 6; ++k)
                wall2.accumulate(onWall<2>(w, psi, {s - k * db}), w.n, Vec<double, 2>::zero(), depthEps, total);
            for (int d = 0; d < 2; ++d) EXPECT_NEAR(total[d], expected * w.n[d], 1e-12 * expected) << "2D offset " << s / db;
        }
    const RepulsiveWall<double, 3> wall3(wallParameters<3>("hydrostatic", 0.5));
    for (const FlatWall<3>& w : flatWalls<3>())
        for (std::size_t o = 0; o < offsets.size(); ++o) {
            const double s1 = offsets[o], s2 = offsets[(o + 2) % offsets.size()];
            Vec<double, 3> total = Vec<double, 3>::zero();
            for (int k = -6; k <= 6; ++k)
                for (int l = -6; l <= 6; ++l)
                    wall3.accumulate(onWall<3>(w, psi, {s1 - k * db, s2 - l * db}), w.n, Vec<double, 3>::zero(),
                                     depthEps, total);
            for (int d = 0; d < 3; ++d)
                EXPECT_NEAR(total[d], expected * w.n[d], 1e-12 * expected) << "3D offsets " << s1 / db << ", " << s2 / db;
        }
}

// eps(z) of Monaghan & Kos, z the height above the still-water level along the up vector (against gravity):
// 0.02 at and above it, |z|/h0 + 0.02 down to z = -h0.
TEST(RepulsiveWall, DepthFactorIsMonaghanKosEpsZ) {
    const RepulsiveWall<double, 2> wall2(wallParameters<2>("", -1));
    const RepulsiveWall<double, 3> wall3(wallParameters<3>("", -1));
    for (double z : {0.05, 0.0, -0.25 * depth, -0.9 * depth, -depth}) {
        const double expected = z >= 0 ? 0.02 : std::abs(z) / depth + 0.02;
        EXPECT_NEAR(wall2.depthFactor(Vec<double, 2>{{0.37, stillWaterLevel + z}}), expected, 1e-12) << "2D z " << z;
        EXPECT_NEAR(wall3.depthFactor(Vec<double, 3>{{0.37, -0.2, stillWaterLevel + z}}), expected, 1e-12) << "3D z " << z;
    }
}

// Below z = -h0 Monaghan & Kos give eps(z) = 1, a jump from the 1.02 just above; the code keeps 1.02 there
// (continuous, as its header says). Only a particle below the still-water depth, under the tank's floor, sees it.
TEST(RepulsiveWall, DepthFactorStaysAtItsValueAtTheStillWaterDepthBelowIt) {
    const RepulsiveWall<double, 2> wall(wallParameters<2>("", -1));
    EXPECT_NEAR(wall.depthFactor(Vec<double, 2>{{0.37, stillWaterLevel - 1.5 * depth}}), 1.02, 1e-12);
}
