// sphError: the detected free surface (sphSurface's output) against a solution named in
// system/sphErrorDict, by the relative error of seed Eq. 15,
//     eps = sum_i |y_i - y'_i| / sum_i |y_i| x 100 %,
// y_i the solution's and y'_i the detected height at sample i. Heights are ELEVATIONS above still water
// (eta = y - d), as the seed's Figure 10 compares them.
//
// `solution <name>` picks a kind of solution from SolutionTable, its coefficients in the sub-dictionary
// <name>Coeffs. Each kind registers itself from its own file (grep SolutionTable::Add), which documents its
// coefficients and its error.csv columns; this file is the driver they share.
//
// The free-surface kinds sample, at each time, by the keywords of their coefficients (readSurfaceSampling)
//     surface      particles: the free-surface particles of surface.csv whose normal points up (n_y > 0):
//                  the upper surface; particles facing down (the underside of a cavity, fluid lifted off
//                  the bottom) are not the elevation
//                  elevation: the bins of elevation.csv (highest surface particle per bin)
//     window       (xMin xMax): the samples compared, by x
//     startTime    times before it are skipped
//     crestWindow  optional n: Eq. 15 only within n / k of the crest of a fitted solitary wave
//
// Writes <case>/postProcessing/sphError/: error.csv (time, error %, samples, then the kind's columns),
// profile_<time>.csv (x or height, detected, solution) for plotTimes, and with writePlots on (the
// default) error.png, profile_<time>.png and the gnuplot script plots.gp.
#pragma once
#include <array>
#include <cmath>
#include <functional>
#include <string>
#include <vector>
#include "caseio/TimeDirectories.H"
#include "core/RunTimeSelection.H"
#include "post/GaugeError.H"
#include "post/SolitaryWave.H"
#include "solver/Parameters.H"

