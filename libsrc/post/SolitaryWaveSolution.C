// sphError's solution solitaryWave (2D only): the detected free surface against the solitary wave of
// solitaryWaveCoeffs.theory (SolitaryWave.H): firstOrder (seed Eq. 13, the default) or thirdOrder
// (Grimshaw 1971 / Fenton 1972), for the profile, the fit and the speed of a moving crest. In
// solitaryWaveCoeffs, besides the sampling keywords (SurfaceError.H):
//     depth         case (the still water the case holds) | d [m] over a bottom at height 0
//     amplitude     fit | a [m]
//     crest         fit | x0 (x_c = x0 + c t) | a table ((t x_c) ...) covering the compared times
//     heightOffset  [m] added to the surface particles' centres (e.g. dp/2 to the edge of their cells;
//                   0 compares the centres) | halfSpacing (dp/2)
//     crestWindow   n: Eq. 15 only where |x - x_c| <= n / k, k Eq. 13's for the fitted amplitude whatever
//                   the theory: the body of the wave (sech^2(n) of the amplitude at the edges)
// error.csv's columns: a and x_c and how each was obtained (fitted | given), sech2_width_over_eq13 (the width
// of the sech^2 of least error over Eq. 13's for its amplitude, whatever the theory) and sech2_floor_percent
// (sech2ShapeFloor: the least error any sech^2 reaches on the same samples).
#include <cstdlib>
#include "core/FatalError.H"
#include "core/Text.H"
#include "dictionary/Dictionary.H"
#include "post/SolitaryWave.H"
#include "post/SurfaceError.H"

namespace sph {

namespace {

double tokenNumber(const Token& t) { return std::strtod(t.text.c_str(), nullptr); }

bool isWord(const std::vector<Token>& value, const char* word) {
    return value.size() == 1 && value[0].kind == Token::Word && value[0].text == word;
}

// amplitude fit | a
void readAmplitude(const Dictionary& d, SolitaryWaveModel& m) {
    if (isWord(d.tokens("amplitude"), "fit")) return;
    m.fitAmplitude = false;
    m.amplitude = d.positiveScalar("amplitude");  // a clear message for anything but a positive number
}

// crest fit | x0 | ((t x_c) ...)
void readCrest(const Dictionary& d, SolitaryWaveModel& m) {
    const std::vector<Token>& v = d.tokens("crest");
    const std::string expected = "expected fit, a number x0 (crest at x0 + c t) or a table ((t x_c) ...)";
    if (v.size() != 1) d.fail("crest", expected);
    if (isWord(v, "fit")) return;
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

} // namespace

void readSolitaryWaveModel(const Dictionary& dict, const std::string& key, const Dictionary& c, const PhysicsParameters& p,
                           SolitaryWaveModel& m, double& stillWaterLevel) {
    m.theory = c.word("theory", {"firstOrder", "thirdOrder"}, "firstOrder") == "thirdOrder" ? SolitaryWaveTheory::thirdOrder
                                                                                             : SolitaryWaveTheory::firstOrder;
    // depth case: the still water the simulation holds (constant/particleProperties: the lattice fills
    // whole rows of dp, so it differs from the dictionary's depth by up to dp/2); a number: that depth
    // over a bottom at height 0.
    if (isWord(c.tokens("depth"), "case")) {
        m.depth = p.stillWaterDepth;
        stillWaterLevel = p.stillWaterLevel;
    } else {
        m.depth = c.positiveScalar("depth");
        stillWaterLevel = m.depth;
    }
    m.gravity = p.gravityMagnitude();
    if (!(m.gravity > 0)) dict.fail(key, "a solitary wave needs gravity (constant/fluidProperties)");
    readAmplitude(c, m);
}

namespace {

void readSolitaryWaveCoeffs(const Dictionary& dict, const Dictionary& c, const std::string&, SurfaceErrorSettings& s) {
    const PhysicsParameters& p = s.physics;
    readSolitaryWaveModel(dict, "solution", c, p, s.wave, s.stillWaterLevel);
    readCrest(c, s.wave);
    s.crestLine = c.lineOf("crest");
    readSurfaceSampling(c, s);
    // halfSpacing: dp/2, from the surface particles' centres to the edge of their lattice cells (the free
    // surface of the initial lattice).
    s.heightOffset = isWord(c.tokens("heightOffset"), "halfSpacing") ? 0.5 * p.dp : c.scalar("heightOffset");
}

const char* source(bool fitted) { return fitted ? "fitted" : "given"; }

std::string describeSolitaryWave(const SurfaceErrorSettings& s) {
    std::string line = std::string(", theory ") + theoryName(s.wave.theory) + " (" + theoryDescription(s.wave.theory) +
                       "), amplitude " + source(s.wave.fitAmplitude) + ", crest " +
                       source(s.wave.crest == SolitaryWaveModel::Crest::fit) + ", samples: " + s.surface + " + " +
                       number(s.heightOffset) + " m in " + windowDescription(s);
    if (s.crestWindow > 0) line += crestWindowDescription(s);
    return line;
}

SolutionKind solitaryWaveSolution(const std::string&, const SurfaceErrorSettings& s) {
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

const SolutionTable::Add addSolitaryWave(
    "solitaryWave",
    {"solitaryWave is a 2D solution (seed Eq. 13)", readSolitaryWaveCoeffs, describeSolitaryWave, solitaryWaveSolution},
    {"depth", "amplitude", "crest", "window", "crestWindow", "startTime", "surface", "heightOffset", "theory"});

} // namespace

} // namespace sph
