// sphMakeCase's shapes: box, cylinder, sphere and stl through the selection table, their fill against
// their volume, their surface against its area (and without holes), the normals' direction, open faces,
// contains() with a margin, the transform, grown(), STL files written here (ASCII and binary) and bad input
// named by file and line. Expected values are the geometry's, computed here, not the shape's own.
#include <gtest/gtest.h>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>
#include "TestSupport.H"
#include "core/FatalError.H"
#include "dictionary/Dictionary.H"
#include "setup/MakeCase.H"
#include "setup/Shape.H"

using namespace sph;
using namespace sphtest;

namespace {

const char* const file = "system/sphMakeCaseDict";

std::unique_ptr<Shape> shape(const std::string& text, int dim) {
    return Shape::New(Dictionary::parse(text, file), dim);
}

bool mentions(const std::string& message, const std::string& part) { return message.find(part) != std::string::npos; }

// A case's file: its path relative to the case and its text.
using CaseFile = std::pair<std::string, std::string>;

// The fluid particles sphMakeCase makes of one fluid block in an empty domain (no walls, no bodies), with
// `files` (an STL) written into the case first.
std::size_t fluidCount(int dim, const std::string& block, double dp, const std::vector<CaseFile>& files = {}) {
    TempDir dir("shapes");
    for (const auto& [path, text] : files) writeFile(dir.path + "/" + path, text);
    const std::string gravity = dim == 2 ? "(0 -9.81)" : "(0 0 -9.81)";
    const std::string domain = dim == 2 ? "min (-1 -1); max (2 2);" : "min (-1 -1 -1); max (2 2 2);";
    writeFile(dir.path + "/constant/fluidProperties",
              Dictionary::header("constant", "fluidProperties") + "rho0 1000;\ngamma 7;\nspeedOfSound 20;\ngravity " +
                  gravity + ";\n");
    writeFile(dir.path + "/system/sphMakeCaseDict",
              Dictionary::header("system", "sphMakeCaseDict") + "dimension " + std::to_string(dim) + ";\ndp " +
                  std::to_string(dp) + ";\nhOverDp 1.3;\ndomain { " + domain + " }\nfluid { block { " + block +
                  " } }\n");
    return makeCase(dir.path, 0).state.fluidCount();
}

// Surface points counted on one face's plane: x[axis] == at, the other coordinates strictly inside.
int onFaceInterior(const std::vector<BoundaryParticle>& points, const Bounds& b, int dim, int axis, double at) {
    int count = 0;
    for (const BoundaryParticle& q : points) {
        bool interior = q.x[axis] == at;
        for (int d = 0; d < dim; ++d)
            if (d != axis) interior = interior && q.x[d] > b.lo[d] && q.x[d] < b.hi[d];
        count += interior;
    }
    return count;
}

} // namespace

TEST(Shapes, BoxFillsItsVolume) {
    // Extents in whole spacings: exactly volume / dp^dim particles.
    EXPECT_EQ(fluidCount(2, "type box; min (0 0); max (0.4 0.2);", 0.02), std::lround(0.4 * 0.2 / (0.02 * 0.02)));
    EXPECT_EQ(fluidCount(3, "type box; min (0 0 0); max (0.3 0.2 0.1);", 0.02),
              std::lround(0.3 * 0.2 * 0.1 / (0.02 * 0.02 * 0.02)));
    // Extents off the lattice: whole rows with the outer centres at least dp/4 inside, 0.412 / 0.02 = 20.6
    // rows -> 20 (a 21st centre would be 0.1 dp inside) and 0.217 / 0.02 = 10.85 -> 11 (0.35 dp inside).
    EXPECT_EQ(fluidCount(2, "type box; min (0 0); max (0.412 0.217);", 0.02), 20u * 11u);
}

TEST(Shapes, BoxSurfaceCoversItsPerimeterAndArea) {
    const double db = 0.01;
    // 2D, 1.003 x 0.5: perimeter / db = 300.6.
    const auto square = shape("type box; min (0 0); max (1.003 0.5);", 2);
    const double perimeter = 2 * (1.003 + 0.5) / db;
    EXPECT_NEAR(square->surface(db, Normals::inward, {}).size(), perimeter, 0.01 * perimeter);
    // Open at the top: the top's length is gone (its two end points stay with the side walls).
    const double openPerimeter = (1.003 + 2 * 0.5) / db;
    EXPECT_NEAR(square->surface(db, Normals::inward, {"yMax"}).size(), openPerimeter, 0.01 * openPerimeter);
    // 3D, 0.5 x 0.4 x 0.3: area / db^2 = 9400.
    const auto cube = shape("type box; min (0 0 0); max (0.5 0.4 0.3);", 3);
    const double area = 2 * (0.5 * 0.4 + 0.4 * 0.3 + 0.3 * 0.5) / (db * db);
    EXPECT_NEAR(cube->surface(db, Normals::outward, {}).size(), area, 0.01 * area);
    const double openArea = area - 0.5 * 0.4 / (db * db);
    EXPECT_NEAR(cube->surface(db, Normals::outward, {"zMax"}).size(), openArea, 0.02 * openArea);
}

