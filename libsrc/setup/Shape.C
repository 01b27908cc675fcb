#include "setup/Shape.H"
#include <algorithm>
#include "caseio/CaseSettings.H"

namespace sph {

bool Bounds::contains(const Point& x, int dim, double margin) const {
    for (int d = 0; d < dim; ++d)
        if (x[d] < lo[d] - margin || x[d] > hi[d] + margin) return false;
    return true;
}

Bounds readBounds(const Dictionary& dict, int dim) {
    Bounds b;
    readPoint(dict, "min", dim, b.lo.data());
    readPoint(dict, "max", dim, b.hi.data());
    for (int d = 0; d < dim; ++d)
        if (!(b.hi[d] > b.lo[d])) dict.fail("max", "each component of max must exceed min");
    return b;
}

std::unique_ptr<Shape> Shape::New(const Dictionary& dict, int dim) {
    std::unique_ptr<Shape> shape = ShapeTable::select(dict, "type").make(dict, dim);
    return dict.found("transform") ? transformed(std::move(shape), dict.subDict("transform")) : std::move(shape);
}

std::vector<std::string> Shape::keywords(const Dictionary& dict) {
    std::vector<std::string> keys{"type", "transform"};
    const std::vector<std::string>& own = ShapeTable::select(dict, "type").keys;
    keys.insert(keys.end(), own.begin(), own.end());
    return keys;
}

std::vector<std::string> Shape::openFaces(const Dictionary& dict) const {
    if (!dict.found("open")) return {};
    const std::vector<std::string> open = dict.wordList("open"), valid = faces();
    for (const std::string& face : open)
        if (std::find(valid.begin(), valid.end(), face) == valid.end()) {
            std::string list;
            for (const std::string& v : valid) list += (list.empty() ? "" : ", ") + v;
            dict.fail("open", "unknown face '" + face + "'; valid faces: " + (list.empty() ? "none" : list));
        }
    return open;
}

} // namespace sph
