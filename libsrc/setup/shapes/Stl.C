// A closed triangulated surface from an STL file: `type stl; file NAME.stl;`, read from the case's
// constant/geometry/NAME.stl (the case: the folder above the dictionary's system/), ASCII or binary, with
// VTK's vtkSTLReader. 3D only; no named faces. The file must bound a solid: closed, consistently oriented,
// its normals out (setup/TriangleMesh.H says how it is tested, filled and sampled).
#include <vtkCellArray.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkNew.h>
#include <filesystem>
#include <fstream>
#include "setup/Geometry.H"
#include "setup/TriangleMesh.H"

namespace sph {

namespace {

// The file a dictionary's `file` names, relative to the case's constant/geometry.
std::string geometryPath(const Dictionary& dict) {
    std::filesystem::path caseDir = std::filesystem::path(dict.fileName()).parent_path().parent_path();
    if (caseDir.empty()) caseDir = ".";
    return (caseDir / "constant" / "geometry" / dict.word("file")).string();
}

TriangleMesh readStl(const Dictionary& dict) {
    const std::string path = geometryPath(dict);
    if (!std::ifstream(path).good()) dict.fail("file", "cannot read the STL file " + path);
    vtkNew<vtkSTLReader> reader;   // merges coincident points, so that triangles share their vertices
    reader->SetFileName(path.c_str());
    const bool warnings = vtkObject::GetGlobalWarningDisplay();
    vtkObject::GlobalWarningDisplayOff();   // a bad file is reported below, with the dictionary's line
    reader->Update();
    vtkObject::SetGlobalWarningDisplay(warnings);
    vtkPolyData* data = reader->GetOutput();
    std::vector<Point> vertices(data->GetNumberOfPoints());
    for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i) data->GetPoint(i, vertices[i].data());
    std::vector<std::array<int, 3>> triangles;
    vtkCellArray* polys = data->GetPolys();
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
        if (n == 3) triangles.push_back({int(ids[0]), int(ids[1]), int(ids[2])});
    TriangleMesh mesh(std::move(vertices), triangles);
    const std::string defect = mesh.defect();
    if (!defect.empty()) dict.fail("file", path + ": " + defect);
    return mesh;
}

class Stl : public Shape {
public:
    explicit Stl(TriangleMesh mesh) : Shape(3), mesh_(std::move(mesh)) {}

    Bounds bounds() const override { return mesh_.bounds(); }
    bool contains(const Point& x, double margin) const override {
        if (margin == 0) return mesh_.inside(x);
        const double far = std::abs(margin);
        if (margin > 0) return mesh_.inside(x) || mesh_.distance(x, far) <= far;
        return mesh_.inside(x) && !(mesh_.distance(x, far) < far);
    }
    std::vector<BoundaryParticle> surface(double db, Normals normals, const std::vector<std::string>&) const override {
        return mesh_.sample(db, normals);
    }
    // Approximate on curved parts (TriangleMesh::offset); nothing when the volume is gone.
    std::unique_ptr<Shape> grown(double distance) const override {
        TriangleMesh moved = mesh_.offset(distance);
        return moved.volume() > 0 ? std::make_unique<Stl>(std::move(moved)) : nullptr;
    }

private:
    TriangleMesh mesh_;
};

std::unique_ptr<Shape> makeStl(const Dictionary& dict, int dim) {
    if (dim != 3) dict.fail("type", "an stl surface bounds a 3D solid; this case is 2D");
    return std::make_unique<Stl>(readStl(dict));
}

const ShapeTable::Add addStl("stl", makeStl, {"file"});

} // namespace

} // namespace sph
