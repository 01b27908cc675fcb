// Fuzz test of the dictionary readers: seeded random damage (DictionaryMutator.H) to every dictionary of
// every tutorial, read by the readers the applications use. None may crash or hang (Watchdog.H then names
// the damage); a rejection must be a sph::FatalError in clean UTF-8 that starts "file:line: " for a
// dictionary of the case, or "file: keyword 'k'" for a keyword k the damaged file no longer has (there is
// no line to point at); an accepted file must give finite values, and an entry given a second value must
// not be accepted.
#include "DictionaryMutator.H"
#include "TestSupport.H"
#include "Watchdog.H"

#include "caseio/CaseSettings.H"
#include "core/FatalError.H"
#include "dictionary/Dictionary.H"
#include "functionObjects/FunctionObjectList.H"
#include "parallel/SlabDecomposition.H"
#include "post/FreeSurface.H"
#include "post/SurfaceError.H"
#include "setup/MakeCase.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <typeinfo>

namespace fs = std::filesystem;
using namespace sph;

namespace {

constexpr int mutationsPerFile = 200;
constexpr std::uint32_t baseSeed = 20240611;
constexpr std::chrono::seconds readLimit{10};
// sphMakeCase's fill is skipped above this many lattice points (see fillBound).
constexpr double maxFill = 1e6;

// Holes in the readers the fuzz found, by the finding they cause, while they wait to be mended (empty: every
// one found so far is mended). An entry no mutation hits fails the test.
const std::set<std::string> allowList = {};

// A reader's results, by name: each must be finite when the reader accepts a file. No values: the
// reader did not run (makeCase on too large a fill).
using Values = std::vector<std::pair<std::string, double>>;
using Reader = std::function<std::optional<Values>(const std::string& caseDir)>;

Values physicsValues(const PhysicsParameters& p) {
    Values v = {{"dp", p.dp},
                {"h", p.h},
                {"mass", p.mass},
                {"rho0", p.rho0},
                {"gamma", p.gamma},
                {"P0", p.P0},
                {"chi", p.chi},
                {"solidSpacing", p.solidSpacing},
                {"stillWaterLevel", p.stillWaterLevel},
                {"stillWaterDepth", p.stillWaterDepth}};
    for (const Coefficients* c : {&p.viscosityCoeffs, &p.diffusionCoeffs, &p.boundaryCoeffs})
        for (const auto& [key, value] : c->numbers) v.push_back({key, value});
    for (int d = 0; d < 3; ++d) {
        v.push_back({"domainMin", p.domainMin[d]});
        v.push_back({"domainMax", p.domainMax[d]});
        v.push_back({"gravity", p.gravity[d]});
    }
    for (const BodyMotion& b : p.bodies)
        for (const auto& [name, value] : Values{{"A", b.A}, {"depth", b.depth}, {"bottom", b.bottom},
                                                 {"initialHeight", b.initialHeight}, {"clearance", b.clearance}})
            v.push_back({"bodies." + b.name + "." + name, value});
    return v;
}

Values controlValues(const ControlSettings& c) {
    return {{"startTime", c.startTime},           {"endTime", c.endTime},
            {"writeInterval", c.writeInterval},   {"maxCFL", c.timeStep.maxCFL},
            {"maxDeltaT", c.timeStep.maxDeltaT},  {"minDeltaTFraction", c.timeStep.minDeltaTFraction},
            {"densityBand", c.densityBand}};
}

Values errorValues(const SurfaceErrorSettings& s) {
    Values v = {{"depth", s.wave.depth},         {"amplitude", s.wave.amplitude}, {"crest", s.wave.crestOrigin},
                {"heightOffset", s.heightOffset}, {"level", s.stillWaterLevel},   {"window", s.window[0]},
                {"window", s.window[1]},          {"crestWindow", s.crestWindow}, {"startTime", s.startTime}};
    for (double t : s.plotTimes) v.push_back({"plotTimes", t});
    const GaugeErrorSettings& g = s.gaugeSettings;   // sphErrorDict's gauges entry
    for (const auto& [key, value] : Values{{"depth", g.wave.depth}, {"amplitude", g.wave.amplitude}, {"level", g.stillWaterLevel},
                                           {"startTime", g.startTime}, {"crestWindow", g.crestWindow}})
        v.push_back({key, value});
    for (const auto& [time, crest] : s.wave.crestTable) {
        v.push_back({"crest", time});
        v.push_back({"crest", crest});
    }
    return v;
}

// An upper bound on the particles makeCase would make from the case's sphMakeCaseDict: the domain's
// lattice at dp for each fluid block and at the boundary spacing for each wall and body, since makeCase
// rejects a block outside the domain before it fills it. A damaged dp or domain would otherwise fill
// for minutes or exhaust the memory. What this cannot read, makeCase rejects before it fills anything.
double fillBound(const std::string& caseDir) {
    try {
        const Dictionary dict = Dictionary::readFile(caseDir + "/system/sphMakeCaseDict");
        const long dimension = dict.integer("dimension");
        const double dp = dict.positiveScalar("dp");
        if (dimension != 2 && dimension != 3) return 0;
        const double spacing = (dict.found("boundarySpacing") ? dict.positiveScalar("boundarySpacing") : 1.0) * dp;
        const Dictionary& domain = dict.subDict("domain");
        const std::vector<double> lo = domain.vector("min", dimension), hi = domain.vector("max", dimension);
        auto lattice = [&](double step) {
            double points = 1;
            for (int d = 0; d < dimension; ++d) points *= std::max(0.0, hi[d] - lo[d]) / step + 2;
            return points;
        };
        auto blocks = [&](const char* group) { return dict.isDict(group) ? dict.subDict(group).keys().size() : 0; };
        return blocks("fluid") * lattice(dp) + (blocks("walls") + blocks("bodies")) * lattice(spacing);
    } catch (const FatalError&) {
        return 0;
    }
}

// The readers of one tutorial dictionary, by name. `pristine` is the undamaged case's particles (the
// decomposition is read against them); `skippedFills` counts the makeCase calls fillBound ruled out.
std::vector<std::pair<std::string, Reader>> readersOf(const std::string& file, const MadeCase& pristine,
                                                      int& skippedFills) {
    const Reader physics = [](const std::string& c) { return physicsValues(readPhysics(c)); };
    const Reader make = [&skippedFills](const std::string& c) -> std::optional<Values> {
        if (!(fillBound(c) <= maxFill)) {
            ++skippedFills;
            return std::nullopt;
        }
        const MadeCase made = makeCase(c, 0);
        Values v = physicsValues(made.parameters);
        for (double rho : made.state.density) v.push_back({"particle density", rho});
        return v;
    };
    // What sphSolve reads of controlDict: its settings and the function objects (each entry read and checked).
    const Reader control = [](const std::string& c) -> std::optional<Values> {
        const Values v = controlValues(readControlDict(c));
        [[maybe_unused]] const FunctionObjectList functions({c, 0, 0, readPhysics(c)}, false);
        return v;
    };
    if (file == "controlDict") return {{"readControlDict and the functions", control}};
    if (file == "sphSchemes") return {{"readPhysics", physics}};
    if (file == "fluidProperties") return {{"readPhysics", physics}, {"makeCase", make}};
    if (file == "sphMakeCaseDict") return {{"makeCase", make}};
    if (file == "sphErrorDict")
        return {{"readSurfaceErrorSettings", [](const std::string& c) { return errorValues(readSurfaceErrorSettings(c)); }}};
    if (file == "sphSurfaceDict")
        return {{"readFreeSurfaceSettings", [](const std::string& c) {
                     const FreeSurfaceSettings s = readFreeSurfaceSettings(c);
                     return Values{{"lambdaSurface", s.lambdaSurface}, {"lambdaInterior", s.lambdaInterior},
                                   {"elevationBinWidth", s.elevationBinWidth}};
                 }}};
    if (file == "decomposeParDict")
        return {{"decompositionFor", [&pristine](const std::string& c) {
                     Values v;
                     for (double cut : decompositionFor(c, pristine.state, pristine.parameters).cuts) v.push_back({"cuts", cut});
                     return v;
                 }}};
    return {};
}

// Valid UTF-8 (RFC 3629: no overlong forms, surrogates or code points above U+10FFFF) without control
// characters other than newlines: what a terminal shows as the message it is.
bool cleanText(const std::string& s) {
    for (std::size_t i = 0; i < s.size();) {
        const unsigned char c = s[i];
        if (c < 0x80) {
            if ((c < 0x20 && c != '\n') || c == 0x7F) return false;
            ++i;
            continue;
        }
        const std::size_t size = c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : c >= 0xC0 ? 2 : 0;
        if (size == 0 || c > 0xF4 || i + size > s.size()) return false;
        unsigned long code = c & (0x7F >> size);
        for (std::size_t k = 1; k < size; ++k) {
            if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) return false;
            code = code << 6 | (static_cast<unsigned char>(s[i + k]) & 0x3F);
        }
        const unsigned long smallest[] = {0, 0, 0x80, 0x800, 0x10000};
        if (code < smallest[size] || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return false;
        i += size;
    }
    return true;
}

// Whether the message starts "<a dictionary of the case>:<line>: ", line >= 1.
bool namesFileAndLine(const std::string& message, const std::string& caseDir) {
    for (const char* folder : {"/system/", "/constant/"}) {
        const std::string prefix = caseDir + folder;
        if (message.rfind(prefix, 0) != 0) continue;
        const std::size_t colon = message.find(':', prefix.size());
        if (colon == std::string::npos || colon + 1 >= message.size() || message[colon + 1] == '0') return false;
        const std::size_t end = message.find_first_not_of("0123456789", colon + 1);
        return end > colon + 1 && end != std::string::npos && message.compare(end, 2, ": ") == 0;
    }
    return false;
}

// Whether the message is "<path>: keyword 'k'..." for a keyword k the file at `path` (parsed from `text`)
// lacks at its top level: a missing keyword has no line to point at.
bool namesMissingKeyword(const std::string& message, const std::string& path, const std::string& text) {
    const std::string prefix = path + ": keyword '";
    if (message.rfind(prefix, 0) != 0) return false;
    const std::size_t end = message.find('\'', prefix.size());
    if (end == std::string::npos) return false;
    try {
        return !Dictionary::parse(text, path).found(message.substr(prefix.size(), end - prefix.size()));
    } catch (const FatalError&) {
        return false;  // then the reader should have reported the syntax error, with its line
    }
}

// Findings by kind, with how often each happened and its first case.
struct Findings {
    struct Seen {
        int count = 0;
        std::string example;
    };
    std::map<std::string, Seen> seen;
    void add(const std::string& finding, const std::string& example) {
        Seen& s = seen[finding];
        if (s.count++ == 0) s.example = example;
    }
};

struct Tally {
    int mutations = 0, rejected = 0, accepted = 0, skippedFills = 0;
};

// Reads the damaged file (`file` at `path` in caseDir, damaged by m) with each of its readers.
void readDamaged(const std::string& caseDir, const std::string& file, const std::string& path,
                 const sphtest::Mutation& m, const std::vector<std::pair<std::string, Reader>>& readers,
                 sphtest::Watchdog& watchdog, Findings& findings, Tally& tally) {
    for (const auto& [name, read] : readers) {
        const std::string example = name + " of " + path + ": " + m.description;
        watchdog.begin(example);
        try {
            if (const std::optional<Values> values = read(caseDir)) {
                ++tally.accepted;
                std::set<std::string> nonFinite;
                for (const auto& [value, v] : *values)
                    if (!std::isfinite(v)) nonFinite.insert(value);
                for (const std::string& value : nonFinite) findings.add(file + ": accepted a non-finite " + value, example);
                if (m.kind == sphtest::Mutation::secondWord)
                    findings.add(file + ": accepted a second value in '" + m.keyword + "'", example);
            }
        } catch (const FatalError& e) {
            ++tally.rejected;
            const std::string message = e.what();
            const std::string said = example + "\n    message: " + sphtest::escaped(message);
            if (!cleanText(message)) findings.add(file + ": a message that is not clean UTF-8 text", said);
            else if (!namesFileAndLine(message, caseDir) && !namesMissingKeyword(message, path, m.text))
                findings.add(file + ": a rejection without 'file:line: '", said);
        } catch (const std::exception& e) {
            findings.add(file + ": threw " + typeid(e).name() + ", not sph::FatalError", example + ": " + sphtest::escaped(e.what()));
        } catch (...) {
            findings.add(file + ": threw something that is not a std::exception", example);
        }
        watchdog.end();
    }
}

// A stable seed for each dictionary (FNV-1a of its path in tutorials/), so adding a tutorial leaves the
// others' mutations as they were.
std::uint32_t seedOf(const std::string& relativePath) {
    std::uint32_t h = 2166136261u;
    for (unsigned char c : relativePath) h = (h ^ c) * 16777619u;
    return baseSeed ^ h;
}

} // namespace

