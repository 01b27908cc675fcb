// The repulsive boundary force (boundaries/RepulsiveWall.H) on flat walls against Monaghan & Kos (1999) as the
// header writes it, evaluated here from scratch: f = n R(psi) P(xi) strength, R(psi) = A (1 - q)/sqrt(q) with
// q = max(psi/2h, 0.02), P(xi) = (1 + cos(pi xi/db))/2, strength = max(eps(z) + eps(u_perp), the full-strength
// ramp within one boundary spacing). Also the two strength scales, the crossing flag (the wall guard) and the
// partition of unity along a wall (2D row, 3D square lattice, also tilted). Edge and corner particles (a box's
// normalised sums of face normals): single particles against the header's rule (each face pushes as a face
// particle), and whole boxes made by sphMakeCase's Box shape: inside a tank (concave corners and edges) the walls
// push as two or three whole flat walls; around a body (convex) each face pushes as a flat wall up to its edge,
// and no fluid particle outside the box is flagged as behind a wall.
#include <gtest/gtest.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>
#include "boundaries/RepulsiveWall.H"
#include "dictionary/Dictionary.H"
#include "setup/Shape.H"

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

// The 3D partition of unity on a wall tilted about an axis (a lattice along that axis and along the tilted
// direction): the tangent basis is the lattice's, not two coordinate axes (which shrink the tilted spacing).
TEST(RepulsiveWall, TangentialWeightsAlongATiltedWallSumToOneIn3D) {
    const double A = 0.5 * hydrostaticScale(), psi = 1.5 * db, depthEps = 0.6;
    const double expected = MonaghanKos::R(A, psi) * depthEps;
    const RepulsiveWall<double, 3> wall(wallParameters<3>("hydrostatic", 0.5));
    // tilted about y, about x and about z
    const std::vector<FlatWall<3>> walls = {{{{0.6, 0, 0.8}}, {{{{0, 1, 0}}, {{0.8, 0, -0.6}}}}},
                                            {{{0, -0.28, 0.96}}, {{{{1, 0, 0}}, {{0, 0.96, 0.28}}}}},
                                            {{{0.8, -0.6, 0}}, {{{{0, 0, 1}}, {{0.6, 0.8, 0}}}}}};
    for (const FlatWall<3>& w : walls)
        for (const auto& [s1, s2] : {std::pair{0.0, 0.0}, std::pair{0.13 * db, 0.77 * db}, std::pair{-0.5 * db, 2.31 * db}}) {
            Vec<double, 3> total = Vec<double, 3>::zero();
            for (int k = -6; k <= 6; ++k)
                for (int l = -6; l <= 6; ++l)
                    wall.accumulate(onWall<3>(w, psi, {s1 - k * db, s2 - l * db}), w.n, Vec<double, 3>::zero(), depthEps,
                                    total);
            for (int d = 0; d < 3; ++d)
                EXPECT_NEAR(total[d], expected * w.n[d], 1e-12 * expected)
                    << "normal (" << w.n[0] << ", " << w.n[1] << ", " << w.n[2] << "), offsets " << s1 / db << ", " << s2 / db;
        }
}

