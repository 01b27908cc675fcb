#include "post/SurfaceError.H"
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <ostream>
#include <sstream>
#include "caseio/CaseSettings.H"
#include "core/FatalError.H"
#include "core/Text.H"
#include "dictionary/Dictionary.H"
#include "post/Plot.H"
#include "post/SurfaceOutput.H"

namespace fs = std::filesystem;

namespace sph {

double relativeError(const std::vector<double>& analytic, const std::vector<double>& detected) {
    if (analytic.size() != detected.size())
        throw FatalError("relative error: " + std::to_string(analytic.size()) + " analytic against " +
                         std::to_string(detected.size()) + " detected heights");
    double difference = 0, reference = 0;
    for (std::size_t i = 0; i < analytic.size(); ++i) {
        difference += std::abs(analytic[i] - detected[i]);
        reference += std::abs(analytic[i]);
    }
    if (!(reference > 0)) throw FatalError("relative error: the analytic heights are all zero");
    return 100 * difference / reference;
}

void readWindowAndStartTime(const Dictionary& c, SurfaceErrorSettings& s) {
    const std::vector<double> window = c.vector("window", 2);
    if (!(window[1] > window[0])) c.fail("window", "expected (xMin xMax) with xMin < xMax");
    s.window[0] = window[0];
    s.window[1] = window[1];
    s.startTime = c.scalar("startTime");
}

void readSurfaceSampling(const Dictionary& c, SurfaceErrorSettings& s) {
    readWindowAndStartTime(c, s);
    s.crestWindow = c.found("crestWindow") ? c.positiveScalar("crestWindow") : 0.0;
    s.surface = c.word("surface", {"particles", "elevation"});
}

bool sameTime(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(a)); }

namespace {

// The registered type of a solution readSurfaceErrorSettings accepted.
const SolutionType& typeOf(const SurfaceErrorSettings& s) {
    const SolutionTable::Entry* entry = SolutionTable::find(s.solution);
    if (!entry) throw FatalError("sphError: no solution kind is named '" + s.solution + "'");
    return entry->make;
}

} // namespace

SurfaceErrorSettings readSurfaceErrorSettings(const std::string& caseDir) {
    SurfaceErrorSettings s;
    s.dictPath = caseDir + "/system/sphErrorDict";
    const Dictionary dict = Dictionary::readFile(s.dictPath);
    std::vector<std::string> keys = {"solution", "plotTimes", "writePlots", "gauges"};   // gauges: GaugeError.H
    for (const std::string& name : SolutionTable::names()) keys.push_back(name + "Coeffs");
    dict.checkKeys(keys);
    const SolutionTable::Entry& solution = SolutionTable::select(dict, "solution");
    s.solution = dict.word("solution");
    s.physics = readPhysics(caseDir);
    const int dimension = s.physics.dimension;
    if (dimension != 2 && !solution.make.only2D.empty())
        dict.fail("solution", solution.make.only2D + ", but this case is " + std::to_string(dimension) +
                                  "D (constant/particleProperties)");
    s.writePlots = dict.boolean("writePlots", true);
    s.plotTimes = dict.scalarList("plotTimes");
    s.plotTimesLine = dict.lineOf("plotTimes");
    const Dictionary& coeffs = dict.subDict(s.solution + "Coeffs");
    coeffs.checkKeys(solution.keys);
    solution.make.readCoeffs(dict, coeffs, caseDir, s);
    s.gauges = readGaugeErrorSettings(dict, s.physics, s.gaugeSettings);
    return s;
}

std::string describe(const SurfaceErrorSettings& s) { return "solution " + s.solution + typeOf(s).describe(s); }

std::string windowDescription(const SurfaceErrorSettings& s) {
    return "x = [" + number(s.window[0]) + ", " + number(s.window[1]) + "]";
}

std::string crestWindowDescription(const SurfaceErrorSettings& s) {
    return ", error within " + number(s.crestWindow) + "/k of the crest";
}

std::vector<ElevationSample> surfaceSamples(const std::string& caseDir, const TimeDirectory& time,
                                            const SurfaceErrorSettings& s) {
    const std::string dir = surfaceOutputDir(caseDir) + "/" + time.name + "/";
    std::vector<ElevationSample> samples;
    auto add = [&](double x, double y) {
        if (x >= s.window[0] && x <= s.window[1]) samples.push_back({x, y + s.heightOffset - s.stillWaterLevel});
    };
    if (s.surface == "particles") {
        for (const SurfacePoint& q : readSurfaceCsv(dir + "surface.csv", 2))
            if (q.normal[1] > 0) add(q.x[0], q.x[1]);
    } else {
        for (const ElevationPoint& e : readElevationCsv(dir + "elevation.csv")) add(e.x, e.height);
    }
    return samples;
}

void keepNearCrest(std::vector<ElevationSample>& samples, const SolitaryWave& wave, double crestWindow,
                   const TimeDirectory& time) {
    const double halfWidth = crestWindow / wave.inverseLength();
    samples.erase(std::remove_if(samples.begin(), samples.end(),
                                 [&](const ElevationSample& e) { return std::abs(e.x - wave.crest) > halfWidth; }),
                  samples.end());
    if (samples.empty()) throw FatalError("time " + time.name + ": no surface samples within crestWindow of the crest");
}

