// The sphere: `type sphere; centre (...); radius r;`, no named faces; in 2D the circle.
#include "caseio/CaseSettings.H"
#include "setup/Geometry.H"

namespace sph {

namespace {

class Sphere : public Shape {
public:
    Sphere(const Dictionary& dict, int dim) : Shape(dim) {
        readPoint(dict, "centre", dim, c_.data());
        r_ = dict.positiveScalar("radius");
    }
    Sphere(const Point& c, double r, int dim) : Shape(dim), c_(c), r_(r) {}

    Bounds bounds() const override {
        Bounds b;
        for (int d = 0; d < dim_; ++d) {
            b.lo[d] = c_[d] - r_;
            b.hi[d] = c_[d] + r_;
        }
        return b;
    }
    bool contains(const Point& x, double margin) const override { return norm(x - c_) <= r_ + margin; }
    std::unique_ptr<Shape> grown(double distance) const override {
        return r_ + distance > 0 ? std::make_unique<Sphere>(c_, r_ + distance, dim_) : nullptr;
    }

    // 2D: equally spaced points around the circle. 3D: rings at the polar angles (i + 1/2) pi / m, m the
    // nearest whole number of spacings along a meridian, each with its whole number of spacings around.
    std::vector<BoundaryParticle> surface(double db, Normals normals, const std::vector<std::string>&) const override {
        const double sign = normalSign(normals);
        std::vector<BoundaryParticle> out;
        auto add = [&](const Point& radial) { out.push_back({c_ + r_ * radial, sign * radial}); };
        if (dim_ == 2) {
            const int n = pointsAround(r_, db, 3);
            for (int i = 0; i < n; ++i) add({std::cos(2 * pi * i / n), std::sin(2 * pi * i / n), 0});
            return out;
        }
        const int rings = std::max(1, static_cast<int>(std::lround(pi * r_ / db)));
        for (int i = 0; i < rings; ++i) {
            const double theta = pi * (i + 0.5) / rings;
            const int n = pointsAround(r_ * std::sin(theta), db, 1);
            for (int k = 0; k < n; ++k) {
                const double phi = 2 * pi * (k + 0.5 * (i % 2)) / n;   // alternate rings staggered
                add({std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)});
            }
        }
        return out;
    }

private:
    Point c_{0, 0, 0};
    double r_ = 0;
};

std::unique_ptr<Shape> makeSphere(const Dictionary& dict, int dim) { return std::make_unique<Sphere>(dict, dim); }

const ShapeTable::Add addSphere("sphere", makeSphere, {"centre", "radius"});

} // namespace

} // namespace sph