TEST(Shapes, BoxNormalsAreUnitAndPointTheWayAsked) {
    const double db = 0.05, step = 1e-3;
    for (int dim : {2, 3}) {
        const auto box =
            shape(dim == 2 ? "type box; min (0 0); max (1 0.5);" : "type box; min (0 0 0); max (1 0.5 0.3);", dim);
        for (Normals normals : {Normals::inward, Normals::outward}) {
            const std::vector<BoundaryParticle> points = box->surface(db, normals, {});
            ASSERT_FALSE(points.empty());
            for (const BoundaryParticle& q : points) {
                double length = 0;
                Point ahead = q.x;
                for (int d = 0; d < dim; ++d) {
                    length += q.normal[d] * q.normal[d];
                    ahead[d] += step * q.normal[d];
                }
                EXPECT_NEAR(std::sqrt(length), 1.0, 1e-14);
                // On the surface, and a small step along the normal lands inside (tank) or outside (body);
                // at a corner the step is step / sqrt(dim) along each axis, so step / 2 is a safe margin.
                EXPECT_TRUE(box->contains(q.x, 1e-12) && !box->contains(q.x, -1e-12));
                const bool inward = normals == Normals::inward;
                EXPECT_EQ(box->contains(ahead, inward ? -step / 2 : step / 2), inward) << dim << "D";
            }
        }
    }
}

TEST(Shapes, OpenFacesHaveNoParticles) {
    const double db = 0.05;
    const auto tank = shape("type box; min (0 0); max (1 0.5);", 2);
    const Bounds b = tank->bounds();
    EXPECT_GT(onFaceInterior(tank->surface(db, Normals::inward, {}), b, 2, 1, b.hi[1]), 0);
    const std::vector<BoundaryParticle> open = tank->surface(db, Normals::inward, {"yMax"});
    EXPECT_EQ(onFaceInterior(open, b, 2, 1, b.hi[1]), 0);
    // The top corners stay with the side walls, facing across the tank only.
    for (const BoundaryParticle& q : open)
        if (q.x[1] == b.hi[1]) {
            EXPECT_EQ(q.normal[1], 0.0) << q.x[0];
        }

    const auto cube = shape("type box; min (0 0 0); max (1 0.5 0.3);", 3);
    const std::vector<BoundaryParticle> twoOpen = cube->surface(db, Normals::outward, {"xMin", "zMax"});
    EXPECT_EQ(onFaceInterior(twoOpen, cube->bounds(), 3, 0, 0.0), 0);
    EXPECT_EQ(onFaceInterior(twoOpen, cube->bounds(), 3, 2, 0.3), 0);
    EXPECT_GT(onFaceInterior(twoOpen, cube->bounds(), 3, 0, 1.0), 0);
}

TEST(Shapes, BoxContainsWithinAMargin) {
    const auto box = shape("type box; min (0 0); max (1 0.5);", 2);
    EXPECT_TRUE(box->contains({0.5, 0.25, 0}, 0));
    EXPECT_FALSE(box->contains({1.05, 0.25, 0}, 0));
    EXPECT_TRUE(box->contains({1.05, 0.25, 0}, 0.06));
    EXPECT_FALSE(box->contains({1.05, 0.25, 0}, 0.04));
    EXPECT_TRUE(box->contains({1.05, 0.55, 0}, 0.06));   // the box grows by the margin with square corners
    EXPECT_TRUE(box->contains({0.95, 0.25, 0}, -0.04));  // a negative margin: at least that far inside
    EXPECT_FALSE(box->contains({0.95, 0.25, 0}, -0.06));
    EXPECT_FALSE(box->contains({-0.01, 0.25, 0}, 0));
}

TEST(Shapes, KeywordsAreTypeAndTheShapes) {
    EXPECT_EQ(Shape::keywords(Dictionary::parse("type box;", file)),
              (std::vector<std::string>{"type", "transform", "min", "max"}));
    EXPECT_EQ(shape("type box; min (0 0); max (1 1);", 2)->faces(),
              (std::vector<std::string>{"xMin", "xMax", "yMin", "yMax"}));
}

