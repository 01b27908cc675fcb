// The axis-aligned box: `type box; min (...); max (...);`, faces xMin xMax yMin yMax (zMin zMax in 3D).
#include <algorithm>
#include "setup/Geometry.H"

namespace sph {

namespace {

const char* const faceNames[6] = {"xMin", "xMax", "yMin", "yMax", "zMin", "zMax"};

class Box : public Shape {
public:
    Box(const Dictionary& dict, int dim) : Shape(dim), box_(readBounds(dict, dim)) {}
    Box(const Bounds& box, int dim) : Shape(dim), box_(box) {}

    Bounds bounds() const override { return box_; }
    bool contains(const Point& x, double margin) const override { return box_.contains(x, dim_, margin); }
    std::unique_ptr<Shape> grown(double distance) const override {
        Bounds b = box_;
        for (int d = 0; d < dim_; ++d) {
            b.lo[d] -= distance;
            b.hi[d] += distance;
            if (!(b.hi[d] > b.lo[d])) return nullptr;
        }
        return std::make_unique<Box>(b, dim_);
    }
    std::vector<std::string> faces() const override {
        return std::vector<std::string>(faceNames, faceNames + 2 * dim_);
    }

    std::vector<BoundaryParticle> surface(double db, Normals normals,
                                          const std::vector<std::string>& open) const override {
        std::array<bool, 6> closed{};
        for (int face = 0; face < 6; ++face)
            closed[face] = std::find(open.begin(), open.end(), faceNames[face]) == open.end();
        return boxSurface(box_, dim_, db, normals, closed);
    }

private:
    Bounds box_;
};

std::unique_ptr<Shape> makeBox(const Dictionary& dict, int dim) { return std::make_unique<Box>(dict, dim); }

const ShapeTable::Add addBox("box", makeBox, {"min", "max"});

} // namespace

} // namespace sph
