// A shape's optional `transform { scale s; rotate ((ax ay az) angle); translate (...); }`: the shape as
// written, scaled by s about the origin, then rotated by angle degrees (right-handed) about the axis
// through the origin, then translated, whatever the order the keywords are written in. In 2D the axis must
// be along z. A decorator over any shape: points are mapped back into the shape's own frame and distances
// divided by the scale.
#include <cmath>
#include <string>
#include "caseio/CaseSettings.H"
#include "setup/Geometry.H"

namespace sph {

namespace {

struct Motion {
    double scale = 1;
    double rotation[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    Point shift{0, 0, 0};

    Point apply(const Point& x) const { return shift + scale * rotate(x); }
    Point rotate(const Point& x) const {
        Point y{0, 0, 0};
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) y[i] += rotation[i][j] * x[j];
        return y;
    }
    Point inverse(const Point& x) const {
        const Point rel = (1.0 / scale) * (x - shift);
        Point y{0, 0, 0};
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) y[i] += rotation[j][i] * rel[j];
        return y;
    }
};

double number(const Token& t, const Dictionary& dict) {
    if (t.kind != Token::Number) dict.fail("rotate", "expected ((ax ay az) angle), e.g. ((0 0 1) 30)");
    return std::stod(t.text);
}

// Rodrigues' rotation matrix from `rotate ((ax ay az) angle)`, angle in degrees.
void readRotation(const Dictionary& dict, int dim, double R[3][3]) {
    const std::vector<Token>& value = dict.tokens("rotate");
    const char* const expected = "expected ((ax ay az) angle), e.g. ((0 0 1) 30)";
    if (value.size() != 1 || value[0].kind != Token::List || value[0].items.size() != 2 ||
        value[0].items[0].kind != Token::List || value[0].items[0].items.size() != 3)
        dict.fail("rotate", expected);
    Point axis{0, 0, 0};
    for (int d = 0; d < 3; ++d) axis[d] = number(value[0].items[0].items[d], dict);
    const double angle = number(value[0].items[1], dict) * pi / 180;
    if (!(norm(axis) > 0)) dict.fail("rotate", "the axis has no direction");
    axis = unit(axis);
    if (dim == 2 && (axis[0] != 0 || axis[1] != 0)) dict.fail("rotate", "in 2D the axis must be along z, (0 0 1)");
    const double c = std::cos(angle), s = std::sin(angle);
    const double K[3][3] = {{0, -axis[2], axis[1]}, {axis[2], 0, -axis[0]}, {-axis[1], axis[0], 0}};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) R[i][j] = c * (i == j) + s * K[i][j] + (1 - c) * axis[i] * axis[j];
}

class Transformed : public Shape {
public:
    Transformed(std::unique_ptr<Shape> inner, const Motion& motion)
        : Shape(inner->dimension()), inner_(std::move(inner)), motion_(motion) {}

    // The box around the inner bounds' corners carried along (the exact bounds where the rotation keeps
    // the axes; a rotated shape's can be larger than its own).
    Bounds bounds() const override {
        const Bounds in = inner_->bounds();
        Bounds b;
        for (int d = 0; d < dim_; ++d) {
            b.lo[d] = 1e300;
            b.hi[d] = -1e300;
        }
        for (int corner = 0; corner < (1 << dim_); ++corner) {
            Point c{0, 0, 0};
            for (int d = 0; d < dim_; ++d) c[d] = (corner >> d) & 1 ? in.hi[d] : in.lo[d];
            const Point x = motion_.apply(c);
            for (int d = 0; d < dim_; ++d) {
                b.lo[d] = std::min(b.lo[d], x[d]);
                b.hi[d] = std::max(b.hi[d], x[d]);
            }
        }
        return b;
    }
    bool contains(const Point& x, double margin) const override {
        return inner_->contains(motion_.inverse(x), margin / motion_.scale);
    }
    std::vector<BoundaryParticle> surface(double db, Normals normals,
                                          const std::vector<std::string>& open) const override {
        std::vector<BoundaryParticle> out = inner_->surface(db / motion_.scale, normals, open);
        for (BoundaryParticle& q : out) {
            q.x = motion_.apply(q.x);
            q.normal = motion_.rotate(q.normal);
        }
        return out;
    }
    std::vector<std::string> faces() const override { return inner_->faces(); }
    std::unique_ptr<Shape> grown(double distance) const override {
        std::unique_ptr<Shape> in = inner_->grown(distance / motion_.scale);
        return in ? std::make_unique<Transformed>(std::move(in), motion_) : nullptr;
    }

private:
    std::unique_ptr<Shape> inner_;
    Motion motion_;
};

} // namespace

std::unique_ptr<Shape> transformed(std::unique_ptr<Shape> shape, const Dictionary& dict) {
    dict.checkKeys({"translate", "rotate", "scale"});
    const int dim = shape->dimension();
    Motion m;
    if (dict.found("scale")) m.scale = dict.positiveScalar("scale");
    if (dict.found("rotate")) readRotation(dict, dim, m.rotation);
    if (dict.found("translate")) readPoint(dict, "translate", dim, m.shift.data());
    return std::make_unique<Transformed>(std::move(shape), m);
}

} // namespace sph
