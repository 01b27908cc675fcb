// Small vector arithmetic on Points for the shapes (host, double), and the surface samplers that more
// than one shape uses: the lattice on a box's faces (box, 2D cylinder) and points around a circle
// (cylinder, sphere).
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>
#include "setup/Shape.H"

namespace sph {

constexpr double pi = 3.14159265358979323846;

inline Point operator+(const Point& a, const Point& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Point operator-(const Point& a, const Point& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Point operator*(double s, const Point& a) { return {s * a[0], s * a[1], s * a[2]}; }
inline double dot(const Point& a, const Point& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Point cross(const Point& a, const Point& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm(const Point& a) { return std::sqrt(dot(a, a)); }
inline Point unit(const Point& a) { return (1.0 / norm(a)) * a; }

// +1 for normals into the shape, -1 out of it: what a shape's outward normal is multiplied by.
inline double normalSign(Normals normals) { return normals == Normals::inward ? -1.0 : 1.0; }

// Two unit vectors perpendicular to the unit vector a and to each other (a, u, v right-handed).
void perpendicularFrame(const Point& a, Point& u, Point& v);

// The faces of `box` with closed[face] (faces ordered xMin xMax yMin yMax zMin zMax) on the lattice
// lo + (hi - lo) i / n, n the nearest whole number of spacings db; one particle per lattice point, so
// edges and corners shared by closed faces get the normalised sum of those faces' normals.
std::vector<BoundaryParticle> boxSurface(const Bounds& box, int dim, double db, Normals normals,
                                         const std::array<bool, 6>& closed);

// The number of points at spacing db around a circle of radius r (at least `fewest`).
inline int pointsAround(double r, double db, int fewest) {
    return std::max(fewest, static_cast<int>(std::lround(2 * pi * r / db)));
}

} // namespace sph