namespace sph {

class Dictionary;

// Seed Eq. 15 in percent; the lists are paired by index. Zero analytic heights everywhere, or lists of
// different lengths, are an error.
double relativeError(const std::vector<double>& analytic, const std::vector<double>& detected);

// The run that solution referenceRun compares with.
struct ReferenceCase {
    std::string folder;           // resolved from this case folder
    std::string name;             // as referenceRunCoeffs.case gives it (error.csv, log, plots)
    double dp = 0;                // its bin width
    double stillWaterLevel = 0;   // its elevations are measured from it
    int line = 0;                 // of the keyword case, for messages about its output
};

struct SurfaceErrorSettings {
    std::string dictPath;
    PhysicsParameters physics;            // the case's (constant/), read once with the dictionary
    std::string solution;                 // its name in SolutionTable
    // solitaryWave: the solution; referenceRun: the wave fitted to the reference for crestWindow.
    SolitaryWaveModel wave;
    ReferenceCase reference;              // referenceRun only
    std::string surface = "particles";    // particles | elevation
    double heightOffset = 0;
    double stillWaterLevel = 0;           // height of the still water (elevations are measured from it;
                                          // hydrostatic: the level its pressure is zero at)
    bool fitLevel = false;                // hydrostatic: the level fitted at each time
    double window[2] = {0, 0};
    // crestWindow n: Eq. 15 only where |x - x_c| <= n / k, k Eq. 13's for the fitted amplitude whatever the
    // theory, the body of the wave (sech^2(n) of the amplitude at the edges); 0: the whole window.
    double crestWindow = 0;
    double startTime = 0;
    bool writePlots = true;
    std::vector<double> plotTimes;
    bool gauges = false;                  // sphErrorDict has a gauges entry (GaugeError.H), read into gaugeSettings
    GaugeErrorSettings gaugeSettings;
    int crestLine = 0, plotTimesLine = 0;  // where to point messages about times these do not cover
};

// system/sphErrorDict, checked against the case (a 2D-only solution in a 3D case is an error).
SurfaceErrorSettings readSurfaceErrorSettings(const std::string& caseDir);
// The keywords window (xMin xMax) and startTime of a solution's coefficients.
void readWindowAndStartTime(const Dictionary& coeffs, SurfaceErrorSettings& s);
// The keywords the free-surface kinds share: window, startTime, crestWindow and surface.
void readSurfaceSampling(const Dictionary& coeffs, SurfaceErrorSettings& s);
// The solitary wave's theory, depth (case | d) and amplitude (fit | a) of a dictionary of sphErrorDict (its entry
// `key` there, for messages), and the still-water level its elevations are measured from (SolitaryWaveSolution.C).
void readSolitaryWaveModel(const Dictionary& dict, const std::string& key, const Dictionary& coeffs,
                           const PhysicsParameters& p, SolitaryWaveModel& m, double& stillWaterLevel);
// One line for the log: the solution and how it is sampled.
std::string describe(const SurfaceErrorSettings& settings);
// Parts of the kinds' log lines: "x = [xMin, xMax]", and ", error within n/k of the crest" for crestWindow n.
std::string windowDescription(const SurfaceErrorSettings& settings);
std::string crestWindowDescription(const SurfaceErrorSettings& settings);

// A time directory's value against a time a dictionary gives (equal to round-off).
bool sameTime(double a, double b);

struct SurfaceErrorRow {
    double time = 0, error = 0;
    double shapeFloor = NAN;  // solitaryWave: sech2ShapeFloor of the same samples; NaN for other solutions
    std::size_t samples = 0;
};

struct SurfaceErrorSummary {
    std::vector<SurfaceErrorRow> rows;
    double meanError = 0;
    double meanShapeFloor = NAN;  // NaN when the solution has no shape floor
    std::string outputDir;
};

// The elevation samples of one time inside the window, from sphSurface's files.
std::vector<ElevationSample> surfaceSamples(const std::string& caseDir, const TimeDirectory& time,
                                            const SurfaceErrorSettings& settings);

// Keeps the samples within crestWindow / k of the wave's crest; none left is an error naming the time.
void keepNearCrest(std::vector<ElevationSample>& samples, const SolitaryWave& wave, double crestWindow,
                   const TimeDirectory& time);

// One time of a comparison: the detected samples Eq. 15 runs over and the solution's elevation at
// each, with the solution's values for its error.csv columns and a description for the log line and
// the profile plot's title.
struct TimeComparison {
    std::vector<ElevationSample> samples;
    std::vector<double> solution;
    double shapeFloor = NAN;             // where SolutionKind::shapeFloor
    std::vector<std::string> columns;
    std::string description;
};

// What one kind of solution brings to the comparison loop that every kind shares. The defaults are the
// free surface's; hydrostatic (HydrostaticPressure.H) compares pressures against heights instead.
struct SolutionKind {
    std::vector<std::string> columns;   // its error.csv columns after time, error_percent, samples
    std::array<std::string, 2> sampleColumns{"x", "detected_elevation"};   // profile_<time>.csv's first two
    std::string profileColumn;          // its column of profile_<time>.csv
    std::string curveTitle;             // its curve in the profile plots
    std::string detectedTitle = "detected free surface";          // the samples in the profile plots
    std::string sampleAxis = "x [m]", valueAxis = "elevation above still water [m]";
    std::string errorTitle = "Relative error of the free surface (seed Eq. 15)";
    std::string samplesName = "surface samples";                   // for the error of an empty window
    // This run's samples at one time; unset: surfaceSamples (sphSurface's output).
    std::function<std::vector<ElevationSample>(const TimeDirectory&)> samples;
    // Whether compare() sets TimeComparison::shapeFloor: then error.csv ends with sech2_floor_percent,
    // error.png shows it and the summary has its mean.
    bool shapeFloor = false;
    // Throws, before anything is written, when a compared time cannot be compared.
    std::function<void(const std::vector<TimeDirectory>&)> checkTimes;
    // One time: this run's samples in the window (never empty) against the solution.
    std::function<TimeComparison(const TimeDirectory&, std::vector<ElevationSample>)> compare;
};

// What a kind of solution does with system/sphErrorDict, registered in its own file with the keywords of
// its <name>Coeffs (checked before readCoeffs), e.g.
//     static const SolutionTable::Add addHydrostatic("hydrostatic", {"", readHydrostaticCoeffs,
//                                                    describeHydrostatic, hydrostaticSolution}, {"level", ...});
struct SolutionType {
    // Why the kind compares 2D cases only, the start of the message for a 3D case; empty: 2D and 3D.
    std::string only2D;
    // Reads <name>Coeffs into `s` (s.physics is read); `dict` is sphErrorDict, for messages that belong to
    // its keyword solution.
    void (*readCoeffs)(const Dictionary& dict, const Dictionary& coeffs, const std::string& caseDir,
                       SurfaceErrorSettings& s);
    // The log line after "solution <name>": what the run is compared with, and how it is sampled.
    std::string (*describe)(const SurfaceErrorSettings& s);
    // The kind's part of the comparison loop.
    SolutionKind (*comparison)(const std::string& caseDir, const SurfaceErrorSettings& s);
};
using SolutionTable = SelectionTable<SolutionType>;

// Compares every selected time at or after startTime (none left is an error), writes the files, and
// prints one line per time to `log`.
SurfaceErrorSummary compareSurface(const std::string& caseDir, const std::vector<TimeDirectory>& times,
                                   const SurfaceErrorSettings& settings, std::ostream& log);

} // namespace sph
