#include "post/SurfaceError.H"
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <ostream>
#include <sstream>
#include "caseio/CaseSettings.H"
#include "core/FatalError.H"
#include "core/Text.H"
#include "dictionary/Dictionary.H"
#include "post/HydrostaticPressure.H"
#include "post/Plot.H"
#include "post/ReferenceRun.H"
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

namespace {

double tokenNumber(const Token& t) { return std::strtod(t.text.c_str(), nullptr); }

bool sameTime(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(a)); }

// amplitude fit | a
void readAmplitude(const Dictionary& d, SolitaryWaveModel& m) {
    const std::vector<Token>& v = d.tokens("amplitude");
    if (v.size() == 1 && v[0].kind == Token::Word && v[0].text == "fit") return;
    m.fitAmplitude = false;
    m.amplitude = d.positiveScalar("amplitude");  // a clear message for anything but a positive number
}

// crest fit | x0 | ((t x_c) ...)
void readCrest(const Dictionary& d, SolitaryWaveModel& m) {
    const std::vector<Token>& v = d.tokens("crest");
    const std::string expected = "expected fit, a number x0 (crest at x0 + c t) or a table ((t x_c) ...)";
    if (v.size() != 1) d.fail("crest", expected);
    if (v[0].kind == Token::Word && v[0].text == "fit") return;
    if (v[0].kind == Token::Number) {
        m.crest = SolitaryWaveModel::Crest::moving;
        m.crestOrigin = tokenNumber(v[0]);
        return;
    }
    if (v[0].kind != Token::List || v[0].items.empty()) d.fail("crest", expected);
    m.crest = SolitaryWaveModel::Crest::table;
    for (const Token& row : v[0].items) {
        if (row.kind != Token::List || row.items.size() != 2 || row.items[0].kind != Token::Number ||
            row.items[1].kind != Token::Number)
            d.fail("crest", expected + "; each table entry is (time crest)");
        const double t = tokenNumber(row.items[0]);
        if (!m.crestTable.empty() && !(t > m.crestTable.back().first))
            d.fail("crest", "the table's times must increase");
        m.crestTable.push_back({t, tokenNumber(row.items[1])});
    }
}

const char* source(bool fitted) { return fitted ? "fitted" : "given"; }

// The keywords the free-surface solutions' coefficients share: which samples, where, from when.
void readSampling(const Dictionary& c, SurfaceErrorSettings& s) {
    readWindowAndStartTime(c, s);
    s.crestWindow = c.found("crestWindow") ? c.positiveScalar("crestWindow") : 0.0;
    s.surface = c.word("surface", {"particles", "elevation"});
}

void readSolitaryWaveCoeffs(const Dictionary& dict, const Dictionary& c, const PhysicsParameters& p,
                            SurfaceErrorSettings& s) {
    c.checkKeys({"depth", "amplitude", "crest", "window", "crestWindow", "startTime", "surface", "heightOffset", "theory"});
    s.wave.theory = c.word("theory", {"firstOrder", "thirdOrder"}, "firstOrder") == "thirdOrder"
                        ? SolitaryWaveTheory::thirdOrder
                        : SolitaryWaveTheory::firstOrder;
    // depth case: the still water the simulation holds (constant/particleProperties: the lattice fills
    // whole rows of dp, so it differs from the dictionary's depth by up to dp/2); a number: that depth
    // over a bottom at height 0.
    const std::vector<Token>& depth = c.tokens("depth");
    if (depth.size() == 1 && depth[0].kind == Token::Word && depth[0].text == "case") {
        s.wave.depth = p.stillWaterDepth;
        s.stillWaterLevel = p.stillWaterLevel;
    } else {
        s.wave.depth = c.positiveScalar("depth");
        s.stillWaterLevel = s.wave.depth;
    }
    s.wave.gravity = p.gravityMagnitude();
    if (!(s.wave.gravity > 0)) dict.fail("solution", "a solitary wave needs gravity (constant/fluidProperties)");
    readAmplitude(c, s.wave);
    readCrest(c, s.wave);
    s.crestLine = c.lineOf("crest");
    readSampling(c, s);
    // A number [m], or halfSpacing: dp/2, from the surface particles' centres to the edge of their
    // lattice cells (the free surface of the initial lattice).
    const std::vector<Token>& offset = c.tokens("heightOffset");
    if (offset.size() == 1 && offset[0].kind == Token::Word && offset[0].text == "halfSpacing")
        s.heightOffset = 0.5 * p.dp;
    else
        s.heightOffset = c.scalar("heightOffset");
}

void readReferenceRunCoeffs(const Dictionary& c, const std::string& caseDir, const PhysicsParameters& p,
                            SurfaceErrorSettings& s) {
    c.checkKeys({"case", "window", "crestWindow", "startTime", "surface"});
    s.stillWaterLevel = p.stillWaterLevel;
    readReferenceCase(c, caseDir, p.dimension, s);
    readSampling(c, s);
}

