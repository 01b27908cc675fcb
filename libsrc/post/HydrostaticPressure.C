// sphError's solution hydrostatic (2D and 3D): the fluid particles' pressure against still water's,
//     p_h = chi + rho0 |g| (level - height),   height = x . up,  up = -g/|g|,
// by the form of seed Eq. 15, sum_i |p_h,i - p_i| / sum_i |p_h,i|: how far a tank that should be at rest
// is from rest in its pressure field (the pressure noise of weakly compressible SPH, the walls' settling).
// In hydrostaticCoeffs:
//     level      case (constant/particleProperties stillWaterLevel: the top of the initial fluid) | a height [m]
//                | fit (at each time, the median of height + (p - chi)/(rho0 |g|) over the particles: the
//                level of least summed |difference|, so that water the walls lifted by their gap is
//                compared with still water of its own level)
//     window     (xMin xMax): the fluid particles compared, by their x
//     startTime  times before it are skipped
// The samples are (height, pressure) per fluid particle, read from <time>/particles.bin. error.csv's
// columns: level, level_source (fitted | given).
#include <algorithm>
#include <cmath>
#include "caseio/CaseSettings.H"
#include "core/Text.H"
#include "dictionary/Dictionary.H"
#include "post/SurfaceError.H"

namespace sph {

namespace {

void readHydrostaticCoeffs(const Dictionary& dict, const Dictionary& c, const std::string&, SurfaceErrorSettings& s) {
    const PhysicsParameters& p = s.physics;
    if (!(p.gravityMagnitude() > 0)) dict.fail("solution", "hydrostatic needs gravity (constant/fluidProperties)");
    const std::vector<Token>& level = c.tokens("level");
    const bool word = level.size() == 1 && level[0].kind == Token::Word;
    s.fitLevel = word && level[0].text == "fit";
    if (word && (level[0].text == "case" || s.fitLevel)) s.stillWaterLevel = p.stillWaterLevel;
    else s.stillWaterLevel = c.scalar("level");
    readWindowAndStartTime(c, s);
}

std::string describeHydrostatic(const SurfaceErrorSettings& s) {
    return ", level " + (s.fitLevel ? std::string("fitted") : number(s.stillWaterLevel) + " m") +
           ", the fluid particles' pressure in " + windowDescription(s);
}

SolutionKind hydrostaticSolution(const std::string& caseDir, const SurfaceErrorSettings& s) {
    const PhysicsParameters& p = s.physics;
    const double g = p.gravityMagnitude();   // > 0: checked when the kind's coefficients are read
    const std::array<double, 3> up = p.up();
    SolutionKind kind;
    kind.sampleColumns = {"height", "detected_pressure"};
    kind.profileColumn = "hydrostatic_pressure";
    kind.curveTitle = "hydrostatic, rho0 |g| (level - height)";
    kind.detectedTitle = "fluid particles";
    kind.sampleAxis = "height [m]";
    kind.valueAxis = "pressure [Pa]";
    kind.errorTitle = "Relative error of the pressure against still water (seed Eq. 15's form)";
    kind.samplesName = "fluid particles";
    kind.checkTimes = [](const std::vector<TimeDirectory>&) {};
    // (height, pressure) of the fluid particles in the window, by height (the profile plot draws the line).
    kind.samples = [caseDir, s, up](const TimeDirectory& t) {
        const ParticleSnapshot snap = makeSnapshot(readTimeState(caseDir, t.name, s.physics), s.physics, false);
        std::vector<ElevationSample> samples;
        for (std::size_t i = 0; i < snap.size(); ++i) {
            const double* x = &snap.position[3 * i];
            if (snap.kind[i] != static_cast<int>(ParticleKind::fluid) || x[0] < s.window[0] || x[0] > s.window[1]) continue;
            samples.push_back({x[0] * up[0] + x[1] * up[1] + x[2] * up[2], snap.pressure[i]});
        }
        std::sort(samples.begin(), samples.end(), [](const ElevationSample& a, const ElevationSample& b) { return a.x < b.x; });
        return samples;
    };
    kind.columns = {"level", "level_source"};
    kind.compare = [given = s.stillWaterLevel, fit = s.fitLevel, rhoG = p.rho0 * g,
                    chi = p.chi](const TimeDirectory&, std::vector<ElevationSample> samples) {
        // Fitted: the median of the levels each particle's pressure implies, height + (p - chi)/(rho0 g),
        // the level of least summed |difference|: water lifted by the walls' gap or compressed as a whole
        // is then still water of another level, and what is left is the pressure's noise.
        double level = given;
        if (fit) {
            std::vector<double> implied;
            for (const ElevationSample& e : samples) implied.push_back(e.x + (e.eta - chi) / rhoG);
            std::nth_element(implied.begin(), implied.begin() + implied.size() / 2, implied.end());
            level = implied[implied.size() / 2];
        }
        TimeComparison c;
        for (const ElevationSample& e : samples) c.solution.push_back(chi + rhoG * (level - e.x));
        c.samples = std::move(samples);
        c.columns = {number(level), fit ? "fitted" : "given"};
        c.description = "still-water level " + number(level) + " m " + (fit ? "fitted" : "given");
        return c;
    };
    return kind;
}

const SolutionTable::Add addHydrostatic("hydrostatic", {"", readHydrostaticCoeffs, describeHydrostatic, hydrostaticSolution},
                                        {"level", "window", "startTime"});

} // namespace

} // namespace sph
