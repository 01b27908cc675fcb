// sphError's solution referenceRun: one run's free surface against a reference run's at the same
// times, the reference's profile binned by its dp and interpolated, each run's elevations from its own
// still water, and every bad input rejected with the file, line and keyword.
#include <gtest/gtest.h>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include "TestSupport.H"
#include "caseio/CaseSettings.H"
#include "core/FatalError.H"
#include "post/ReferenceRun.H"
#include "post/SurfaceError.H"

namespace fs = std::filesystem;
using namespace sphtest;

TEST(ReferenceRun, ProfileKeepsTheHighestSamplePerBinAndInterpolatesBetweenCentres) {
    // Bins of 0.01 from x = 0: bin 0 holds two samples, bin 2 none.
    const sph::ReferenceProfile profile({{0.004, 0.01}, {0.006, 0.02}, {0.017, 0.04}, {0.031, 0.0}}, 0.01);
    EXPECT_FALSE(profile.covers(0.004));
    EXPECT_TRUE(profile.covers(0.005));
    EXPECT_TRUE(profile.covers(0.035));
    EXPECT_FALSE(profile.covers(0.036));
    EXPECT_NEAR(profile.elevation(0.005), 0.02, 1e-15);
    EXPECT_NEAR(profile.elevation(0.010), 0.03, 1e-15);
    EXPECT_NEAR(profile.elevation(0.025), 0.02, 1e-15);  // across the empty bin, from 0.04 at 0.015 to 0 at 0.035
    EXPECT_NEAR(profile.elevation(0.035), 0.0, 1e-15);
    EXPECT_FALSE(sph::ReferenceProfile({}, 0.01).covers(0));
}

namespace {

sph::SolitaryWave wave(double depth) {
    sph::SolitaryWave w;
    w.depth = depth;
    w.amplitude = 0.03;
    w.crest = 0.2;
    return w;
}

std::string referenceDict(const std::string& coeffs, const std::string& plotTimes = "(0)") {
    return "FoamFile { format ascii; class dictionary; location \"system\"; object sphErrorDict; }\n"
           "solution referenceRun;\nplotTimes " + plotTimes + ";\nreferenceRunCoeffs\n{\n" + coeffs + "}\n";
}

std::string coeffs(const std::string& reference, const std::string& extra = "") {
    return "    case \"" + reference + "\";\n    window (0 0.4);\n    startTime 0;\n    surface particles;\n" + extra;
}

double stillWaterLevel(const std::string& caseDir) { return sph::readPhysics(caseDir).stillWaterLevel; }

// sphSurface's surface.csv of time 0: the upward-facing particles at `surface` (elevations above the
// case's own still water), and a row facing down at the bottom that must be ignored.
void writeSurface(const std::string& caseDir, const std::vector<sph::ElevationSample>& surface) {
    std::ostringstream csv;
    csv.precision(17);
    csv << "x,y,nx,ny,lambda\n";
    for (const sph::ElevationSample& e : surface)
        csv << e.x << "," << stillWaterLevel(caseDir) + e.eta << ",0,1,0.5\n" << e.x << ",0.01,0,-1,0.5\n";
    writeFile(caseDir + "/postProcessing/sphSurface/0/surface.csv", csv.str());
}

// Two made 2D tanks (time 0) of different dp and depth: this run (dp 0.02) and the reference "fine"
// (dp 0.01) whose surface is a solitary wave sampled at its bin centres (k + 1/2) dp.
struct TwoRuns {
    TempDir dir{"reference"};
    std::string run = dir.path + "/run", fine = dir.path + "/fine";
    std::vector<sph::ElevationSample> reference;
    TwoRuns() {
        writeTankCase(run, 0.02, 0.4, 0.2);
        writeTankCase(fine, 0.01, 0.4, 0.22);
        EXPECT_EQ(runApp("sphMakeCase", "-case " + run).exitCode, 0);
        EXPECT_EQ(runApp("sphMakeCase", "-case " + fine).exitCode, 0);
        const sph::SolitaryWave w = wave(sph::readPhysics(fine).stillWaterDepth);
        for (int k = 0; k < 40; ++k) reference.push_back({0.01 * (k + 0.5), w.elevation(0.01 * (k + 0.5))});
        writeSurface(fine, reference);
    }
};

// error.csv's one row: the error and the number of samples.
std::pair<double, int> errorRow(const std::string& caseDir) {
    std::istringstream csv(readFile(caseDir + "/postProcessing/sphError/error.csv"));
    std::string header, row;
    std::getline(csv, header);
    std::getline(csv, row);
    EXPECT_EQ(header, "time,error_percent,samples,reference_case");
    const std::size_t error = row.find(',') + 1, samples = row.find(',', error) + 1;
    return {std::atof(row.c_str() + error), std::atoi(row.c_str() + samples)};
}

} // namespace