SolutionKind solitaryWaveSolution(const SurfaceErrorSettings& s) {
    SolutionKind kind;
    // sech2_width_over_eq13: the width 1/kappa of the sech^2 that reaches the floor over Eq. 13's width for that
    // sech^2's amplitude (above 1: the wave is wider than a solitary wave of its height).
    kind.columns = {"amplitude", "crest", "amplitude_source", "crest_source", "sech2_width_over_eq13"};
    kind.shapeFloor = true;
    kind.profileColumn = "analytic_elevation";
    kind.curveTitle = std::string("analytic (") + theoryDescription(s.wave.theory) + ")";
    const SolitaryWaveModel model = s.wave;
    kind.checkTimes = [model, dictPath = s.dictPath, crestLine = s.crestLine](const std::vector<TimeDirectory>& times) {
        if (model.crest != SolitaryWaveModel::Crest::table) return;
        const double first = model.crestTable.front().first, last = model.crestTable.back().first;
        for (const TimeDirectory& t : times)
            if ((t.value < first && !sameTime(t.value, first)) || (t.value > last && !sameTime(t.value, last)))
                throw FatalError(where(dictPath, crestLine) + "keyword 'crest': the table covers times " + number(first) +
                                 " .. " + number(last) + ", not the compared time " + t.name);
    };
    kind.compare = [model, crestWindow = s.crestWindow](const TimeDirectory& t, std::vector<ElevationSample> samples) {
        const SolitaryWave wave = fitSolitaryWave(model, t.value, samples);
        if (crestWindow > 0) keepNearCrest(samples, wave, crestWindow, t);
        TimeComparison c;
        for (const ElevationSample& e : samples) c.solution.push_back(wave.elevation(e.x));
        const ShapeFloor floor = sech2ShapeFloor(wave, samples);
        c.shapeFloor = floor.percent;
        c.samples = std::move(samples);
        const char* amplitudeSource = source(model.fitAmplitude);
        const char* crestSource = source(model.crest == SolitaryWaveModel::Crest::fit);
        SolitaryWave sameHeight = wave;
        sameHeight.amplitude = floor.amplitude;
        const double widthRatio = sameHeight.inverseLength() / floor.inverseLength;
        c.columns = {number(wave.amplitude), number(wave.crest), amplitudeSource, crestSource, number(widthRatio, 4)};
        c.description = "a = " + number(wave.amplitude) + " m " + amplitudeSource + ", x_c = " + number(wave.crest) +
                        " m " + crestSource + ", any sech^2 >= " + number(c.shapeFloor, 3) + " % (width " +
                        number(widthRatio, 3) + " x Eq. 13's)";
        return c;
    };
    return kind;
}

} // namespace

void readWindowAndStartTime(const Dictionary& c, SurfaceErrorSettings& s) {
    const std::vector<double> window = c.vector("window", 2);
    if (!(window[1] > window[0])) c.fail("window", "expected (xMin xMax) with xMin < xMax");
    s.window[0] = window[0];
    s.window[1] = window[1];
    s.startTime = c.scalar("startTime");
}

SurfaceErrorSettings readSurfaceErrorSettings(const std::string& caseDir) {
    SurfaceErrorSettings s;
    s.dictPath = caseDir + "/system/sphErrorDict";
    const Dictionary dict = Dictionary::readFile(s.dictPath);
    dict.checkKeys({"solution", "plotTimes", "writePlots", "solitaryWaveCoeffs", "referenceRunCoeffs", "hydrostaticCoeffs"});
    s.solution = dict.word("solution", {"solitaryWave", "referenceRun", "hydrostatic"});
    s.physics = readPhysics(caseDir);
    const PhysicsParameters& p = s.physics;
    if (p.dimension != 2 && s.solution != "hydrostatic")
        dict.fail("solution", (s.solution == "solitaryWave" ? "solitaryWave is a 2D solution (seed Eq. 13)"
                                                            : "referenceRun compares the elevation profiles of 2D runs") +
                                  std::string(", but this case is ") + std::to_string(p.dimension) +
                                  "D (constant/particleProperties)");
    s.writePlots = dict.boolean("writePlots", true);
    s.plotTimes = dict.scalarList("plotTimes");
    s.plotTimesLine = dict.lineOf("plotTimes");
    const Dictionary& coeffs = dict.subDict(s.solution + "Coeffs");
    if (s.solution == "solitaryWave") readSolitaryWaveCoeffs(dict, coeffs, p, s);
    else if (s.solution == "hydrostatic") readHydrostaticCoeffs(dict, coeffs, p, s);
    else readReferenceRunCoeffs(coeffs, caseDir, p, s);
    return s;
}

std::string describe(const SurfaceErrorSettings& s) {
    std::string line = "solution " + s.solution;
    if (s.solution == "hydrostatic")
        return line + ", level " + (s.fitLevel ? std::string("fitted") : number(s.stillWaterLevel) + " m") +
               ", the fluid particles' pressure in x = [" +
               number(s.window[0]) + ", " + number(s.window[1]) + "]";
    if (s.solution == "referenceRun")
        line += " (case " + s.reference.name + ")";
    else
        line += std::string(", theory ") + theoryName(s.wave.theory) + " (" + theoryDescription(s.wave.theory) +
                "), amplitude " + source(s.wave.fitAmplitude) + ", crest " +
                source(s.wave.crest == SolitaryWaveModel::Crest::fit);
    line += ", samples: " + s.surface;
    if (s.solution == "solitaryWave") line += " + " + number(s.heightOffset) + " m";
    line += " in x = [" + number(s.window[0]) + ", " + number(s.window[1]) + "]";
    if (s.crestWindow > 0)
        line += ", error within " + number(s.crestWindow) + "/k of the crest" +
                (s.solution == "referenceRun" ? " (of a solitary wave fitted to the reference)" : "");
    return line;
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
    const SolutionKind kind = s.solution == "referenceRun"  ? referenceRunSolution(s)
                              : s.solution == "hydrostatic" ? hydrostaticSolution(caseDir, s)
                                                            : solitaryWaveSolution(s);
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
            throw FatalError("time " + t.name + ": no " + (kind.samples ? "fluid particles" : "surface samples") +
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