namespace {

// The header's edge and corner particles (normal components equal over 2 or 3 axes, the rest zero): along each
// of those axes k a face particle of normal sign(n_k) e_k: sign(n_k) e_k R(|d_k|) prod_{j != k} P(d_j)
// max(eps(z) + eps(u_k sign(n_k)), ramp(d_k sign(n_k))).
template <int Dim>
Vec<double, Dim> cornerReference(double A, const Vec<double, Dim>& n, const Vec<double, Dim>& d,
                                 const Vec<double, Dim>& u, double depthEps) {
    Vec<double, Dim> f = Vec<double, Dim>::zero();
    for (int k = 0; k < Dim; ++k) {
        if (std::abs(n[k]) < 0.1) continue;
        const double sign = n[k] > 0 ? 1 : -1;
        std::array<double, Dim - 1> xi{};
        for (int j = 0, m = 0; j < Dim; ++j)
            if (j != k) xi[m++] = d[j];
        f[k] += sign * MonaghanKos{A}.force(sign * d[k], xi, sign * u[k], depthEps);
    }
    return f;
}

template <int Dim>
Vec<double, Dim> unit(const std::array<double, Dim>& v) {
    double len = 0;
    for (double c : v) len += c * c;
    Vec<double, Dim> n;
    for (int k = 0; k < Dim; ++k) n[k] = v[k] / std::sqrt(len);
    return n;
}

template <int Dim>
std::string text(const Vec<double, Dim>& v, double scale = 1) {
    std::string s = "(";
    for (int k = 0; k < Dim; ++k) s += (k ? ", " : "") + std::to_string(v[k] / scale);
    return s + ")";
}

template <int Dim>
void expectVector(const Vec<double, Dim>& actual, const Vec<double, Dim>& expected, double scale, const std::string& what) {
    for (int k = 0; k < Dim; ++k)
        EXPECT_NEAR(actual[k], expected[k], 1e-10 * scale) << what << " component " << k << ": got " << text<Dim>(actual)
                                                             << ", expected " << text<Dim>(expected);
}

} // namespace

// Single edge and corner particles at chosen offsets (inside the footprint, at its edge, behind one face, behind
// all), still, approaching and receding, against the header's rule computed here from the formula.
TEST(RepulsiveWall, EdgeAndCornerParticlesPushAlongEachOfTheirFacesAsFaceParticles) {
    const double A = 0.5 * hydrostaticScale();
    const RepulsiveWall<double, 2> wall2(wallParameters<2>("hydrostatic", 0.5));
    const RepulsiveWall<double, 3> wall3(wallParameters<3>("hydrostatic", 0.5));
    const double scale = MonaghanKos::R(A, 0);
    for (const auto& normal : {std::array<double, 2>{1, 1}, std::array<double, 2>{-1, 1}, std::array<double, 2>{1, -1}})
        for (const auto& offset : {std::array<double, 2>{0.3, 0.2}, std::array<double, 2>{1.5, 0.4},
                                   std::array<double, 2>{-0.3, 0.6}, std::array<double, 2>{0.7, -0.2},
                                   std::array<double, 2>{3.1, 0.05}, std::array<double, 2>{0.45, 4.5}})
            for (const Vec<double, 2>& u : {Vec<double, 2>{{0, 0}}, Vec<double, 2>{{-1.5, 0.4}}, Vec<double, 2>{{0.2, -0.3}}}) {
                const Vec<double, 2> n = unit<2>(normal);
                Vec<double, 2> d;
                for (int k = 0; k < 2; ++k) d[k] = offset[k] * db * (normal[k] > 0 ? 1 : -1);
                Vec<double, 2> a = Vec<double, 2>::zero();
                EXPECT_FALSE(wall2.accumulate(d, n, u, 0.3, a));
                expectVector<2>(a, cornerReference<2>(A, n, d, u, 0.3), scale,
                                "2D corner " + text<2>(n) + ", d/db " + text<2>(d, db));
            }
    // 3D: the tank's edges (x-y, x-z: the tie between n_x and n_z, y-z) and corners, a box's corner (-1, -1, 1)
    for (const auto& normal : {std::array<double, 3>{1, 1, 0}, std::array<double, 3>{1, 0, 1},
                               std::array<double, 3>{-1, 0, 1}, std::array<double, 3>{0, 1, -1},
                               std::array<double, 3>{1, 1, 1}, std::array<double, 3>{-1, -1, 1}})
        for (const auto& offset : {std::array<double, 3>{0.3, 0.2, 0.6}, std::array<double, 3>{1.5, 0.4, -0.1},
                                   std::array<double, 3>{-0.3, 0.6, 0.15}, std::array<double, 3>{0.7, 3.2, 0.3},
                                   std::array<double, 3>{0.2, 0.1, 4.4}})
            for (const Vec<double, 3>& u : {Vec<double, 3>{{0, 0, 0}}, Vec<double, 3>{{-1.5, 0.4, -0.3}}}) {
                const Vec<double, 3> n = unit<3>(normal);
                Vec<double, 3> d;
                for (int k = 0; k < 3; ++k) d[k] = offset[k] * db * (normal[k] < 0 ? -1 : 1);
                Vec<double, 3> a = Vec<double, 3>::zero();
                EXPECT_FALSE(wall3.accumulate(d, n, u, 0.3, a));
                expectVector<3>(a, cornerReference<3>(A, n, d, u, 0.3), scale,
                                "3D edge/corner " + text<3>(n) + ", d/db " + text<3>(d, db));
            }
}

