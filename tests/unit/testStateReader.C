// The Python reader of the particle file (etc/python/sphState.py) against StateFile.C: a state that
// sph::writeStateFile wrote with known values reads back the same in Python, in 2D and 3D, float and double;
// a truncated or corrupt file is rejected with an error naming it. The scripts read results through this
// reader, so this is what keeps them in step with the format.
#include <gtest/gtest.h>
#include <cstdlib>
#include <map>
#include <sstream>
#include "TestSupport.H"
#include "caseio/StateFile.H"

using namespace sphtest;

namespace {

using Fields = std::map<std::string, std::vector<double>>;

// The Python the workstation's scripts run (Debian's, with python3-numpy).
RunResult printInPython(const std::string& file) {
    return runCommand("/usr/bin/python3 " + sourceDir() + "/tests/unit/printState.py " + file);
}

// printState.py's lines, "name value value ...", by name.
Fields parse(const std::string& printed) {
    Fields fields;
    std::istringstream lines(printed);
    std::string line, name, value;
    while (std::getline(lines, line)) {
        std::istringstream words(line);
        if (!(words >> name)) continue;
        std::vector<double>& values = fields[name];
        while (words >> value) values.push_back(std::strtod(value.c_str(), nullptr));
    }
    return fields;
}

// A state with a distinct value in every entry, none of them a float exactly (so a float run's rounding shows).
sph::CaseState knownState(int dimension, int precisionBytes, int fluid, int solid, int bodies) {
    sph::CaseState s;
    s.dimension = dimension;
    s.precisionBytes = precisionBytes;
    s.time = 0.05;
    s.previousDeltaT = 1.3e-4;
    s.step = 4321;
    for (int d = 0; d < dimension; ++d)
        for (int i = 0; i < fluid; ++i) {
            s.position[d].push_back(0.1 + d + 0.01 * i);
            s.velocity[d].push_back(-0.3 * (d + 1) + 0.07 * i);
        }
    for (int i = 0; i < fluid; ++i) {
        s.density.push_back(1000.1 + i);
        s.fluidId.push_back(7 * i + 3);
    }
    for (int d = 0; d < dimension; ++d)
        for (int i = 0; i < solid; ++i) {
            s.solidPosition[d].push_back(-0.2 - d + 0.03 * i);
            s.solidNormal[d].push_back(0.6 * (d + 1) - 0.1 * i);
        }
    for (int i = 0; i < solid; ++i) {
        s.solidBody.push_back(bodies && i % 2 == 0 ? i / 2 % bodies : -1);  // fixed walls between body particles
        s.solidId.push_back(100 + i);
        s.solidDepth.push_back(0.0031 * (i + 1));
    }
    for (int b = 0; b < bodies; ++b) s.bodyHeight.push_back(0.35 + 0.1 * b);
    return s;
}

// What the reader must give for s: every field, vectors component after component, a float run's velocity
// and density rounded to float (and held exactly as double).
Fields expectedFields(const sph::CaseState& s) {
    auto stored = [&](std::vector<double> v) {
        if (s.precisionBytes == 4)
            for (double& x : v) x = static_cast<float>(x);
        return v;
    };
    auto components = [&](const std::vector<double> (&v)[3]) {
        std::vector<double> all;
        for (int d = 0; d < s.dimension; ++d) all.insert(all.end(), v[d].begin(), v[d].end());
        return all;
    };
    auto reals = [](const std::vector<int>& v) { return std::vector<double>(v.begin(), v.end()); };
    return {{"dimension", {double(s.dimension)}},
            {"precision", {double(s.precisionBytes)}},
            {"time", {s.time}},
            {"previousDeltaT", {s.previousDeltaT}},
            {"step", {double(s.step)}},
            {"position", components(s.position)},
            {"velocity", stored(components(s.velocity))},
            {"density", stored(s.density)},
            {"fluidId", reals(s.fluidId)},
            {"solidPosition", components(s.solidPosition)},
            {"solidNormal", components(s.solidNormal)},
            {"solidBody", reals(s.solidBody)},
            {"solidId", reals(s.solidId)},
            {"solidDepth", s.solidDepth},
            {"bodyHeight", s.bodyHeight}};
}

} // namespace

TEST(StateReader, PythonReadsWhatStateFileWrote) {
    TempDir dir("stateReader");
    struct Layout { int dimension, precisionBytes, fluid, solid, bodies; };
    for (const Layout layout : {Layout{2, 4, 3, 4, 1}, Layout{2, 8, 3, 2, 0}, Layout{3, 4, 4, 5, 2}, Layout{3, 8, 2, 0, 0}}) {
        SCOPED_TRACE("dimension " + std::to_string(layout.dimension) + ", precision " + std::to_string(layout.precisionBytes));
        const sph::CaseState s =
            knownState(layout.dimension, layout.precisionBytes, layout.fluid, layout.solid, layout.bodies);
        const std::string file = dir.path + "/particles.bin";
        sph::writeStateFile(file, s);
        const RunResult r = printInPython(file);
        ASSERT_EQ(r.exitCode, 0) << r.output;
        const Fields printed = parse(r.output);  // with any warning's lines, which name no field
        for (const auto& [name, values] : expectedFields(s)) {
            ASSERT_TRUE(printed.count(name)) << name << " missing in\n" << r.output;
            EXPECT_EQ(printed.at(name), values) << name;
        }
    }
}

TEST(StateReader, PythonRejectsTruncatedOrCorruptFiles) {
    TempDir dir("stateReaderBad");
    const std::string file = dir.path + "/particles.bin";
    sph::writeStateFile(file, knownState(2, 4, 5, 3, 1));
    const std::string good = readFile(file);
    struct Damage { std::string what, bytes, message; };
    std::string flipped = good, badMagic = good, moreFluid = good;
    flipped[good.size() - 10] ^= 1;
    badMagic[0] = 'X';
    moreFluid[24] += 1;  // the header's fluid count (after the magic and four 32-bit fields)
    for (const Damage& d : {Damage{"truncated", good.substr(0, good.size() - 4), "particle file is truncated: "},
                            Damage{"one bit flipped", flipped, "particle file is corrupt (checksum mismatch)"},
                            Damage{"not a state file", badMagic, "not a particle file"},
                            Damage{"counts changed", moreFluid, "corrupt particle file header (payload size"}}) {
        SCOPED_TRACE(d.what);
        writeFile(file, d.bytes);
        const RunResult r = printInPython(file);
        EXPECT_NE(r.exitCode, 0) << r.output;
        EXPECT_NE(r.output.find(file + ": " + d.message), std::string::npos) << r.output;
    }
}
