// sphError: the detected free surface (sphSurface's output) against an analytic solution named in
// system/sphErrorDict, by the relative error of seed Eq. 15,
//     eps = sum_i |y_i - y'_i| / sum_i |y_i| x 100 %,
// y_i the analytic and y'_i the detected height at sample i. Heights are ELEVATIONS above still water
// (eta = y - d), as the seed's Figure 10 compares them.
//
// solution solitaryWave (2D only): seed Eq. 13 (SolitaryWave.H). The samples at each time are, by
// solitaryWaveCoeffs.surface,
//     particles   the free-surface particles of surface.csv whose normal points up (n_y > 0): the upper
//                 surface; particles facing down (the underside of a cavity, fluid lifted off the
//                 bottom) are not the elevation
//     elevation   the bins of elevation.csv (highest surface particle per bin)
// inside window (xMin xMax), eta = y + heightOffset - depth (heightOffset lets the surface sit e.g.
// dp/2 above the particle centres; 0 compares the centres). Times before startTime are skipped.
//
// Writes <case>/postProcessing/sphError/: error.csv (time, error %, samples, a, x_c, how each was
// obtained), profile_<time>.csv (x, detected, analytic) for plotTimes, and with writePlots on (the
// default) error.png, profile_<time>.png and the gnuplot script plots.gp.
#pragma once
#include <string>
#include <vector>
#include "caseio/TimeDirectories.H"
#include "post/SolitaryWave.H"

namespace sph {

// Seed Eq. 15 in percent; the lists are paired by index. Zero analytic heights everywhere, or lists of
// different lengths, are an error.
double relativeError(const std::vector<double>& analytic, const std::vector<double>& detected);

struct SurfaceErrorSettings {
    std::string dictPath;
    std::string solution;                 // solitaryWave
    SolitaryWaveModel wave;
    std::string surface = "particles";    // particles | elevation
    double heightOffset = 0;
    double stillWaterLevel = 0;           // height of the still water (elevations are measured from it)
    double window[2] = {0, 0};
    // crestWindow n: Eq. 15 only where |x - x_c| <= n / k, the body of the wave (sech^2(n) of the
    // amplitude at the edges); 0: the whole window.
    double crestWindow = 0;
    double startTime = 0;
    bool writePlots = true;
    std::vector<double> plotTimes;
    int crestLine = 0, plotTimesLine = 0;  // where to point messages about times these do not cover
};

// system/sphErrorDict, checked against the case (a 2D-only solution in a 3D case is an error).
SurfaceErrorSettings readSurfaceErrorSettings(const std::string& caseDir);

struct SurfaceErrorRow {
    double time = 0, error = 0;
    std::size_t samples = 0;
    SolitaryWave wave;
};

struct SurfaceErrorSummary {
    std::vector<SurfaceErrorRow> rows;
    double meanError = 0;
    std::string outputDir;
};

// The elevation samples of one time inside the window, from sphSurface's files.
std::vector<ElevationSample> surfaceSamples(const std::string& caseDir, const TimeDirectory& time,
                                            const SurfaceErrorSettings& settings);

// Compares every selected time at or after startTime (none left is an error), writes the files, and
// prints one line per time to `log`.
SurfaceErrorSummary compareSurface(const std::string& caseDir, const std::vector<TimeDirectory>& times,
                                   const SurfaceErrorSettings& settings, std::ostream& log);

} // namespace sph