// The crossing threshold at an edge or corner particle: behind EVERY one of its faces by more than half a
// spacing, within its footprint. Behind one face but in front of another is outside a convex corner (fluid),
// and must not stop the run: the box corner flagged a particle 0.136 m in front of the box.
TEST(RepulsiveWall, CrossingFlagAtEdgesAndCornersOnlyBehindAllTheirFaces) {
    const RepulsiveWall<double, 2> wall2(wallParameters<2>("hydrostatic", 0.5));
    const RepulsiveWall<double, 3> wall3(wallParameters<3>("hydrostatic", 0.5));
    struct Case2 {
        std::array<double, 2> d;
        bool behind;
    };
    const Vec<double, 2> n2 = unit<2>({1, 1});
    for (const Case2& c : {Case2{{-0.6, -0.7}, true}, Case2{{-0.6, -1.2}, true}, Case2{{-0.4, -0.9}, false},
                           Case2{{0.3, -0.9}, false}, Case2{{-0.9, 0.3}, false}, Case2{{-1.1, -1.2}, false},
                           Case2{{-0.45, -0.45}, false}}) {
        Vec<double, 2> a = Vec<double, 2>::zero();
        EXPECT_EQ(wall2.accumulate(Vec<double, 2>{{c.d[0] * db, c.d[1] * db}}, n2, Vec<double, 2>::zero(), 0.02, a), c.behind)
            << "2D corner, d/db (" << c.d[0] << ", " << c.d[1] << ")";
    }
    struct Case3 {
        std::array<double, 3> n, d;
        bool behind;
    };
    for (const Case3& c : {Case3{{-1, -1, 1}, {0.6, 0.7, -0.55}, true}, Case3{{-1, -1, 1}, {0.6, 0.7, 0.2}, false},
                           Case3{{-1, -1, 1}, {-0.2, 0.7, -0.8}, false}, Case3{{1, 0, 1}, {-0.6, 0.3, -0.7}, true},
                           Case3{{1, 0, 1}, {-0.6, 1.1, -0.7}, false}, Case3{{1, 0, 1}, {0.2, 0.3, -0.9}, false}}) {
        Vec<double, 3> a = Vec<double, 3>::zero();
        const Vec<double, 3> d{{c.d[0] * db, c.d[1] * db, c.d[2] * db}};
        EXPECT_EQ(wall3.accumulate(d, unit<3>(c.n), Vec<double, 3>::zero(), 0.02, a), c.behind)
            << "3D normal " << text<3>(unit<3>(c.n)) << ", d/db " << text<3>(d, db);
    }
    // The case: a box corner with normal (-1, -1, 1)/sqrt(3), a fluid particle 0.6 db behind its tangent
    // plane but 0.136 m from it along the plane (above the box's top face): out of the corner's reach.
    const Vec<double, 3> n = unit<3>({-1, -1, 1});
    const Vec<double, 3> d = -0.6 * db * n + 0.136 * unit<3>({1, 0, 1});
    Vec<double, 3> a = Vec<double, 3>::zero();
    EXPECT_FALSE(wall3.accumulate(d, n, Vec<double, 3>::zero(), 0.02, a));
    expectVector<3>(a, Vec<double, 3>::zero(), 1, "out of the corner's reach");
}