SurfaceErrorSummary compareSurface(const std::string& caseDir, const std::vector<TimeDirectory>& selected,
                                   const SurfaceErrorSettings& s, std::ostream& log) {
    const SolutionKind kind = typeOf(s).comparison(caseDir, s);
    std::vector<TimeDirectory> times;
    for (const TimeDirectory& t : selected)
        if (t.value >= s.startTime || sameTime(t.value, s.startTime)) times.push_back(t);
    if (times.empty())
        throw FatalError(where(s.dictPath, 0) + "no selected time is at or after " + s.solution + "Coeffs.startTime " +
                         number(s.startTime) + " (selected: " + selected.front().name + " .. " +
                         selected.back().name + ")");
    kind.checkTimes(times);
    // plotTimes must be times the comparison can reach; those outside a -time selection are not plotted.
    auto at = [](const std::vector<TimeDirectory>& list, double value) {
        return std::find_if(list.begin(), list.end(), [&](const TimeDirectory& t) { return sameTime(t.value, value); });
    };
    std::vector<TimeDirectory> comparable;
    for (const TimeDirectory& t : listTimes(caseDir))
        if (t.value >= s.startTime || sameTime(t.value, s.startTime)) comparable.push_back(t);
    std::vector<TimeDirectory> plotted;
    for (double pt : s.plotTimes) {
        if (at(times, pt) != times.end()) {
            plotted.push_back(*at(times, pt));
        } else if (at(comparable, pt) == comparable.end()) {
            std::string names;
            for (const TimeDirectory& t : comparable) names += (names.empty() ? "" : " ") + t.name;
            throw FatalError(where(s.dictPath, s.plotTimesLine) + "keyword 'plotTimes': " + number(pt) +
                             " is not a time directory at or after startTime; those are: " + names);
        }
    }

    SurfaceErrorSummary summary;
    summary.outputDir = caseDir + "/postProcessing/sphError";
    fs::create_directories(summary.outputDir);
    std::ostringstream csv;
    csv << "time,error_percent,samples";
    for (const std::string& column : kind.columns) csv << "," << column;
    csv << (kind.shapeFloor ? ",sech2_floor_percent\n" : "\n");
    std::vector<PlotFigure> figures;
    for (const TimeDirectory& t : times) {
        std::vector<ElevationSample> samples = kind.samples ? kind.samples(t) : surfaceSamples(caseDir, t, s);
        if (samples.empty())
            throw FatalError("time " + t.name + ": no " + kind.samplesName +
                             " in the window (" + number(s.window[0]) + " " + number(s.window[1]) + ") of " + s.dictPath);
        const TimeComparison c = kind.compare(t, std::move(samples));
        std::vector<double> detected;
        for (const ElevationSample& e : c.samples) detected.push_back(e.eta);
        SurfaceErrorRow row;
        row.time = t.value;
        row.samples = c.samples.size();
        row.error = relativeError(c.solution, detected);
        row.shapeFloor = c.shapeFloor;
        summary.rows.push_back(row);
        csv << t.name << "," << number(row.error) << "," << row.samples;
        for (const std::string& value : c.columns) csv << "," << value;
        if (kind.shapeFloor) csv << "," << number(row.shapeFloor);
        csv << "\n";
        log << "Time = " << t.name << "  error " << number(row.error) << " %  (" << row.samples << " samples, "
            << c.description << ")\n";

        if (std::none_of(plotted.begin(), plotted.end(), [&](const TimeDirectory& p) { return p.name == t.name; }))
            continue;
        std::ostringstream profile;
        profile << kind.sampleColumns[0] << "," << kind.sampleColumns[1] << "," << kind.profileColumn << "\n";
        for (std::size_t i = 0; i < c.samples.size(); ++i)
            profile << number(c.samples[i].x) << "," << number(detected[i]) << "," << number(c.solution[i]) << "\n";
        const std::string base = summary.outputDir + "/profile_" + t.name;
        writeTextFile(base + ".csv", profile.str());
        figures.push_back({base + ".png",
                           "t = " + t.name + " s: error " + number(std::round(row.error * 100) / 100) + " %, " +
                               c.description,
                           kind.sampleAxis,
                           kind.valueAxis,
                           {{base + ".csv", 1, 3, kind.curveTitle, "lines lw 2 lc rgb 'black'"},
                            {base + ".csv", 1, 2, kind.detectedTitle, "points pt 7 ps 0.5 lc rgb 'blue'"}}});
    }
    double sum = 0, floorSum = 0;
    for (const SurfaceErrorRow& r : summary.rows) {
        sum += r.error;
        floorSum += r.shapeFloor;
    }
    summary.meanError = sum / summary.rows.size();
    if (kind.shapeFloor) summary.meanShapeFloor = floorSum / summary.rows.size();
    const std::string errorCsv = summary.outputDir + "/error.csv";
    writeTextFile(errorCsv, csv.str());
    if (s.writePlots) {
        figures.insert(figures.begin(),
                       {summary.outputDir + "/error.png",
                        kind.errorTitle + ", mean " +
                            number(std::round(summary.meanError * 100) / 100) + " %",
                        "t [s]",
                        "relative error [%]",
                        {{errorCsv, 1, 2, "relative error", "linespoints pt 7 lc rgb 'red'"}}});
        if (kind.shapeFloor)   // the last column, after time, error_percent, samples and the kind's
            figures.front().curves.push_back({errorCsv, 1, int(4 + kind.columns.size()),
                                              "least error of any sech^2 (amplitude, width, crest free)",
                                              "linespoints pt 6 lc rgb 'gray40'"});
        plotWithGnuplot(summary.outputDir + "/plots.gp", figures);
    }
    return summary;
}

} // namespace sph
