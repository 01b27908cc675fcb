// The geometry of sphMakeCase's fluid blocks, walls and bodies, on the host in double precision, 2D or
// 3D. A shape answers what the case maker asks: its bounds, which points it contains, and its surface
// sampled as boundary particles with normals. A dictionary names its shape with `type`, read through a
// run-time selection table: a shape registers itself from its own file (setup/shapes/), so a new one
// is that file and nothing else.
#pragma once
#include <array>
#include <memory>
#include <string>
#include <vector>
#include "core/RunTimeSelection.H"
#include "dictionary/Dictionary.H"

namespace sph {

using Point = std::array<double, 3>;   // components beyond the dimension are 0

// An axis-aligned extent: a shape's bounds, the domain.
struct Bounds {
    Point lo{0, 0, 0}, hi{0, 0, 0};
    // x within `margin` of the extent along every axis (the extent grown by margin, corners square).
    bool contains(const Point& x, int dim, double margin) const;
    bool contains(const Bounds& b, int dim, double margin) const {
        return contains(b.lo, dim, margin) && contains(b.hi, dim, margin);
    }
};

// `min` and `max` of a dictionary, each component of max above min's (an error names the file and line).
Bounds readBounds(const Dictionary& dict, int dim);

// One boundary particle of a sampled surface.
struct BoundaryParticle {
    Point x, normal;   // normal: unit length
};

// Which way a surface's normals point: into the shape (a tank's walls face the fluid inside) or out of
// it (a body faces the fluid around it).
enum class Normals { inward, outward };

class Shape {
public:
    explicit Shape(int dim) : dim_(dim) {}
    virtual ~Shape() = default;

    // The shape a dictionary's `type` names (an error names the file, the line and the valid types),
    // read from the dictionary's keywords by the shape itself, under its optional `transform`.
    static std::unique_ptr<Shape> New(const Dictionary& dict, int dim);
    // `type`, `transform` and the keywords of the shape it names: the part of the dictionary's checkKeys that is
    // the shape's.
    static std::vector<std::string> keywords(const Dictionary& dict);

    int dimension() const { return dim_; }
    virtual Bounds bounds() const = 0;
    // x inside the shape or within `margin` of its surface (margin < 0: at least -margin inside).
    virtual bool contains(const Point& x, double margin) const = 0;
    // One layer of boundary particles at spacing db on the surface, none on the `open` faces.
    virtual std::vector<BoundaryParticle> surface(double db, Normals normals,
                                              const std::vector<std::string>& open) const = 0;
    // The names of the faces that can be left open (none for a shape without named faces).
    virtual std::vector<std::string> faces() const { return {}; }
    // The shape grown outward by `distance` along its surface normals (distance < 0: shrunk), with the same
    // faces; nullptr where shrinking leaves nothing. Layered walls are the surfaces of grown (a tank's
    // walls) or shrunk (a solid's) copies, one spacing apart.
    virtual std::unique_ptr<Shape> grown(double distance) const = 0;

    // The dictionary's optional `open` list, each one a face of this shape (an error names the file,
    // the line and the valid faces).
    std::vector<std::string> openFaces(const Dictionary& dict) const;

protected:
    int dim_;
};

// `shape` under a `transform` sub-dictionary (scale, rotate, translate; setup/Transform.C), which
// Shape::New applies to every shape whose dictionary has one.
std::unique_ptr<Shape> transformed(std::unique_ptr<Shape> shape, const Dictionary& transform);

// The table shapes register in: a maker from the dictionary and the dimension.
using ShapeMaker = std::unique_ptr<Shape> (*)(const Dictionary& dict, int dim);
using ShapeTable = SelectionTable<ShapeMaker>;

} // namespace sph