TEST(DictionaryFuzz, TutorialDictionariesSurviveRandomDamage) {
    const auto start = std::chrono::steady_clock::now();
    std::vector<fs::path> tutorials;
    for (const auto& e : fs::directory_iterator((fs::path(sphtest::sourceDir()) / "tutorials")))
        if (fs::is_directory(e.path() / "system")) tutorials.push_back(e.path());
    std::sort(tutorials.begin(), tutorials.end());
    ASSERT_FALSE(tutorials.empty()) << (fs::path(sphtest::sourceDir()) / "tutorials");

    sphtest::Watchdog watchdog(readLimit);
    Findings findings;
    Tally tally;
    int files = 0;
    for (const fs::path& tutorial : tutorials) {
        const sphtest::TempDir caseDir("dictFuzz");
        std::vector<fs::path> dictionaries;
        for (const char* folder : {"system", "constant"}) {
            fs::create_directories(fs::path(caseDir.path) / folder);
            if (!fs::is_directory(tutorial / folder)) continue;
            for (const auto& e : fs::directory_iterator(tutorial / folder)) {
                if (e.path().filename() == "particleProperties") continue;  // sphMakeCase's output, made below
                if (e.is_directory()) {   // constant/geometry: surfaces the case reads, not dictionaries
                    fs::copy(e.path(), fs::path(caseDir.path) / folder / e.path().filename(), fs::copy_options::recursive);
                    continue;
                }
                fs::copy_file(e.path(), fs::path(caseDir.path) / folder / e.path().filename());
                dictionaries.push_back(fs::path(folder) / e.path().filename());
            }
        }
        std::sort(dictionaries.begin(), dictionaries.end());
        // The undamaged case must read (else every rejection below would be the tutorial's own fault), and
        // readPhysics needs its particleProperties.
        const MadeCase pristine = makeCase(caseDir.path, 0);
        writeParticleProperties(caseDir.path, pristine.parameters, pristine.state);
        for (const fs::path& dictionary : dictionaries) {
            const std::string file = dictionary.filename().string();
            const std::string path = caseDir.path + "/" + dictionary.string();
            const std::string relative = tutorial.filename().string() + "/" + dictionary.string();
            const auto readers = readersOf(file, pristine, tally.skippedFills);
            if (readers.empty()) {
                ADD_FAILURE() << "no reader for tutorials/" << relative << ": add it to readersOf";
                continue;
            }
            for (const auto& [name, read] : readers)
                EXPECT_NO_THROW(read(caseDir.path)) << name << " of the undamaged tutorials/" << relative;
            const std::string original = sphtest::readFile(path);
            sphtest::DictionaryMutator mutator(original, seedOf(relative));
            for (int k = 0; k < mutationsPerFile; ++k) {
                const sphtest::Mutation m = mutator.next();
                sphtest::writeFile(path, m.text);
                readDamaged(caseDir.path, file, path, m, readers, watchdog, findings, tally);
                ++tally.mutations;
            }
            sphtest::writeFile(path, original);
            ++files;
        }
    }

    for (const auto& [finding, seen] : findings.seen) {
        const std::string report = finding + " (" + std::to_string(seen.count) + " times), first: " + seen.example;
        if (allowList.count(finding)) std::cout << "[ allowed  ] " << report << "\n";
        else ADD_FAILURE() << report;
    }
    for (const std::string& allowed : allowList)
        EXPECT_TRUE(findings.seen.count(allowed)) << "allow-listed but no longer found (mended? remove it): " << allowed;
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << "[ fuzz     ] " << tally.mutations << " mutations of " << files << " dictionaries: " << tally.rejected
              << " reads rejected, " << tally.accepted << " accepted, " << tally.skippedFills
              << " makeCase fills skipped (bound > " << maxFill << " particles), " << seconds << " s\n";
    EXPECT_GT(tally.rejected, 0);
    EXPECT_GT(tally.accepted, 0);
}