TEST(Shapes, BadInputNamesFileLineAndChoices) {
    const std::string unknown = errorOf([] { shape("min (0 0);\nmax (1 1);\ntype cone;\n", 2); });
    EXPECT_EQ(unknown.rfind(std::string(file) + ":3: ", 0), 0u) << unknown;
    EXPECT_TRUE(mentions(unknown, "cone") && mentions(unknown, "box") && mentions(unknown, "cylinder") &&
                mentions(unknown, "sphere") && mentions(unknown, "stl"))
        << unknown;
    // A missing keyword is reported at the line its sub-dictionary opens.
    const Dictionary walls = Dictionary::parse("tank\n{\n    type box;\n    min (0 0);\n}\n", file);
    const std::string missing = errorOf([&] { Shape::New(walls.subDict("tank"), 2); });
    EXPECT_EQ(missing.rfind(std::string(file) + ":2: ", 0), 0u) << missing;
    EXPECT_TRUE(mentions(missing, "'max'")) << missing;
    const std::string inverted = errorOf([] { shape("type box;\nmin (0 0);\nmax (1 0);\n", 2); });
    EXPECT_EQ(inverted.rfind(std::string(file) + ":3: ", 0), 0u) << inverted;
    EXPECT_TRUE(mentions(inverted, "must exceed min")) << inverted;
    const Dictionary openTop = Dictionary::parse("type box;\nmin (0 0);\nmax (1 1);\nopen (zMax);\n", file);
    const std::string face = errorOf([&] { Shape::New(openTop, 2)->openFaces(openTop); });
    EXPECT_EQ(face.rfind(std::string(file) + ":4: ", 0), 0u) << face;
    EXPECT_TRUE(mentions(face, "zMax") && mentions(face, "yMax")) << face;
}

