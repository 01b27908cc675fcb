// PNG plots of CSV files through gnuplot (pngcairo): a script is generated next to the plots, kept so
// that a user can edit and re-run it, and run once. Any failure (gnuplot missing, an error in the
// script, a PNG not written) is a FatalError that names the script and carries gnuplot's own output.
#pragma once
#include <string>
#include <vector>

namespace sph {

struct PlotCurve {
    std::string file;        // CSV with one header line, comma separated
    int xColumn = 1, yColumn = 2;  // 1-based, as gnuplot counts
    std::string title;
    std::string style = "lines";   // gnuplot style: lines, points, linespoints
};

struct PlotFigure {
    std::string png, title, xLabel, yLabel;
    std::vector<PlotCurve> curves;
};

void plotWithGnuplot(const std::string& scriptPath, const std::vector<PlotFigure>& figures);

} // namespace sph
