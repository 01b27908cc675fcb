// The axis-aligned box: `type box; min (...); max (...);`, faces xMin xMax yMin yMax (zMin zMax in 3D).
#include <algorithm>
#include <cmath>
#include <map>
#include "setup/Shape.H"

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

    // Each closed face on the lattice lo + (hi - lo) i / n, n the nearest whole number of spacings;
    // one particle per lattice point, so edges and corners shared by faces get the normalised sum of
    // the faces' normals.
    std::vector<BoundaryParticle> surface(double db, Normals normals,
                                          const std::vector<std::string>& open) const override {
        const double sign = normals == Normals::inward ? 1.0 : -1.0;
        int n[3] = {0, 0, 0};
        for (int d = 0; d < dim_; ++d)
            n[d] = std::max(1, static_cast<int>(std::lround((box_.hi[d] - box_.lo[d]) / db)));
        std::map<std::array<int, 3>, Point> points;  // lattice point -> summed normal
        for (int face = 0; face < 2 * dim_; ++face) {
            if (std::find(open.begin(), open.end(), faceNames[face]) != open.end()) continue;
            const int axis = face / 2, side = face % 2;
            const int a = (axis + 1) % dim_, b = dim_ == 3 ? (axis + 2) % 3 : a;
            for (int i = 0; i <= n[a]; ++i)
                for (int j = 0; j <= (dim_ == 3 ? n[b] : 0); ++j) {
                    std::array<int, 3> idx{0, 0, 0};
                    idx[axis] = side ? n[axis] : 0;
                    idx[a] = i;
                    if (dim_ == 3) idx[b] = j;
                    points.try_emplace(idx, Point{0, 0, 0}).first->second[axis] += sign * (side ? -1.0 : 1.0);
                }
        }
        std::vector<BoundaryParticle> out;
        out.reserve(points.size());
        for (const auto& [idx, normal] : points) {
            double len = 0;
            for (int d = 0; d < dim_; ++d) len += normal[d] * normal[d];
            len = std::sqrt(len);
            BoundaryParticle p{{0, 0, 0}, {0, 0, 0}};
            for (int d = 0; d < dim_; ++d) {
                p.x[d] = box_.lo[d] + (box_.hi[d] - box_.lo[d]) * idx[d] / n[d];
                p.normal[d] = normal[d] / len;
            }
            out.push_back(p);
        }
        return out;
    }

private:
    Bounds box_;
};

std::unique_ptr<Shape> makeBox(const Dictionary& dict, int dim) { return std::make_unique<Box>(dict, dim); }

const ShapeTable::Add addBox("box", makeBox, {"min", "max"});

} // namespace

} // namespace sph
