// The cylinder: `type cylinder; point1 (...); point2 (...); radius r;`, the axis from point1 to point2,
// faces side, end1 (at point1) and end2 (at point2). In 2D, as every shape, it is its section by the
// plane of the case: the rectangle of width 2r along point1-point2 (the circle is `sphere` in 2D).
#include <algorithm>
#include "caseio/CaseSettings.H"
#include "setup/Geometry.H"

namespace sph {

namespace {

const std::vector<std::string> faceNames{"side", "end1", "end2"};

class Cylinder : public Shape {
public:
    Cylinder(const Dictionary& dict, int dim) : Shape(dim) {
        readPoint(dict, "point1", dim, p1_.data());
        readPoint(dict, "point2", dim, p2_.data());
        r_ = dict.positiveScalar("radius");
        if (!(norm(p2_ - p1_) > 0)) dict.fail("point2", "point1 and point2 coincide: the axis has no direction");
        frame();
    }
    Cylinder(const Point& p1, const Point& p2, double r, int dim) : Shape(dim), p1_(p1), p2_(p2), r_(r) { frame(); }

    // The axis's extent widened by r across it: the exact bounds of the ends' discs.
    Bounds bounds() const override {
        Bounds b;
        for (int d = 0; d < dim_; ++d) {
            const double across = r_ * std::sqrt(std::max(0.0, 1 - axis_[d] * axis_[d]));
            b.lo[d] = std::min(p1_[d], p2_[d]) - across;
            b.hi[d] = std::max(p1_[d], p2_[d]) + across;
        }
        return b;
    }
    // Grown by margin along the axis and across it (the edges square, as a box's corners).
    bool contains(const Point& x, double margin) const override {
        const Point rel = x - p1_;
        const double t = dot(rel, axis_);
        return t >= -margin && t <= length_ + margin && norm(rel - t * axis_) <= r_ + margin;
    }
    std::unique_ptr<Shape> grown(double distance) const override {
        if (!(r_ + distance > 0 && length_ + 2 * distance > 0)) return nullptr;
        return std::make_unique<Cylinder>(p1_ - distance * axis_, p2_ + distance * axis_, r_ + distance, dim_);
    }
    std::vector<std::string> faces() const override { return faceNames; }

    std::vector<BoundaryParticle> surface(double db, Normals normals,
                                          const std::vector<std::string>& open) const override {
        bool closed[3];
        for (int f = 0; f < 3; ++f) closed[f] = std::find(open.begin(), open.end(), faceNames[f]) == open.end();
        return dim_ == 2 ? rectangle(db, normals, closed) : tube(db, normals, closed);
    }

private:
    void frame() {
        length_ = norm(p2_ - p1_);
        axis_ = (1.0 / length_) * (p2_ - p1_);
        if (dim_ == 2) u_ = {-axis_[1], axis_[0], 0};
        else perpendicularFrame(axis_, u_, v_);
    }

    // 2D: the box lattice of the rectangle [0, length] x [-r, r] in the (axis, u) frame.
    std::vector<BoundaryParticle> rectangle(double db, Normals normals, const bool closed[3]) const {
        Bounds local;
        local.lo = {0, -r_, 0};
        local.hi = {length_, r_, 0};
        std::vector<BoundaryParticle> out =
            boxSurface(local, 2, db, normals, {closed[1], closed[2], closed[0], closed[0]});
        for (BoundaryParticle& q : out) {
            q.x = p1_ + q.x[0] * axis_ + q.x[1] * u_;
            q.normal = q.normal[0] * axis_ + q.normal[1] * u_;
        }
        return out;
    }

    // 3D: rings of the side at whole spacings along the axis (the rims included where the side or that
    // end is closed, with the normalised sum of the closed faces' normals), and each closed end as rings
    // at whole spacings of the radius around its centre point.
    std::vector<BoundaryParticle> tube(double db, Normals normals, const bool closed[3]) const {
        const double sign = normalSign(normals);
        const int rings = std::max(1, static_cast<int>(std::lround(length_ / db)));
        const int around = pointsAround(r_, db, 3);
        std::vector<BoundaryParticle> out;
        auto ring = [&](double t, double rho, int n, double radial, double along) {
            for (int i = 0; i < n; ++i) {
                const double phi = 2 * pi * i / n;
                const Point across = std::cos(phi) * u_ + std::sin(phi) * v_;
                out.push_back({p1_ + t * axis_ + rho * across, sign * unit(radial * across + along * axis_)});
            }
        };
        for (int j = 0; j <= rings; ++j) {
            const bool rim = j == 0 || j == rings;
            const int end = j == 0 ? 1 : 2;
            if (!closed[0] && !(rim && closed[end])) continue;
            const double along = rim && closed[end] ? (j == 0 ? -1.0 : 1.0) : 0.0;
            ring(length_ * j / rings, r_, around, closed[0] ? 1.0 : 0.0, along);
        }
        const int discRings = std::max(1, static_cast<int>(std::lround(r_ / db)));
        for (int end = 1; end <= 2; ++end) {
            if (!closed[end]) continue;
            const double t = end == 1 ? 0.0 : length_, along = end == 1 ? -1.0 : 1.0;
            ring(t, 0, 1, 0, along);
            for (int k = 1; k < discRings; ++k) {
                const double rho = r_ * k / discRings;
                ring(t, rho, pointsAround(rho, db, 1), 0, along);
            }
        }
        return out;
    }

    Point p1_{0, 0, 0}, p2_{0, 0, 0}, axis_{0, 0, 0}, u_{0, 0, 0}, v_{0, 0, 0};
    double r_ = 0, length_ = 0;
};

std::unique_ptr<Shape> makeCylinder(const Dictionary& dict, int dim) { return std::make_unique<Cylinder>(dict, dim); }

const ShapeTable::Add addCylinder("cylinder", makeCylinder, {"point1", "point2", "radius"});

} // namespace

} // namespace sph
