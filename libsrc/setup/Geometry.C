#include "setup/Geometry.H"
#include <algorithm>
#include <map>

namespace sph {

void perpendicularFrame(const Point& a, Point& u, Point& v) {
    // Cross a with the axis it is least aligned with.
    int least = 0;
    for (int d = 1; d < 3; ++d)
        if (std::abs(a[d]) < std::abs(a[least])) least = d;
    Point e{0, 0, 0};
    e[least] = 1;
    u = unit(cross(a, e));
    v = cross(a, u);
}

std::vector<BoundaryParticle> boxSurface(const Bounds& box, int dim, double db, Normals normals,
                                         const std::array<bool, 6>& closed) {
    const double sign = -normalSign(normals);   // the lower face's outward normal is -1 along its axis
    int n[3] = {0, 0, 0};
    for (int d = 0; d < dim; ++d)
        n[d] = std::max(1, static_cast<int>(std::lround((box.hi[d] - box.lo[d]) / db)));
    std::map<std::array<int, 3>, Point> points;  // lattice point -> summed normal
    for (int face = 0; face < 2 * dim; ++face) {
        if (!closed[face]) continue;
        const int axis = face / 2, side = face % 2;
        const int a = (axis + 1) % dim, b = dim == 3 ? (axis + 2) % 3 : a;
        for (int i = 0; i <= n[a]; ++i)
            for (int j = 0; j <= (dim == 3 ? n[b] : 0); ++j) {
                std::array<int, 3> idx{0, 0, 0};
                idx[axis] = side ? n[axis] : 0;
                idx[a] = i;
                if (dim == 3) idx[b] = j;
                points.try_emplace(idx, Point{0, 0, 0}).first->second[axis] += sign * (side ? -1.0 : 1.0);
            }
    }
    std::vector<BoundaryParticle> out;
    out.reserve(points.size());
    for (const auto& [idx, normal] : points) {
        BoundaryParticle p{{0, 0, 0}, unit(normal)};
        for (int d = 0; d < dim; ++d) p.x[d] = box.lo[d] + (box.hi[d] - box.lo[d]) * idx[d] / n[d];
        out.push_back(p);
    }
    return out;
}

} // namespace sph
