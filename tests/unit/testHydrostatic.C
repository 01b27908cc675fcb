// sphError's solution hydrostatic: the fluid particles' pressure against still water's, exact for the
// made (hydrostatic) initial state in 2D and 3D, the error Eq. 15's form gives for a known offset of
// the level, and bad input rejected with the file, line and keyword.
#include <gtest/gtest.h>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include "TestSupport.H"
#include "caseio/CaseSettings.H"
#include "caseio/StateFile.H"

namespace fs = std::filesystem;
using namespace sphtest;

namespace {

std::string hydrostaticDict(const std::string& coeffs) {
    return "FoamFile { format ascii; class dictionary; location \"system\"; object sphErrorDict; }\n"
           "solution hydrostatic;\nplotTimes (0);\nwritePlots off;\nhydrostaticCoeffs\n{\n" + coeffs + "}\n";
}

// error_percent of the first row of error.csv.
double firstError(const std::string& caseDir) {
    std::istringstream csv(readFile(caseDir + "/postProcessing/sphError/error.csv"));
    std::string header, row;
    std::getline(csv, header);
    std::getline(csv, row);
    EXPECT_EQ(header, "time,error_percent,samples,level,level_source");
    return std::stod(row.substr(row.find(',') + 1));
}

} // namespace

TEST(Hydrostatic, MadeTankIsStillWaterAndAnOffsetLevelGivesItsRelativeError) {
    TempDir dir("hydrostatic");
    const std::string c = dir.path + "/tank";
    writeTankCase(c, 0.02, 0.4, 0.2);
    ASSERT_EQ(runApp("sphMakeCase", "-case " + c).exitCode, 0);
    writeFile(c + "/system/sphErrorDict", hydrostaticDict("    level case;\n    window (0 0.4);\n    startTime 0;\n"));
    const RunResult out = runApp("sphError", "-case " + c);
    ASSERT_EQ(out.exitCode, 0) << out.output;
    EXPECT_LT(firstError(c), 1e-9);   // sphMakeCase sets each density from the hydrostatic pressure
    EXPECT_TRUE(fs::exists(c + "/postProcessing/sphError/profile_0.csv"));

    // A level 1 cm higher adds rho0 g 0.01 to every analytic pressure: Eq. 15's form gives
    // 0.01 / mean(level + 0.01 - height) (chi = 0 here) over the particles' heights.
    const sph::PhysicsParameters p = sph::readPhysics(c);
    ASSERT_EQ(p.chi, 0.0);
    const sph::CaseState s = sph::readStateFile(c + "/0/" + sph::stateFileName);
    double depthSum = 0;
    for (std::size_t i = 0; i < s.fluidCount(); ++i) depthSum += p.stillWaterLevel + 0.01 - s.position[1][i];
    const double expected = 100 * 0.01 / (depthSum / s.fluidCount());
    std::ostringstream level;
    level.precision(17);
    level << "    level " << p.stillWaterLevel + 0.01 << ";\n    window (0 0.4);\n    startTime 0;\n";
    writeFile(c + "/system/sphErrorDict", hydrostaticDict(level.str()));
    ASSERT_EQ(runApp("sphError", "-case " + c).exitCode, 0);
    EXPECT_NEAR(firstError(c), expected, 1e-6 * expected);

    // Fitted, the level comes back to the made one (every particle implies it) and the error to zero.
    writeFile(c + "/system/sphErrorDict", hydrostaticDict("    level fit;\n    window (0 0.4);\n    startTime 0;\n"));
    ASSERT_EQ(runApp("sphError", "-case " + c).exitCode, 0);
    EXPECT_LT(firstError(c), 1e-9);
    const std::string csv = readFile(c + "/postProcessing/sphError/error.csv");
    const std::string row = csv.substr(csv.find('\n') + 1);
    const std::size_t levelAt = row.find(',', row.find(',', row.find(',') + 1) + 1) + 1;
    EXPECT_NEAR(std::stod(row.substr(levelAt)), p.stillWaterLevel, 1e-9);
    EXPECT_NE(row.find(",fitted"), std::string::npos);
}

TEST(Hydrostatic, WorksIn3D) {
    TempDir dir("hydrostatic3d");
    const std::string c = dir.path + "/damBreak";
    copyTutorial("damBreak3D", c, 0.01, 0.01);
    ASSERT_EQ(runApp("sphMakeCase", "-case " + c + " -dp 0.04").exitCode, 0);
    writeFile(c + "/system/sphErrorDict", hydrostaticDict("    level case;\n    window (-10 10);\n    startTime 0;\n"));
    const RunResult out = runApp("sphError", "-case " + c);
    ASSERT_EQ(out.exitCode, 0) << out.output;
    EXPECT_LT(firstError(c), 1e-9);   // one water block: hydrostatic from its top
}

TEST(Hydrostatic, RejectsBadCoefficients) {
    TempDir dir("hydrostaticBad");
    const std::string c = dir.path + "/tank";
    writeTankCase(c, 0.02, 0.4, 0.2);
    ASSERT_EQ(runApp("sphMakeCase", "-case " + c).exitCode, 0);
    const std::string dict = c + "/system/sphErrorDict";
    writeFile(dict, hydrostaticDict("    level case;\n    window (0 0.4);\n    startTime 0;\n    crestWindow 2;\n"));
    expectRejected(runApp("sphError", "-case " + c), {dict + ":", "unknown keyword 'crestWindow'"});
    writeFile(dict, hydrostaticDict("    level surface;\n    window (0 0.4);\n    startTime 0;\n"));
    expectRejected(runApp("sphError", "-case " + c), {dict + ":", "level"});
    writeFile(dict, hydrostaticDict("    level case;\n    window (0.5 0.6);\n    startTime 0;\n"));
    expectRejected(runApp("sphError", "-case " + c), {"time 0", "no fluid particles in the window", dict});
    EXPECT_FALSE(fs::exists(c + "/postProcessing/sphError/error.csv"));
}
