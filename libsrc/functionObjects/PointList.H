// What the probes and the wave gauges share: their locations, read from a dictionary list of points, and a
// point's (or a number's) text in a header.
#pragma once
#include <array>
#include <string>
#include <vector>

namespace sph {

class Dictionary;

// key ( (x y ...) ... ): at least one point of `components` numbers each (the rest 0); an entry of another
// count is an error naming the file and its line.
std::vector<std::array<double, 3>> readPoints(const Dictionary& dict, const std::string& key, int components);
// "(0.1 0.25)": the first `components` coordinates, each as numberText writes it.
std::string pointText(const std::array<double, 3>& x, int components);
// A number for a header line: 12 significant digits at most, no trailing zeros (0.1, 0.0025, -0.05).
std::string numberText(double v);

} // namespace sph
