// sphMakeCase's shapes: the box through the selection table, its fill against its volume, its surface
// against its area, the normals' direction, open faces, contains() with a margin, and bad input named
// by file and line. Expected values are the geometry's, computed here, not the shape's own.
#include <gtest/gtest.h>
#include <cmath>
#include <string>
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

// The fluid particles sphMakeCase makes of one fluid block in an empty domain (no walls, no bodies).
std::size_t fluidCount(int dim, const std::string& block, double dp) {
    TempDir dir("shapes");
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
              (std::vector<std::string>{"type", "min", "max"}));
    EXPECT_EQ(shape("type box; min (0 0); max (1 1);", 2)->faces(),
              (std::vector<std::string>{"xMin", "xMax", "yMin", "yMax"}));
}

TEST(Shapes, BadInputNamesFileLineAndChoices) {
    const std::string unknown = errorOf([] { shape("min (0 0);\nmax (1 1);\ntype cylinder;\n", 2); });
    EXPECT_EQ(unknown.rfind(std::string(file) + ":3: ", 0), 0u) << unknown;
    EXPECT_TRUE(mentions(unknown, "cylinder") && mentions(unknown, "box")) << unknown;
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
