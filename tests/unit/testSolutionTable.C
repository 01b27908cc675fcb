// sphError's kinds of solution come from one run-time selection table (post/SurfaceError.H): each kind
// registers itself from its own file, and what sphErrorDict may name (solution, <name>Coeffs and their
// keywords) is read from the table, so the messages list exactly the registered kinds.
#include <gtest/gtest.h>
#include <algorithm>
#include <string>
#include <vector>
#include "TestSupport.H"
#include "core/FatalError.H"
#include "post/SurfaceError.H"

using namespace sphtest;

namespace {

const std::string header = "FoamFile { format ascii; class dictionary; location \"system\"; object sphErrorDict; }\n";

// The FatalError message readSurfaceErrorSettings throws for the case, or "" when it accepts it.
std::string rejection(const std::string& caseDir) {
    try {
        sph::readSurfaceErrorSettings(caseDir);
    } catch (const sph::FatalError& e) {
        return e.what();
    }
    return "";
}

void expectMentions(const std::string& message, const std::vector<std::string>& mentions) {
    ASSERT_FALSE(message.empty()) << "accepted";
    for (const std::string& m : mentions) EXPECT_NE(message.find(m), std::string::npos) << m << " in: " << message;
}

} // namespace

TEST(SolutionTable, HoldsEveryKind) {
    const std::vector<std::string> names = sph::SolutionTable::names();
    for (const char* kind : {"solitaryWave", "referenceRun", "hydrostatic"})
        EXPECT_NE(std::find(names.begin(), names.end(), kind), names.end()) << kind << " is not registered";
}

TEST(SolutionTable, UnknownSolutionIsRejectedNamingFileLineAndEveryKind) {
    TempDir dir("unknownSolution");
    const std::string dict = dir.path + "/system/sphErrorDict";
    writeFile(dict, header + "plotTimes ();\nsolution cnoidalWave;\n");
    std::vector<std::string> mentions = {dict + ":3:", "keyword 'solution'", "cnoidalWave"};
    for (const std::string& name : sph::SolutionTable::names()) mentions.push_back(name);
    expectMentions(rejection(dir.path), mentions);
}

TEST(SolutionTable, EveryKindHasItsCoeffsAndChecksTheirKeywords) {
    TempDir dir("solutionCoeffs");
    writeTankCase(dir.path);
    ASSERT_EQ(runApp("sphMakeCase", "-case " + dir.path).exitCode, 0);
    const std::string dict = dir.path + "/system/sphErrorDict";
    // An unknown sub-dictionary: the valid keywords are every kind's <name>Coeffs.
    writeFile(dict, header + "solution hydrostatic;\nplotTimes ();\ncnoidalWaveCoeffs { }\n");
    std::vector<std::string> coeffs = {dict + ":4:", "unknown keyword 'cnoidalWaveCoeffs'"};
    for (const std::string& name : sph::SolutionTable::names()) coeffs.push_back(name + "Coeffs");
    expectMentions(rejection(dir.path), coeffs);
    // An unknown keyword in a kind's coefficients: the valid ones are those it registered.
    for (const std::string& name : sph::SolutionTable::names()) {
        writeFile(dict, header + "solution " + name + ";\nplotTimes ();\n" + name + "Coeffs\n{\n    celerity 2;\n}\n");
        std::vector<std::string> keys = {dict + ":6:", "unknown keyword 'celerity'", name + "Coeffs"};
        for (const std::string& key : sph::SolutionTable::find(name)->keys) keys.push_back(key);
        expectMentions(rejection(dir.path), keys);
    }
}