namespace {

// A box's one layer of boundary particles as sphMakeCase makes it (setup/shapes/Box.C): edges and corners carry
// the normalised sum of their faces' normals.
std::vector<BoundaryParticle> boxSurface(const std::string& box, int dim, Normals normals) {
    return Shape::New(Dictionary::parse("type box; " + box, "system/sphMakeCaseDict"), dim)->surface(db, normals, {});
}

// The force on a fluid particle at x from every particle of a surface, and whether any flags it as behind.
template <int Dim>
std::pair<Vec<double, Dim>, bool> surfaceForce(const RepulsiveWall<double, Dim>& wall,
                                               const std::vector<BoundaryParticle>& surface, const Vec<double, Dim>& x,
                                               const Vec<double, Dim>& u, double depthEps) {
    Vec<double, Dim> total = Vec<double, Dim>::zero();
    bool behind = false;
    for (const BoundaryParticle& b : surface) {
        Vec<double, Dim> d, n;
        for (int k = 0; k < Dim; ++k) {
            d[k] = x[k] - b.x[k];
            n[k] = b.normal[k];
        }
        behind |= wall.accumulate(d, n, u, depthEps, total);
    }
    return {total, behind};
}

// The push of a whole flat wall at signed distance psi from it (R eps, the tangential weights summing to one)
// along its normal: sign e_k.
double wholeWall(double A, double psi, double uPerp, double depthEps) {
    return MonaghanKos{A}.force(psi, std::array<double, 0>{}, uPerp, depthEps);
}

} // namespace

// Inside a tank (inward normals) at a concave corner and along its edges: the fluid feels the walls as whole flat
// walls, each face's lattice (with its edge and corner particles) a partition of unity up to the corner: the
// force is the sum over the walls within reach of e_k R(psi_k) strength_k. Today's diagonal corner normal gave a
// weaker, diagonal push there (the particle squeezed through the end wall at the floor). Behind one wall near the
// corner the other wall's lattice ends, tapered by the corner's P.
TEST(RepulsiveWall, ConcaveCornersAndEdgesPushAsWholeFlatWalls) {
    const double A = 0.5 * hydrostaticScale(), scale = MonaghanKos::R(A, 0);
    const RepulsiveWall<double, 2> wall2(wallParameters<2>("hydrostatic", 0.5));
    const std::vector<BoundaryParticle> tank2 = boxSurface("min (0 0); max (0.06 0.06);", 2, Normals::inward);
    for (const auto& x : {std::array<double, 2>{0.3, 0.2}, std::array<double, 2>{0.05, 0.9}, std::array<double, 2>{1.5, 0.4},
                          std::array<double, 2>{0.7, 2.3}, std::array<double, 2>{2.5, 2.5}, std::array<double, 2>{0.2, 4.0},
                          std::array<double, 2>{1.0, 1.0}, std::array<double, 2>{0.01, 0.5}})
        for (const Vec<double, 2>& u : {Vec<double, 2>{{0, 0}}, Vec<double, 2>{{-0.8, -0.4}}})
            for (double depthEps : {0.02, 0.6}) {
                const Vec<double, 2> at{{x[0] * db, x[1] * db}};
                const auto [force, behind] = surfaceForce<2>(wall2, tank2, at, u, depthEps);
                const Vec<double, 2> expected{{wholeWall(A, at[0], u[0], depthEps), wholeWall(A, at[1], u[1], depthEps)}};
                EXPECT_FALSE(behind) << "2D tank corner, x/db " << text<2>(at, db);
                expectVector<2>(force, expected, scale, "2D tank corner, x/db " + text<2>(at, db));
            }
    // behind the end wall by 0.3 db, 0.6 db above the floor: the end wall whole, the floor ending at the corner
    {
        const Vec<double, 2> at{{-0.3 * db, 0.6 * db}};
        const auto [force, behind] = surfaceForce<2>(wall2, tank2, at, Vec<double, 2>::zero(), 0.02);
        EXPECT_FALSE(behind);
        expectVector<2>(force, Vec<double, 2>{{wholeWall(A, -0.3 * db, 0, 0.02), wholeWall(A, 0.6 * db, 0, 0.02) * MonaghanKos::P(0.3 * db)}},
                        scale, "2D behind the end wall at the corner");
    }
    // 3D: the corner at the origin, the x-y, x-z and y-z edges away from it, and a face's middle.
    const RepulsiveWall<double, 3> wall3(wallParameters<3>("hydrostatic", 0.5));
    const std::vector<BoundaryParticle> tank3 = boxSurface("min (0 0 0); max (0.06 0.06 0.06);", 3, Normals::inward);
    for (const auto& x : {std::array<double, 3>{0.3, 0.2, 0.6}, std::array<double, 3>{1.4, 0.1, 0.5},
                          std::array<double, 3>{0.2, 3.1, 0.8}, std::array<double, 3>{0.3, 0.4, 5.2},
                          std::array<double, 3>{0.3, 5.5, 0.4}, std::array<double, 3>{6.3, 0.4, 0.7},
                          std::array<double, 3>{1.1, 1.3, 0.9}, std::array<double, 3>{6.1, 5.7, 0.45}})
        for (const Vec<double, 3>& u : {Vec<double, 3>{{0, 0, 0}}, Vec<double, 3>{{-0.8, 0.1, -0.4}}}) {
            const Vec<double, 3> at{{x[0] * db, x[1] * db, x[2] * db}};
            const auto [force, behind] = surfaceForce<3>(wall3, tank3, at, u, 0.3);
            Vec<double, 3> expected;
            for (int k = 0; k < 3; ++k) expected[k] = wholeWall(A, at[k], u[k], 0.3);
            EXPECT_FALSE(behind) << "3D tank, x/db " << text<3>(at, db);
            expectVector<3>(force, expected, scale, "3D tank, x/db " + text<3>(at, db));
        }
}

