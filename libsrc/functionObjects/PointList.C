#include "functionObjects/PointList.H"
#include <sstream>
#include "dictionary/Dictionary.H"

namespace sph {

std::vector<std::array<double, 3>> readPoints(const Dictionary& dict, const std::string& key, int components) {
    std::vector<std::array<double, 3>> points;
    for (const std::vector<double>& v : dict.vectorList(key, components)) {
        std::array<double, 3> x{};
        for (int d = 0; d < components; ++d) x[d] = v[d];
        points.push_back(x);
    }
    if (points.empty()) dict.fail(key, "expected at least one point");
    return points;
}

std::string pointText(const std::array<double, 3>& x, int components) {
    std::string text = "(";
    for (int d = 0; d < components; ++d) text += (d ? " " : "") + numberText(x[d]);
    return text + ")";
}

std::string numberText(double v) {
    std::ostringstream o;
    o.precision(12);
    o << v;
    return o.str();
}

} // namespace sph