TEST(ReferenceRun, RunAgainstItselfIsZero) {
    TwoRuns r;
    writeFile(r.fine + "/system/sphErrorDict", referenceDict(coeffs(".")));
    const RunResult out = runApp("sphError", "-case " + r.fine);
    ASSERT_EQ(out.exitCode, 0) << out.output;
    EXPECT_NE(out.output.find("Mean relative error = 0 %"), std::string::npos) << out.output;
    EXPECT_EQ(errorRow(r.fine), std::make_pair(0.0, 40));
    const std::string outDir = r.fine + "/postProcessing/sphError/";
    EXPECT_EQ(readFile(outDir + "profile_0.csv").rfind("x,detected_elevation,reference_elevation\n", 0), 0u);
    EXPECT_GT(fs::file_size(outDir + "profile_0.png"), 1000u);
}

TEST(ReferenceRun, RaisedSurfaceGivesEq15OfTheRise) {
    TwoRuns r;
    // This run: every other reference centre, raised by 2 mm above ITS still water; a lower particle in
    // each reference bin (the highest per bin counts), and two samples outside the reference's centres.
    const double rise = 0.002;
    std::vector<sph::ElevationSample> surface = {{0.0, 0.05}, {0.399, 0.05}};
    double sumReference = 0;
    int compared = 0;
    for (std::size_t k = 1; k < r.reference.size(); k += 2) {
        surface.push_back({r.reference[k].x, r.reference[k].eta + rise});
        sumReference += std::abs(r.reference[k].eta);
        ++compared;
    }
    writeSurface(r.run, surface);
    std::vector<sph::ElevationSample> fineWithLower = r.reference;
    for (const sph::ElevationSample& e : r.reference) fineWithLower.push_back({e.x + 0.002, e.eta - 0.01});
    writeSurface(r.fine, fineWithLower);

    writeFile(r.run + "/system/sphErrorDict", referenceDict(coeffs("../fine")));
    const RunResult out = runApp("sphError", "-case " + r.run);
    ASSERT_EQ(out.exitCode, 0) << out.output;
    EXPECT_NE(out.output.find("against ../fine"), std::string::npos) << out.output;
    const auto [error, samples] = errorRow(r.run);
    EXPECT_EQ(samples, compared);
    EXPECT_NEAR(error, 100 * compared * rise / sumReference, 1e-6);
    EXPECT_NE(readFile(r.run + "/postProcessing/sphError/error.csv").find(",../fine\n"), std::string::npos);
}

TEST(ReferenceRun, CrestWindowIsAroundTheReferencesCrest) {
    TwoRuns r;
    const double rise = 0.002;
    std::vector<sph::ElevationSample> surface;
    for (const sph::ElevationSample& e : r.reference) surface.push_back({e.x, e.eta + rise});
    writeSurface(r.run, surface);
    // 0.1 / k is about 0.07 m here: the crest region of the 0.4 m window.
    writeFile(r.run + "/system/sphErrorDict", referenceDict(coeffs("../fine", "    crestWindow 0.1;\n")));
    ASSERT_EQ(runApp("sphError", "-case " + r.run).exitCode, 0);

    // x_c and k of the wave fitted to the reference's samples, with the reference's still-water depth.
    const sph::SolitaryWave fit = sph::fitSolitaryWave(sph::readSurfaceErrorSettings(r.run).wave, 0, r.reference);
    double sumReference = 0;
    int compared = 0;
    for (const sph::ElevationSample& e : r.reference)
        if (std::abs(e.x - fit.crest) <= 0.1 / fit.inverseLength()) {
            sumReference += std::abs(e.eta);
            ++compared;
        }
    const auto [error, samples] = errorRow(r.run);
    EXPECT_EQ(samples, compared);
    EXPECT_LT(compared, 40);
    EXPECT_NEAR(error, 100 * compared * rise / sumReference, 1e-6);
}