// Around a body (outward normals) at a convex corner and along its edges: beside a face, up to its edge, the push
// along that face's normal is the whole flat wall's (its lattice, edge particles included, a partition of unity);
// past the edge it tapers off with the edge particles' P; and no fluid particle outside the box is flagged as
// behind a wall, while one inside, more than half a spacing behind every face near it, is. (The edge particle's
// other face also pushes there, along the face: the header says so; not asserted here.)
TEST(RepulsiveWall, ConvexCornersAndEdgesPushAlongEachFaceUpToItsEdge) {
    const double A = 0.5 * hydrostaticScale(), scale = MonaghanKos::R(A, 0);
    const RepulsiveWall<double, 2> wall2(wallParameters<2>("hydrostatic", 0.5));
    // the box's corner at the origin, the box at x < 0, y < 0: faces x = 0 (normal +x) and y = 0 (normal +y)
    const std::vector<BoundaryParticle> body2 = boxSurface("min (-0.06 -0.06); max (0 0);", 2, Normals::outward);
    for (double x : {0.05, 0.3, 0.9, 1.7, 3.5})
        for (double y : {-4.0, -1.3, -0.6, -0.2, 0.0}) {
            const Vec<double, 2> at{{x * db, y * db}};
            const auto [force, behind] = surfaceForce<2>(wall2, body2, at, Vec<double, 2>::zero(), 0.02);
            EXPECT_FALSE(behind) << "2D beside the face x = 0, x/db " << text<2>(at, db);
            EXPECT_NEAR(force[0], wholeWall(A, at[0], 0, 0.02), 1e-10 * scale) << "2D beside the face x = 0, x/db " << text<2>(at, db);
        }
    for (double x : {0.05, 0.3, 0.9, 1.7})
        for (double y : {0.1, 0.5, 0.8, 2.5}) {
            const Vec<double, 2> at{{x * db, y * db}};
            const auto [force, behind] = surfaceForce<2>(wall2, body2, at, Vec<double, 2>::zero(), 0.02);
            EXPECT_FALSE(behind) << "2D past the corner, x/db " << text<2>(at, db);
            expectVector<2>(force, Vec<double, 2>{{wholeWall(A, at[0], 0, 0.02) * MonaghanKos::P(at[1]),
                                                   wholeWall(A, at[1], 0, 0.02) * MonaghanKos::P(at[0])}},
                            scale, "2D past the corner, x/db " + text<2>(at, db));
        }
    // no flag anywhere outside the box; inside, more than half a spacing behind both faces, flagged
    for (double x = -3.05; x < 6; x += 0.3)
        for (double y = -3.05; y < 6; y += 0.3) {
            const Vec<double, 2> at{{x * db, y * db}};
            const bool outside = x > 0 || y > 0, deep = x < -0.5 && y < -0.5;
            const bool behind = surfaceForce<2>(wall2, body2, at, Vec<double, 2>::zero(), 0.02).second;
            if (outside) {
                EXPECT_FALSE(behind) << "2D outside the body, x/db " << text<2>(at, db);
            }
            if (deep) {
                EXPECT_TRUE(behind) << "2D inside the body, x/db " << text<2>(at, db);
            }
        }
    // 3D: the box corner, normal (-1, -1, 1)/sqrt(3): the box at x > 0, y > 0, z < 0
    const RepulsiveWall<double, 3> wall3(wallParameters<3>("hydrostatic", 0.5));
    const std::vector<BoundaryParticle> body3 = boxSurface("min (0 0 -0.06); max (0.06 0.06 0);", 3, Normals::outward);
    // beside the face x = 0 (normal -x), below its top edge and along its x-y edge
    for (const auto& x : {std::array<double, 3>{-0.3, 2.2, -1.4}, std::array<double, 3>{-0.9, 0.0, -0.5},
                          std::array<double, 3>{-1.6, 0.4, 0.0}, std::array<double, 3>{-0.2, 0.1, -0.1},
                          std::array<double, 3>{-0.5, 6.2, -4.1}}) {
        const Vec<double, 3> at{{x[0] * db, x[1] * db, x[2] * db}};
        const auto [force, behind] = surfaceForce<3>(wall3, body3, at, Vec<double, 3>::zero(), 0.02);
        EXPECT_FALSE(behind) << "3D beside the face x = 0, x/db " << text<3>(at, db);
        EXPECT_NEAR(force[0], -wholeWall(A, -at[0], 0, 0.02), 1e-10 * scale) << "3D beside the face x = 0, x/db " << text<3>(at, db);
    }
    // above the top face (normal +z), up to its edges
    for (const auto& x : {std::array<double, 3>{0.3, 2.2, 0.4}, std::array<double, 3>{0.0, 0.0, 1.3},
                          std::array<double, 3>{4.1, 0.05, 0.7}}) {
        const Vec<double, 3> at{{x[0] * db, x[1] * db, x[2] * db}};
        const auto [force, behind] = surfaceForce<3>(wall3, body3, at, Vec<double, 3>::zero(), 0.02);
        EXPECT_FALSE(behind) << "3D above the top face, x/db " << text<3>(at, db);
        EXPECT_NEAR(force[2], wholeWall(A, at[2], 0, 0.02), 1e-10 * scale) << "3D above the top face, x/db " << text<3>(at, db);
    }
    // no flag outside, the flag inside more than half a spacing behind the three faces
    for (double x = -2.05; x < 3; x += 0.45)
        for (double y = -2.05; y < 3; y += 0.45)
            for (double z = -3.05; z < 2; z += 0.45) {
                const Vec<double, 3> at{{x * db, y * db, z * db}};
                const bool outside = x < 0 || y < 0 || z > 0, deep = x > 0.5 && y > 0.5 && z < -0.5;
                const bool behind = surfaceForce<3>(wall3, body3, at, Vec<double, 3>::zero(), 0.02).second;
                if (outside) {
                    EXPECT_FALSE(behind) << "3D outside the body, x/db " << text<3>(at, db);
                }
                if (deep) {
                    EXPECT_TRUE(behind) << "3D inside the body, x/db " << text<3>(at, db);
                }
            }
    // the particle, 0.136 m in front of the box along the corner's tangent plane
    const Vec<double, 3> n = unit<3>({-1, -1, 1});
    const Vec<double, 3> far = -0.6 * db * n + 0.136 * unit<3>({1, 0, 1});
    EXPECT_FALSE(surfaceForce<3>(wall3, body3, far, Vec<double, 3>::zero(), 0.02).second);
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
