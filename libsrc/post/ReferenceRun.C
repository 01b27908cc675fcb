#include "post/ReferenceRun.H"
#include <algorithm>
#include <filesystem>
#include "caseio/CaseSettings.H"
#include "core/FatalError.H"
#include "core/Text.H"
#include "dictionary/Dictionary.H"
#include "post/SurfaceError.H"

namespace fs = std::filesystem;

namespace sph {

ReferenceProfile::ReferenceProfile(const std::vector<ElevationSample>& samples, double binWidth) {
    std::vector<SurfacePoint> points(samples.size());
    for (std::size_t i = 0; i < samples.size(); ++i) {
        points[i].x[0] = samples[i].x;
        points[i].x[1] = samples[i].eta;
    }
    bins_ = elevationProfile(points, 0.0, binWidth);
}

bool ReferenceProfile::covers(double x) const { return !bins_.empty() && x >= bins_.front().x && x <= bins_.back().x; }

double ReferenceProfile::elevation(double x) const {
    const auto after = std::lower_bound(bins_.begin(), bins_.end(), x,
                                        [](const ElevationPoint& b, double value) { return b.x < value; });
    if (after->x == x) return after->height;  // on a centre (the first included): exactly its height
    const ElevationPoint& left = *(after - 1);
    const ElevationPoint& right = *after;
    return left.height + (right.height - left.height) * (x - left.x) / (right.x - left.x);
}

namespace {

std::string resolvedFolder(const std::string& given, const std::string& caseDir) {
    const fs::path path = fs::path(given).is_absolute() ? fs::path(given) : fs::path(caseDir) / given;
    std::string folder = path.lexically_normal().string();
    while (folder.size() > 1 && folder.back() == '/') folder.pop_back();
    return folder;
}

// referenceRunCoeffs.case: the reference folder (relative to caseDir unless absolute), which must be a
// case of this one's dimension; sets s.reference and, for crestWindow, s.wave (the reference's
// still-water depth and gravity, amplitude and crest fitted).
void readReferenceCase(const Dictionary& c, const std::string& caseDir, int dimension, SurfaceErrorSettings& s) {
    const std::string given = c.word("case");
    const std::string folder = resolvedFolder(given, caseDir);
    if (!fs::is_directory(folder)) c.fail("case", "the reference case folder '" + folder + "' does not exist");
    PhysicsParameters p;
    try {
        p = readPhysics(folder);
    } catch (const FatalError& e) {
        c.fail("case", "cannot read the reference case '" + folder + "': " + e.what());
    }
    if (p.dimension != dimension)
        c.fail("case", "the reference case '" + folder + "' is " + std::to_string(p.dimension) +
                           "D (its constant/particleProperties), this case " + std::to_string(dimension) + "D");
    s.reference = {folder, given, p.dp, p.stillWaterLevel, c.lineOf("case")};
    s.wave.depth = p.stillWaterDepth;
    s.wave.gravity = p.gravityMagnitude();
}

void readReferenceRunCoeffs(const Dictionary&, const Dictionary& c, const std::string& caseDir, SurfaceErrorSettings& s) {
    s.stillWaterLevel = s.physics.stillWaterLevel;
    readReferenceCase(c, caseDir, s.physics.dimension, s);
    readSurfaceSampling(c, s);
}

std::string describeReferenceRun(const SurfaceErrorSettings& s) {
    std::string line = " (case " + s.reference.name + "), samples: " + s.surface + " in " + windowDescription(s);
    if (s.crestWindow > 0) line += crestWindowDescription(s) + " (of a solitary wave fitted to the reference)";
    return line;
}

// The reference's samples at one time; `s` holds the reference's still-water level (referenceRunSolution).
std::vector<ElevationSample> referenceSamples(const SurfaceErrorSettings& s, const TimeDirectory& t) {
    std::vector<ElevationSample> samples = surfaceSamples(s.reference.folder, t, s);
    if (samples.empty())
        throw FatalError("time " + t.name + ": the reference case '" + s.reference.folder +
                         "' has no surface samples in the window (" + number(s.window[0]) + " " + number(s.window[1]) +
                         ") of " + s.dictPath);
    return samples;
}

// This run's samples at one time against the reference's profile; `s` as for referenceSamples.
TimeComparison compareWithReference(const SurfaceErrorSettings& s, const TimeDirectory& t,
                                    std::vector<ElevationSample> samples) {
    const std::vector<ElevationSample> reference = referenceSamples(s, t);
    TimeComparison c;
    c.columns = {s.reference.name};
    c.description = "against " + s.reference.name;
    if (s.crestWindow > 0) {
        const SolitaryWave wave = fitSolitaryWave(s.wave, t.value, reference);
        keepNearCrest(samples, wave, s.crestWindow, t);
        c.description += ", its crest at x_c = " + number(wave.crest) + " m";
    }
    const ReferenceProfile profile(reference, s.reference.dp);
    for (const ElevationSample& e : samples)
        if (profile.covers(e.x)) {
            c.samples.push_back(e);
            c.solution.push_back(profile.elevation(e.x));
        }
    if (c.samples.empty())
        throw FatalError("time " + t.name + ": no surface sample of this run lies in the x range that the reference case '" +
                         s.reference.folder + "' covers");
    return c;
}

SolutionKind referenceRunSolution(const std::string&, const SurfaceErrorSettings& s) {
    // The reference is sampled as this run is, from its own still water.
    SurfaceErrorSettings referenceSampling = s;
    referenceSampling.stillWaterLevel = s.reference.stillWaterLevel;
    SolutionKind kind;
    kind.columns = {"reference_case"};
    kind.profileColumn = "reference_elevation";
    kind.curveTitle = "reference run " + s.reference.name;
    kind.checkTimes = [reference = s.reference, dictPath = s.dictPath](const std::vector<TimeDirectory>& times) {
        for (const TimeDirectory& t : times) {
            const std::string dir = surfaceOutputDir(reference.folder) + "/" + t.name;
            if (!fs::is_directory(dir))
                throw FatalError(where(dictPath, reference.line) +
                                 "keyword 'case': the reference case has no sphSurface output at the compared time " +
                                 t.name + " (no folder " + dir + "); run sphSurface there, or select fewer times with -time");
        }
    };
    kind.compare = [referenceSampling](const TimeDirectory& t, std::vector<ElevationSample> samples) {
        return compareWithReference(referenceSampling, t, std::move(samples));
    };
    return kind;
}

const SolutionTable::Add addReferenceRun(
    "referenceRun",
    {"referenceRun compares the elevation profiles of 2D runs", readReferenceRunCoeffs, describeReferenceRun,
     referenceRunSolution},
    {"case", "window", "crestWindow", "startTime", "surface"});

} // namespace

} // namespace sph