TEST(ReferenceRun, DictionaryParse) {
    TwoRuns r;
    writeFile(r.run + "/system/sphErrorDict",
              referenceDict("    case \"../fine\";\n    window (0.05 0.35);\n    startTime 0.5;\n"
                            "    surface elevation;\n    crestWindow 2;\n"));
    const sph::PhysicsParameters fine = sph::readPhysics(r.fine);
    sph::SurfaceErrorSettings s = sph::readSurfaceErrorSettings(r.run);
    EXPECT_EQ(s.solution, "referenceRun");
    EXPECT_EQ(s.reference.folder, r.fine);
    EXPECT_EQ(s.reference.name, "../fine");
    EXPECT_EQ(s.reference.line, 6);
    EXPECT_DOUBLE_EQ(s.reference.dp, 0.01);
    EXPECT_DOUBLE_EQ(s.reference.stillWaterLevel, fine.stillWaterLevel);
    EXPECT_DOUBLE_EQ(s.stillWaterLevel, stillWaterLevel(r.run));
    EXPECT_DOUBLE_EQ(s.wave.depth, fine.stillWaterDepth);  // the wave fitted to the reference
    EXPECT_TRUE(s.wave.fitAmplitude);
    EXPECT_EQ(s.wave.crest, sph::SolitaryWaveModel::Crest::fit);
    EXPECT_EQ(s.window[0], 0.05);
    EXPECT_EQ(s.window[1], 0.35);
    EXPECT_EQ(s.startTime, 0.5);
    EXPECT_EQ(s.surface, "elevation");
    EXPECT_EQ(s.crestWindow, 2);
    EXPECT_EQ(s.heightOffset, 0);

    // An absolute folder, and no crestWindow: the whole window.
    writeFile(r.run + "/system/sphErrorDict", referenceDict(coeffs(r.fine + "/")));
    s = sph::readSurfaceErrorSettings(r.run);
    EXPECT_EQ(s.reference.folder, r.fine);
    EXPECT_EQ(s.crestWindow, 0);
    EXPECT_EQ(s.surface, "particles");
}

TEST(ReferenceRun, SphErrorRejectsBadInput) {
    TwoRuns r;
    writeSurface(r.run, r.reference);
    const std::string dict = r.run + "/system/sphErrorDict";
    const std::string line = dict + ":6:";  // the line of the keyword case
    writeFile(dict, referenceDict(coeffs("../coarse")));
    expectRejected(runApp("sphError", "-case " + r.run),
                   {line, "keyword 'case'", r.dir.path + "/coarse", "does not exist"});
    writeFile(dict, referenceDict(coeffs("../fine", "    heightOffset 0.001;\n")));
    expectRejected(runApp("sphError", "-case " + r.run), {dict + ":", "unknown keyword 'heightOffset'"});

    const std::string damBreak = r.dir.path + "/damBreak3D";
    copyTutorial("damBreak3D", damBreak, 0.1, 0.05);
    ASSERT_EQ(runApp("sphMakeCase", "-case " + damBreak + " -dp 0.1").exitCode, 0);
    writeFile(dict, referenceDict(coeffs("../damBreak3D")));
    expectRejected(runApp("sphError", "-case " + r.run), {line, "keyword 'case'", damBreak, "is 3D", "this case 2D"});

    writeFile(dict, referenceDict(coeffs("../fine")));
    fs::remove_all(r.fine + "/postProcessing/sphSurface/0");
    expectRejected(runApp("sphError", "-case " + r.run),
                   {line, "keyword 'case'", "no sphSurface output at the compared time 0",
                    r.fine + "/postProcessing/sphSurface/0"});
    EXPECT_FALSE(fs::exists(r.run + "/postProcessing/sphError/error.csv"));

    // A 3D case compared with a reference: referenceRun is 2D only.
    writeFile(damBreak + "/system/sphErrorDict", referenceDict(coeffs("../fine")));
    expectRejected(runApp("sphError", "-case " + damBreak), {"sphErrorDict", "keyword 'solution'", "referenceRun", "3D"});
}
