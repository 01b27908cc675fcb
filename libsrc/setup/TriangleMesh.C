#include "setup/TriangleMesh.H"
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <sstream>
#include "setup/Geometry.H"
#include "setup/SampleElimination.H"

namespace sph {

namespace {

std::string text(const Point& p) {
    std::ostringstream s;
    s << "(" << p[0] << " " << p[1] << " " << p[2] << ")";
    return s.str();
}

// The sign of the y-z orientation of p against the edge from vertex a to vertex b (positive on its left),
// evaluated with the edge in the order of the vertex indices so that the two triangles sharing it get
// exactly opposite values; a zero is resolved as for p moved by (eps, eps^2) in (y, z).
int side(const std::vector<Point>& v, int a, int b, const Point& p, double& value) {
    const bool swap = a > b;
    const Point& pa = v[swap ? b : a];
    const Point& pb = v[swap ? a : b];
    const double dy = pb[1] - pa[1], dz = pb[2] - pa[2];
    value = dy * (p[2] - pa[2]) - dz * (p[1] - pa[1]);
    int s = value > 0 ? 1 : value < 0 ? -1 : (dz != 0 ? (dz < 0 ? 1 : -1) : (dy > 0 ? 1 : -1));
    if (swap) {
        s = -s;
        value = -value;
    }
    return s;
}

// The point of triangle abc nearest to p (Ericson, Real-Time Collision Detection, 5.1.5).
Point nearestOnTriangle(const Point& p, const Point& a, const Point& b, const Point& c) {
    const Point ab = b - a, ac = c - a, ap = p - a;
    const double d1 = dot(ab, ap), d2 = dot(ac, ap);
    if (d1 <= 0 && d2 <= 0) return a;
    const Point bp = p - b;
    const double d3 = dot(ab, bp), d4 = dot(ac, bp);
    if (d3 >= 0 && d4 <= d3) return b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
    const Point cp = p - c;
    const double d5 = dot(ab, cp), d6 = dot(ac, cp);
    if (d6 >= 0 && d5 <= d6) return c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
    const double denom = 1 / (va + vb + vc);
    return a + (vb * denom) * ab + (vc * denom) * ac;
}

} // namespace

TriangleMesh::TriangleMesh(std::vector<Point> vertices, const std::vector<std::array<int, 3>>& triangles)
    : v_(std::move(vertices)) {
    for (const auto& t : triangles)
        if (t[0] != t[1] && t[1] != t[2] && t[2] != t[0]) t_.push_back(t);
    for (int d = 0; d < 3; ++d) {
        bounds_.lo[d] = 1e300;
        bounds_.hi[d] = -1e300;
    }
    for (const auto& t : t_)
        for (int i : t)
            for (int d = 0; d < 3; ++d) {
                bounds_.lo[d] = std::min(bounds_.lo[d], v_[i][d]);
                bounds_.hi[d] = std::max(bounds_.hi[d], v_[i][d]);
            }
    buildGrid();
}

std::string TriangleMesh::defect() const {
    if (t_.empty()) return "no triangles";
    std::map<std::pair<int, int>, int> directed;
    for (const auto& t : t_)
        for (int e = 0; e < 3; ++e) ++directed[{t[e], t[(e + 1) % 3]}];
    int open = 0, crowded = 0, flipped = 0;
    std::string example[3];
    for (const auto& [edge, count] : directed) {
        const auto back = directed.find({edge.second, edge.first});
        const int uses = count + (back == directed.end() ? 0 : back->second);
        const std::string where = text(v_[edge.first]) + "-" + text(v_[edge.second]);
        int* tally = uses == 1 ? &open : uses > 2 ? &crowded : count > 1 ? &flipped : nullptr;
        if (!tally) continue;
        if (*tally == 0) example[tally == &open ? 0 : tally == &crowded ? 1 : 2] = where;
        ++*tally;
    }
    if (open) return "not closed: " + std::to_string(open) + " open edge(s), e.g. " + example[0];
    if (crowded)
        return "not a solid's surface: " + std::to_string(crowded) +
               " edge(s) shared by more than two triangles, e.g. " + example[1];
    if (flipped)
        return "triangles oriented against their neighbours at " + std::to_string(flipped) + " edge(s), e.g. " +
               example[2];
    const double vol = volume();
    if (!(vol > 0))
        return "inverted surface: the signed volume is " + std::to_string(vol) +
               " (the triangles' normals point into the solid; list their vertices the other way round)";
    return "";
}

double TriangleMesh::volume() const {
    double sum = 0;
    for (const auto& t : t_) sum += dot(v_[t[0]], cross(v_[t[1]], v_[t[2]]));
    return sum / 6;
}

double TriangleMesh::area() const {
    double sum = 0;
    for (const auto& t : t_) sum += 0.5 * norm(cross(v_[t[1]] - v_[t[0]], v_[t[2]] - v_[t[0]]));
    return sum;
}

Point TriangleMesh::normal(int t) const {
    const auto& f = t_[t];
    return unit(cross(v_[f[1]] - v_[f[0]], v_[f[2]] - v_[f[0]]));
}

int TriangleMesh::cellOf(double x, int axis) const {
    const double size = axis == 1 ? cellY_ : cellZ_;
    const int c = static_cast<int>(std::floor((x - bounds_.lo[axis]) / size));
    return std::clamp(c, 0, cells_ - 1);
}

void TriangleMesh::buildGrid() {
    cells_ = std::clamp(static_cast<int>(std::ceil(std::sqrt(double(t_.size())))), 1, 1024);
    cellY_ = std::max((bounds_.hi[1] - bounds_.lo[1]) / cells_, 1e-300);
    cellZ_ = std::max((bounds_.hi[2] - bounds_.lo[2]) / cells_, 1e-300);
    std::vector<int> count(cells_ * cells_ + 1, 0);
    triangleCells_.clear();
    for (const auto& t : t_) {
        double lo[3], hi[3];
        for (int d = 1; d < 3; ++d) {
            lo[d] = std::min({v_[t[0]][d], v_[t[1]][d], v_[t[2]][d]});
            hi[d] = std::max({v_[t[0]][d], v_[t[1]][d], v_[t[2]][d]});
        }
        const std::array<int, 4> c{cellOf(lo[1], 1), cellOf(hi[1], 1), cellOf(lo[2], 2), cellOf(hi[2], 2)};
        triangleCells_.push_back(c);
        for (int j = c[0]; j <= c[1]; ++j)
            for (int k = c[2]; k <= c[3]; ++k) ++count[j * cells_ + k + 1];
    }
    for (std::size_t i = 1; i < count.size(); ++i) count[i] += count[i - 1];
    cellStart_ = count;
    cellTriangles_.assign(count.back(), 0);
    for (int t = 0; t < static_cast<int>(t_.size()); ++t) {
        const auto& c = triangleCells_[t];
        for (int j = c[0]; j <= c[1]; ++j)
            for (int k = c[2]; k <= c[3]; ++k) cellTriangles_[count[j * cells_ + k]++] = t;
    }
}

bool TriangleMesh::crossesRay(int t, const Point& x, int& orientation) const {
    const auto& f = t_[t];
    double w[3];
    const int s0 = side(v_, f[1], f[2], x, w[0]), s1 = side(v_, f[2], f[0], x, w[1]),
              s2 = side(v_, f[0], f[1], x, w[2]);
    if (s0 != s1 || s1 != s2) return false;
    const double sum = w[0] + w[1] + w[2];
    if (sum == 0) return false;
    const double hit = (w[0] * v_[f[0]][0] + w[1] * v_[f[1]][0] + w[2] * v_[f[2]][0]) / sum;
    orientation = s0;
    return hit > x[0];
}

bool TriangleMesh::inside(const Point& x) const {
    if (!bounds_.contains(x, 3, 0)) return false;
    const int j = cellOf(x[1], 1), k = cellOf(x[2], 2);
    int winding = 0;
    for (int i = cellStart_[j * cells_ + k]; i < cellStart_[j * cells_ + k + 1]; ++i) {
        int orientation = 0;
        if (crossesRay(cellTriangles_[i], x, orientation)) winding += orientation;
    }
    return winding != 0;
}

double TriangleMesh::distance(const Point& x, double within) const {
    double best = std::numeric_limits<double>::infinity();
    if (!bounds_.contains(x, 3, within)) return best;
    const int j0 = cellOf(x[1] - within, 1), j1 = cellOf(x[1] + within, 1);
    const int k0 = cellOf(x[2] - within, 2), k1 = cellOf(x[2] + within, 2);
    for (int j = j0; j <= j1; ++j)
        for (int k = k0; k <= k1; ++k)
            for (int i = cellStart_[j * cells_ + k]; i < cellStart_[j * cells_ + k + 1]; ++i) {
                const int t = cellTriangles_[i];
                const auto& c = triangleCells_[t];
                if (std::max(j0, c[0]) != j || std::max(k0, c[2]) != k) continue;   // met in an earlier cell
                const auto& f = t_[t];
                best = std::min(best, norm(x - nearestOnTriangle(x, v_[f[0]], v_[f[1]], v_[f[2]])));
            }
    return best;
}

std::vector<BoundaryParticle> TriangleMesh::sample(double db, Normals normals) const {
    // Candidates: 5 per db^2 of each triangle at uniformly random places (a fixed seed: the same particles each
    // run), the fractions carried from triangle to triangle; then the evenly spread area / db^2 of them.
    const double sign = normalSign(normals), total = area();
    std::mt19937_64 random(19);
    auto uniform = [&] { return (random() >> 11) * 0x1.0p-53; };
    std::vector<BoundaryParticle> candidates;
    double owed = 0;   // candidates due and not yet placed
    for (int t = 0; t < static_cast<int>(t_.size()); ++t) {
        const Point &a = v_[t_[t][0]], &b = v_[t_[t][1]], &c = v_[t_[t][2]];
        owed += 5 * 0.5 * norm(cross(b - a, c - a)) / (db * db);
        const Point n = sign * normal(t);
        for (; owed >= 0.5; owed -= 1) {
            const double r = std::sqrt(uniform()), s = uniform();
            candidates.push_back({(1 - r) * a + (r * (1 - s)) * b + (r * s) * c, n});
        }
    }
    const std::size_t keep = std::max<std::size_t>(1, std::lround(total / (db * db)));
    std::vector<BoundaryParticle> out;
    for (std::size_t i : eliminateSamples(candidates, keep, total)) out.push_back(candidates[i]);
    return out;
}

TriangleMesh TriangleMesh::offset(double distance) const {
    std::vector<Eigen::Matrix3d> m(v_.size(), Eigen::Matrix3d::Zero());
    std::vector<Eigen::Vector3d> rhs(v_.size(), Eigen::Vector3d::Zero());
    for (int t = 0; t < static_cast<int>(t_.size()); ++t) {
        const auto& f = t_[t];
        const double w = 0.5 * norm(cross(v_[f[1]] - v_[f[0]], v_[f[2]] - v_[f[0]]));
        const Point n = normal(t);
        const Eigen::Vector3d e(n[0], n[1], n[2]);
        for (int i : f) {
            m[i] += w * e * e.transpose();
            rhs[i] += w * distance * e;
        }
    }
    std::vector<Point> moved = v_;
    for (std::size_t i = 0; i < v_.size(); ++i) {
        if (m[i].isZero()) continue;   // on no triangle
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(m[i]);
        const double largest = eig.eigenvalues().maxCoeff();
        Eigen::Vector3d o = Eigen::Vector3d::Zero();
        for (int k = 0; k < 3; ++k)   // the pseudo-inverse: directions no normal spans stay put
            if (eig.eigenvalues()[k] > 1e-6 * largest)
                o += eig.eigenvectors().col(k) * (eig.eigenvectors().col(k).dot(rhs[i]) / eig.eigenvalues()[k]);
        moved[i] = v_[i] + Point{o[0], o[1], o[2]};
    }
    return TriangleMesh(moved, t_);
}

} // namespace sph