namespace {

using Triangle = std::array<Point, 3>;

Point minus(const Point& a, const Point& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Point crossOf(const Point& a, const Point& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dotOf(const Point& a, const Point& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double lengthOf(const Point& a) { return std::sqrt(dotOf(a, a)); }

// The triangles of a convex solid turned to face away from `centre` (counter-clockwise seen from outside).
std::vector<Triangle> facingOut(std::vector<Triangle> triangles, const Point& centre) {
    for (Triangle& t : triangles) {
        const Point centroid{(t[0][0] + t[1][0] + t[2][0]) / 3, (t[0][1] + t[1][1] + t[2][1]) / 3,
                             (t[0][2] + t[1][2] + t[2][2]) / 3};
        if (dotOf(crossOf(minus(t[1], t[0]), minus(t[2], t[0])), minus(centroid, centre)) < 0) std::swap(t[1], t[2]);
    }
    return triangles;
}

// The cube [lo, lo + side]^3, two triangles a face.
std::vector<Triangle> cube(double lo, double side) {
    std::vector<Triangle> out;
    for (int axis = 0; axis < 3; ++axis)
        for (int end = 0; end < 2; ++end) {
            Point c[4];
            for (int k = 0; k < 4; ++k) {
                c[k][axis] = lo + end * side;
                c[k][(axis + 1) % 3] = lo + side * (k == 1 || k == 2);
                c[k][(axis + 2) % 3] = lo + side * (k >= 2);
            }
            out.push_back({c[0], c[1], c[2]});
            out.push_back({c[0], c[2], c[3]});
        }
    const double mid = lo + side / 2;
    return facingOut(out, {mid, mid, mid});
}

// The icosahedron around `centre`, each triangle split in four `levels` times, the vertices on the sphere.
std::vector<Triangle> icosphere(const Point& centre, double r, int levels) {
    const double g = (1 + std::sqrt(5.0)) / 2;
    const std::vector<Point> v{{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0}, {0, -1, g}, {0, 1, g},
                               {0, -1, -g}, {0, 1, -g}, {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
    const int faces[20][3] = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                              {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
                              {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
    auto onSphere = [&](const Point& p) {
        const double s = r / lengthOf(p);
        return Point{centre[0] + s * p[0], centre[1] + s * p[1], centre[2] + s * p[2]};
    };
    std::vector<Triangle> out;
    for (const auto& f : faces) out.push_back({v[f[0]], v[f[1]], v[f[2]]});
    for (int level = 0; level < levels; ++level) {
        std::vector<Triangle> finer;
        for (const Triangle& t : out) {
            Point m[3];
            for (int e = 0; e < 3; ++e)
                for (int d = 0; d < 3; ++d) m[e][d] = (t[e][d] + t[(e + 1) % 3][d]) / 2;
            finer.push_back({t[0], m[0], m[2]});
            finer.push_back({m[0], t[1], m[1]});
            finer.push_back({m[2], m[1], t[2]});
            finer.push_back({m[0], m[1], m[2]});
        }
        out = finer;
    }
    for (Triangle& t : out)
        for (Point& p : t) p = onSphere(p);   // the unit-less icosahedron's points, scaled onto the sphere
    return facingOut(out, centre);
}

double volumeOf(const std::vector<Triangle>& triangles) {
    double sum = 0;
    for (const Triangle& t : triangles) sum += dotOf(t[0], crossOf(t[1], t[2])) / 6;
    return sum;
}
double areaOf(const std::vector<Triangle>& triangles) {
    double sum = 0;
    for (const Triangle& t : triangles) sum += lengthOf(crossOf(minus(t[1], t[0]), minus(t[2], t[0]))) / 2;
    return sum;
}

std::string asciiStl(const std::vector<Triangle>& triangles) {
    std::ostringstream s;
    s.precision(17);
    s << "solid test\n";
    for (const Triangle& t : triangles) {
        s << "  facet normal 0 0 0\n    outer loop\n";
        for (const Point& p : t) s << "      vertex " << p[0] << " " << p[1] << " " << p[2] << "\n";
        s << "    endloop\n  endfacet\n";
    }
    s << "endsolid test\n";
    return s.str();
}

std::string binaryStl(const std::vector<Triangle>& triangles) {
    std::string s(80, ' ');
    s.replace(0, 11, "binary test");
    auto put = [&](const void* p, std::size_t n) { s.append(static_cast<const char*>(p), n); };
    const std::uint32_t count = static_cast<std::uint32_t>(triangles.size());
    put(&count, 4);
    for (const Triangle& t : triangles) {
        float values[12] = {0, 0, 0};
        for (int k = 0; k < 3; ++k)
            for (int d = 0; d < 3; ++d) values[3 + 3 * k + d] = static_cast<float>(t[k][d]);
        put(values, sizeof values);
        const std::uint16_t attributes = 0;
        put(&attributes, 2);
    }
    return s;
}

// An stl shape read from a case whose constant/geometry/NAME holds `contents`.
struct StlCase {
    TempDir dir{"stl"};
    std::string dictPath() const { return dir.path + "/system/sphMakeCaseDict"; }
    std::unique_ptr<Shape> read(const std::string& name, const std::string& contents, const std::string& extra = "") {
        writeFile(dir.path + "/constant/geometry/" + name, contents);
        return Shape::New(Dictionary::parse("type stl;\nfile " + name + ";\n" + extra, dictPath()), 3);
    }
};

// The largest distance from a probe point to its nearest particle: a hole in the sampling shows as a gap.
double largestGap(const std::vector<BoundaryParticle>& points, const std::vector<BoundaryParticle>& probes) {
    double gap = 0;
    for (const BoundaryParticle& p : probes) {
        double nearest = 1e300;
        for (const BoundaryParticle& q : points) nearest = std::min(nearest, lengthOf(minus(p.x, q.x)));
        gap = std::max(gap, nearest);
    }
    return gap;
}

// Every particle on the surface, its normal of unit length, a small step along it inside (inward) or out
// (farther than half the step).
void expectNormalsOnSurfaceAndTheWayAsked(const Shape& s, double db, const std::string& what) {
    const int dim = s.dimension();
    const double step = 1e-3;
    for (Normals normals : {Normals::inward, Normals::outward}) {
        const std::vector<BoundaryParticle> points = s.surface(db, normals, {});
        ASSERT_FALSE(points.empty()) << what;
        int wrong = 0;
        for (const BoundaryParticle& q : points) {
            Point ahead = q.x;
            for (int d = 0; d < dim; ++d) ahead[d] += step * q.normal[d];
            const bool inward = normals == Normals::inward;
            // Inward: ahead is inside (not step / 2 deep: an stl particle may lie nearer than that to an edge).
            wrong += std::abs(lengthOf(q.normal) - 1) > 1e-12 || !s.contains(q.x, 1e-9) || s.contains(q.x, -1e-9) ||
                     s.contains(ahead, inward ? 0 : step / 2) != inward;
        }
        EXPECT_EQ(wrong, 0) << what << (normals == Normals::inward ? " inward" : " outward");
    }
}

const double pi = 3.14159265358979323846;

} // namespace

TEST(Shapes, CylinderAndSphereFillTheirVolume) {
    // An oblique 2D cylinder, the rectangle 2r x length: 0.6 x 0.5 at dp 0.01.
    const double area = 2 * 0.3 * 0.5 / (0.01 * 0.01);
    EXPECT_NEAR(fluidCount(2, "type cylinder; point1 (0.2 0.3); point2 (0.5 0.7); radius 0.3;", 0.01), area, 0.01 * area);
    const double circle = pi * 0.3 * 0.3 / (0.01 * 0.01);
    EXPECT_NEAR(fluidCount(2, "type sphere; centre (0.5 0.5); radius 0.3;", 0.01), circle, 0.01 * circle);
    // 3D at dp 0.015: the cylinder r 0.25 along (0.3 0.2 0.4) (length 0.539), the sphere r 0.3.
    const double dp3 = 0.015 * 0.015 * 0.015;
    const double tube = pi * 0.25 * 0.25 * std::sqrt(0.29) / dp3;
    EXPECT_NEAR(fluidCount(3, "type cylinder; point1 (0 0 0); point2 (0.3 0.2 0.4); radius 0.25;", 0.015), tube,
                0.01 * tube);
    const double ball = 4.0 / 3 * pi * 0.3 * 0.3 * 0.3 / dp3;
    EXPECT_NEAR(fluidCount(3, "type sphere; centre (0.5 0.5 0.5); radius 0.3;", 0.015), ball, 0.01 * ball);
}

TEST(Shapes, CylinderAndSphereSurfacesCoverTheirAreas) {
    const double db = 0.01;
    const auto rectangle = shape("type cylinder; point1 (0.2 0.3); point2 (0.5 0.7); radius 0.3;", 2);
    EXPECT_NEAR(rectangle->surface(db, Normals::outward, {}).size(), 2 * (0.5 + 0.6) / db, 0.01 * 2 * 1.1 / db);
    EXPECT_NEAR(rectangle->surface(db, Normals::outward, {"end2"}).size(), (2 * 0.5 + 0.6) / db, 0.01 * 1.6 / db);
    const auto circle = shape("type sphere; centre (0 0); radius 0.3;", 2);
    EXPECT_NEAR(circle->surface(db, Normals::outward, {}).size(), 2 * pi * 0.3 / db, 0.01 * 2 * pi * 0.3 / db);

    const auto tube = shape("type cylinder; point1 (0 0 0); point2 (0.3 0.2 0.4); radius 0.25;", 3);
    const double side = 2 * pi * 0.25 * std::sqrt(0.29) / (db * db), end = pi * 0.25 * 0.25 / (db * db);
    EXPECT_NEAR(tube->surface(db, Normals::outward, {}).size(), side + 2 * end, 0.01 * (side + 2 * end));
    EXPECT_NEAR(tube->surface(db, Normals::outward, {"end1"}).size(), side + end, 0.01 * (side + end));
    // The side open, each end keeps its rim: a disc of rings at whole spacings from its centre to its rim
    // has half a rim more than its area (as a box's lone face keeps its edges).
    const double discs = 2 * (end + pi * 0.25 / db);
    EXPECT_NEAR(tube->surface(db, Normals::outward, {"side"}).size(), discs, 0.01 * discs);
    const auto ball = shape("type sphere; centre (0 0 0); radius 0.3;", 3);
    const double sphereArea = 4 * pi * 0.3 * 0.3 / (db * db);
    EXPECT_NEAR(ball->surface(db, Normals::outward, {}).size(), sphereArea, 0.01 * sphereArea);

    // No holes: every point of a four times finer sampling is within db of a particle.
    for (const Shape* s : {rectangle.get(), circle.get(), tube.get(), ball.get()})
        EXPECT_LT(largestGap(s->surface(0.05, Normals::outward, {}), s->surface(0.0125, Normals::outward, {})), 0.05);
}

TEST(Shapes, CylinderAndSphereNormalsAreUnitAndPointTheWayAsked) {
    expectNormalsOnSurfaceAndTheWayAsked(*shape("type cylinder; point1 (0.2 0.3); point2 (0.5 0.7); radius 0.3;", 2),
                                         0.05, "2D cylinder");
    expectNormalsOnSurfaceAndTheWayAsked(
        *shape("type cylinder; point1 (0 0 0); point2 (0.3 0.2 0.4); radius 0.25;", 3), 0.05, "cylinder");
    expectNormalsOnSurfaceAndTheWayAsked(*shape("type sphere; centre (0.1 0.2); radius 0.3;", 2), 0.05, "circle");
    expectNormalsOnSurfaceAndTheWayAsked(*shape("type sphere; centre (0.1 0.2 0.3); radius 0.3;", 3), 0.05, "sphere");
}

TEST(Shapes, CylinderOpenEndsHaveNoParticles) {
    // Along z: end2 at z = 0.5 open leaves only the side's rim there, facing across the axis.
    const auto tube = shape("type cylinder; point1 (0 0 0); point2 (0 0 0.5); radius 0.2;", 3);
    EXPECT_EQ(tube->faces(), (std::vector<std::string>{"side", "end1", "end2"}));
    int atTop = 0, acrossAtTop = 0;
    for (const BoundaryParticle& q : tube->surface(0.02, Normals::inward, {"end2"}))
        if (std::abs(q.x[2] - 0.5) < 1e-12) {
            ++atTop;
            acrossAtTop += std::abs(q.normal[2]) < 1e-12;
        }
    EXPECT_GT(atTop, 0);
    EXPECT_EQ(acrossAtTop, atTop);
    // The side open: the ends alone, no particle farther than r from the axis between them.
    for (const BoundaryParticle& q : tube->surface(0.02, Normals::inward, {"side"}))
        EXPECT_TRUE(std::abs(q.x[2]) < 1e-12 || std::abs(q.x[2] - 0.5) < 1e-12) << q.x[2];
}

TEST(Shapes, StlCubeAndIcosphereReadAsciiAndBinary) {
    const std::vector<Triangle> box = cube(0.1, 0.4), ball = icosphere({0.5, 0.5, 0.5}, 0.3, 3);
    for (const bool binary : {false, true}) {
        const std::string format = binary ? "binary" : "ascii";
        auto stl = [&](const std::vector<Triangle>& t) { return binary ? binaryStl(t) : asciiStl(t); };
        // The cube on the box's lattice: exactly the box's particles.
        EXPECT_EQ(fluidCount(3, "type stl; file cube.stl;", 0.02, {{"constant/geometry/cube.stl", stl(box)}}),
                  fluidCount(3, "type box; min (0.1 0.1 0.1); max (0.5 0.5 0.5);", 0.02))
            << format;
        // The icosphere (1280 triangles) against its own volume, 0.9 % under the sphere's.
        const double volume = volumeOf(ball) / std::pow(0.015, 3);
        EXPECT_NEAR(fluidCount(3, "type stl; file ball.stl;", 0.015, {{"constant/geometry/ball.stl", stl(ball)}}),
                    volume, 0.01 * volume)
            << format;

        StlCase c;
        const auto cubeShape = c.read("cube.stl", stl(box)), ballShape = c.read("ball.stl", stl(ball));
        for (int d = 0; d < 3; ++d) {
            EXPECT_NEAR(cubeShape->bounds().lo[d], 0.1, 1e-7);
            EXPECT_NEAR(cubeShape->bounds().hi[d], 0.5, 1e-7);
        }
        const double db = 0.01;
        const double cubeArea = areaOf(box) / (db * db), ballArea = areaOf(ball) / (db * db);
        const double sphereArea = 4 * pi * 0.3 * 0.3 / (db * db);
        EXPECT_NEAR(cubeShape->surface(db, Normals::outward, {}).size(), cubeArea, 0.01 * cubeArea);
        EXPECT_NEAR(ballShape->surface(db, Normals::outward, {}).size(), sphereArea, 0.01 * sphereArea);
        EXPECT_NEAR(ballShape->surface(db, Normals::outward, {}).size(), ballArea, 0.01 * ballArea);
        // No holes: the box's and the sphere's own surfaces, finely sampled, within 1.1 db of a particle (the
        // even spread of sample elimination; a square lattice's largest gap is 0.71 db, measured here 1.02 db).
        const auto boxShape = shape("type box; min (0.1 0.1 0.1); max (0.5 0.5 0.5);", 3);
        const auto sphereShape = shape("type sphere; centre (0.5 0.5 0.5); radius 0.3;", 3);
        for (const auto& [sampled, exact] : {std::make_pair(cubeShape.get(), boxShape.get()),
                                             std::make_pair(ballShape.get(), sphereShape.get())})
            EXPECT_LT(largestGap(sampled->surface(0.05, Normals::outward, {}), exact->surface(0.0125, Normals::outward, {})),
                      1.1 * 0.05);
        expectNormalsOnSurfaceAndTheWayAsked(*cubeShape, 0.05, "stl cube " + format);
        expectNormalsOnSurfaceAndTheWayAsked(*ballShape, 0.05, "stl icosphere " + format);
        // Through an edge and a vertex of the cube's triangulation, along a face's diagonal: inside once.
        EXPECT_TRUE(cubeShape->contains({0.3, 0.3, 0.3}, 0));
        EXPECT_TRUE(cubeShape->contains({0.2, 0.2, 0.2}, 0));
        EXPECT_TRUE(cubeShape->contains({0.2, 0.1 + 1e-6, 0.5 - 1e-6}, 0));
        EXPECT_FALSE(cubeShape->contains({0.2, 0.3, 0.5 + 1e-6}, 0));
        EXPECT_FALSE(cubeShape->contains({0.05, 0.1f, 0.1f}, 0));   // the ray along an edge, through two vertices
        EXPECT_FALSE(cubeShape->contains({0.05, 0.3, 0.3}, 0));
        EXPECT_TRUE(cubeShape->contains({0.05, 0.3, 0.3}, 0.06));
        EXPECT_FALSE(cubeShape->contains({0.05, 0.3, 0.3}, 0.04));
        EXPECT_TRUE(cubeShape->contains({0.15, 0.3, 0.3}, -0.04));
        EXPECT_FALSE(cubeShape->contains({0.15, 0.3, 0.3}, -0.06));
        EXPECT_TRUE(cubeShape->faces().empty());
    }
}

TEST(Shapes, TransformMovesBoundsAndContains) {
    // Scaled to 2 x 1 x 0.4, turned 90 degrees about z (x -> y, y -> -x), moved 1 along x.
    const auto box = shape("type box; min (0 0 0); max (1 0.5 0.2);\n"
                           "transform { translate (1 0 0); rotate ((0 0 1) 90); scale 2; }", 3);
    const Point lo{0, 0, 0}, hi{1, 2, 0.4};
    for (int d = 0; d < 3; ++d) {
        EXPECT_NEAR(box->bounds().lo[d], lo[d], 1e-12) << d;
        EXPECT_NEAR(box->bounds().hi[d], hi[d], 1e-12) << d;
    }
    EXPECT_TRUE(box->contains({0.5, 1.9, 0.2}, 0));
    EXPECT_FALSE(box->contains({0.5, 2.1, 0.2}, 0));
    EXPECT_TRUE(box->contains({0.5, 2.1, 0.2}, 0.15));    // margins in the case's lengths, whatever the scale
    EXPECT_FALSE(box->contains({0.5, 2.1, 0.2}, 0.05));
    EXPECT_FALSE(box->contains({0.5, 1.9, 0.2}, -0.15));
    expectNormalsOnSurfaceAndTheWayAsked(*box, 0.1, "transformed box");
    const double area = 2 * (2 * 1 + 1 * 0.4 + 0.4 * 2) / (0.02 * 0.02);
    EXPECT_NEAR(box->surface(0.02, Normals::inward, {}).size(), area, 0.01 * area);   // spacing in the case's lengths
    // grown in the case's lengths: 0.1 out on every side.
    const Bounds g = box->grown(0.1)->bounds();
    for (int d = 0; d < 3; ++d) {
        EXPECT_NEAR(g.lo[d], lo[d] - 0.1, 1e-12) << d;
        EXPECT_NEAR(g.hi[d], hi[d] + 0.1, 1e-12) << d;
    }
    // A 2D circle moved; a cylinder turned in the plane keeps its faces.
    const auto circle = shape("type sphere; centre (0 0); radius 0.1; transform { translate (0.5 0.25); }", 2);
    EXPECT_NEAR(circle->bounds().lo[0], 0.4, 1e-12);
    EXPECT_NEAR(circle->bounds().hi[1], 0.35, 1e-12);
    EXPECT_TRUE(circle->contains({0.5, 0.34, 0}, 0));
    EXPECT_FALSE(circle->contains({0.58, 0.33, 0}, 0));
    const auto turned = shape("type cylinder; point1 (0 0); point2 (1 0); radius 0.1; transform { rotate ((0 0 1) 90); }", 2);
    EXPECT_NEAR(turned->bounds().hi[1], 1, 1e-12);
    EXPECT_NEAR(turned->bounds().lo[0], -0.1, 1e-12);
    EXPECT_EQ(turned->faces(), (std::vector<std::string>{"side", "end1", "end2"}));
}

TEST(Shapes, GrownSurfaceLiesTheDistanceOut) {
    // The analytic shapes: every particle of the grown (or shrunk) surface at the distance from the original
    // (contains with a margin is the original grown by the margin).
    const double tol = 1e-9;
    for (const auto& [text, dim] : std::vector<std::pair<std::string, int>>{
             {"type sphere; centre (0.1 0.2 0.3); radius 0.3;", 3},
             {"type sphere; centre (0.1 0.2); radius 0.3;", 2},
             {"type cylinder; point1 (0 0 0); point2 (0.3 0.2 0.4); radius 0.25;", 3},
             {"type cylinder; point1 (0.2 0.3); point2 (0.5 0.7); radius 0.3;", 2},
             {"type box; min (0 0 0); max (1 0.5 0.2); transform { rotate ((1 1 0) 30); scale 1.5; }", 3}})
        for (double distance : {0.05, -0.1}) {
            const auto original = shape(text, dim);
            const auto g = original->grown(distance);
            ASSERT_TRUE(g) << text;
            for (const BoundaryParticle& q : g->surface(0.05, Normals::outward, {}))
                ASSERT_TRUE(original->contains(q.x, distance + tol) && !original->contains(q.x, distance - tol))
                    << text << " grown by " << distance;
        }
    EXPECT_FALSE(shape("type sphere; centre (0 0 0); radius 0.3;", 3)->grown(-0.3));
    EXPECT_FALSE(shape("type cylinder; point1 (0 0 0); point2 (0 0 1); radius 0.2;", 3)->grown(-0.2));

    // The STL: a particle of the inner surface (the original when growing, the shrunk one when shrinking)
    // moved |distance| out along its normal lies on the outer one; exactly for the cube (its edges and corners
    // kept square), within 0.5 % of the distance on the icosphere (measured: 0.2 %).
    StlCase c;
    for (const auto& [name, triangles, within] :
         std::vector<std::tuple<std::string, std::vector<Triangle>, double>>{
             {"cube.stl", cube(0.1, 0.4), 1e-9}, {"ball.stl", icosphere({0.5, 0.5, 0.5}, 0.3, 3), 0.005}}) {
        const auto original = c.read(name, asciiStl(triangles));
        for (double distance : {0.05, -0.05}) {
            const auto g = original->grown(distance);
            ASSERT_TRUE(g) << name;
            const Shape& inner = distance > 0 ? *original : *g;
            const Shape& outer = distance > 0 ? *g : *original;
            const double slack = std::max(within * std::abs(distance), 1e-7);
            int off = 0;
            for (const BoundaryParticle& q : inner.surface(0.03, Normals::outward, {})) {
                Point moved = q.x;
                for (int d = 0; d < 3; ++d) moved[d] += std::abs(distance) * q.normal[d];
                off += !outer.contains(moved, slack) || outer.contains(moved, -slack);
            }
            EXPECT_EQ(off, 0) << name << " grown by " << distance;
        }
    }
    EXPECT_FALSE(c.read("cube.stl", asciiStl(cube(0.1, 0.4)))->grown(-0.25));
}

TEST(Shapes, BadShapeInputNamesFileLineAndKeyword) {
    auto expectAt = [](const std::string& message, const std::string& path, int line, const std::string& part) {
        EXPECT_EQ(message.rfind(path + ":" + std::to_string(line) + ": ", 0), 0u) << message;
        EXPECT_TRUE(mentions(message, part)) << message;
    };
    expectAt(errorOf([] { shape("type sphere;\ncentre (0 0);\nradius 0;\n", 2); }), file, 3, "'radius'");
    expectAt(errorOf([] { shape("type cylinder;\npoint1 (0 0 0);\npoint2 (0 0 -1);\nradius -1;\n", 3); }), file, 4, "'radius'");
    expectAt(errorOf([] { shape("type cylinder;\npoint1 (1 2 3);\npoint2 (1 2 3);\nradius 1;\n", 3); }), file, 3, "coincide");
    expectAt(errorOf([] { shape("type sphere; centre (0 0); radius 1;\ntransform\n{\n    rotate ((1 0 0) 30);\n}\n", 2); }),
             file, 4, "along z");
    expectAt(errorOf([] { shape("type sphere; centre (0 0); radius 1;\ntransform { rotate (30); }\n", 2); }), file, 2,
             "((ax ay az) angle)");
    expectAt(errorOf([] { shape("type sphere; centre (0 0); radius 1;\ntransform { shift (1 0); }\n", 2); }), file, 2,
             "shift");

    // A shape outside the domain, or one too small for a lattice point: the block's `type` named.
    const std::string outside = errorOf([] { fluidCount(3, "type sphere; centre (1.9 0 0); radius 0.3;", 0.05); });
    EXPECT_TRUE(mentions(outside, "sphMakeCaseDict:") && mentions(outside, "keyword 'type'") &&
                mentions(outside, "outside the domain"))
        << outside;
    const std::string empty = errorOf([] { fluidCount(3, "type sphere; centre (0.51 0.52 0.53); radius 0.001;", 0.05); });
    EXPECT_TRUE(mentions(empty, "sphMakeCaseDict:") && mentions(empty, "no fluid particles")) << empty;

    StlCase c;
    const std::string path = c.dictPath();
    expectAt(errorOf([&] { Shape::New(Dictionary::parse("type stl;\nfile missing.stl;\n", path), 3); }), path, 2,
             "constant/geometry/missing.stl");
    std::vector<Triangle> holed = cube(0, 1);
    holed.pop_back();
    const std::string open = errorOf([&] { c.read("holed.stl", binaryStl(holed)); });
    expectAt(open, path, 2, "not closed: 3 open edge(s)");
    EXPECT_TRUE(mentions(open, "holed.stl")) << open;
    std::vector<Triangle> inverted = cube(0, 1);
    for (Triangle& t : inverted) std::swap(t[1], t[2]);
    expectAt(errorOf([&] { c.read("inverted.stl", asciiStl(inverted)); }), path, 2, "inverted surface");
    std::vector<Triangle> mixed = cube(0, 1);
    std::swap(mixed[0][1], mixed[0][2]);
    expectAt(errorOf([&] { c.read("mixed.stl", asciiStl(mixed)); }), path, 2, "oriented against their neighbours");
    writeFile(c.dir.path + "/constant/geometry/cube.stl", asciiStl(cube(0, 1)));
    expectAt(errorOf([&] { Shape::New(Dictionary::parse("type stl;\nfile cube.stl;\n", path), 2); }), path, 1,
             "3D");
}

TEST(Shapes, ShippedCylinderStlIsAClosedSolid) {
    // tutorials/damBreakCylinder3D/constant/geometry/cylinder.stl (etc/geometry/makeCylinderStl.py's defaults): r 0.05, height 0.3, 48 segments.
    StlCase c;
    const auto stl = c.read("cylinder.stl", readFile(sourceDir() + "/tutorials/damBreakCylinder3D/constant/geometry/cylinder.stl"));
    const double polygon = 0.5 * 48 * 0.05 * 0.05 * std::sin(2 * pi / 48), perimeter = 2 * 48 * 0.05 * std::sin(pi / 48);
    const double area = (2 * polygon + perimeter * 0.3) / (0.005 * 0.005);
    EXPECT_NEAR(stl->surface(0.005, Normals::outward, {}).size(), area, 0.01 * area);
    EXPECT_NEAR(stl->bounds().hi[2], 0.3, 1e-7);
    EXPECT_TRUE(stl->contains({0, 0, 0.15}, 0));
    EXPECT_FALSE(stl->contains({0.051, 0, 0.15}, 0));
}
