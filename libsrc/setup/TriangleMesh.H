// A closed triangulated surface, the geometry of the `stl` shape: its defects as a solid's boundary, the
// inside test, the distance to it, boundary particles sampled on its triangles and its offset along the
// normals. Triangles are counter-clockwise seen from outside (STL's convention), so their normals point out.
#pragma once
#include <array>
#include <string>
#include <vector>
#include "setup/Shape.H"

namespace sph {

class TriangleMesh {
public:
    // Triangles with a repeated vertex are dropped.
    TriangleMesh(std::vector<Point> vertices, const std::vector<std::array<int, 3>>& triangles);

    // What keeps it from bounding a solid, empty when nothing: edges used by one triangle (open) or by more
    // than two, neighbours oriented against each other, a signed volume not positive (normals pointing in).
    std::string defect() const;
    double volume() const;   // signed: positive when the normals point out
    double area() const;
    const Bounds& bounds() const { return bounds_; }

    // Inside: the triangles crossed by the ray from x along +x, counted with their orientation (the winding
    // number), ties on shared edges and vertices broken by a symbolic perturbation of x, so that a ray
    // through an edge counts it exactly once.
    bool inside(const Point& x) const;
    // The distance from x to the nearest triangle, or a value above `within` when none is within it.
    double distance(const Point& x, double within) const;

    // area / db^2 particles spread evenly over the surface whatever its triangulation (slivers, triangles
    // smaller than db): kept by sample elimination (setup/SampleElimination.H) from random candidates.
    std::vector<BoundaryParticle> sample(double db, Normals normals) const;
    // Every vertex moved by the least-squares solution o of o . n = distance over its triangles' normals n
    // (area-weighted): along the vertex normal on smooth parts, and exactly distance off every face where
    // at most three planes meet (a box's edges and corners). Approximate: a shrink past a feature folds it.
    TriangleMesh offset(double distance) const;

private:
    Point normal(int t) const;   // unit, outward
    bool crossesRay(int t, const Point& x, int& orientation) const;
    void buildGrid();

    std::vector<Point> v_;
    std::vector<std::array<int, 3>> t_;
    Bounds bounds_;
    // The triangles by the cells of a grid over the bounds' y-z extent that their y-z boxes overlap: a ray
    // along x and a distance query look only at the cells they pass.
    int cells_ = 1;
    double cellY_ = 1, cellZ_ = 1;
    std::vector<int> cellStart_, cellTriangles_;
    std::vector<std::array<int, 4>> triangleCells_;   // j0 j1 k0 k1
    int cellOf(double x, int axis) const;
};

} // namespace sph
