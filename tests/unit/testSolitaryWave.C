// The solitary wave of seed Eq. 13 and the third-order wave (Grimshaw 1971 / Fenton 1972), their fit to
// samples, the relative error of seed Eq. 15, and sphError end to end on a synthetic detected surface, with
// every bad input rejected clearly.
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <sstream>
#include <utility>
#include "TestSupport.H"
#include "core/FatalError.H"
#include "post/SolitaryWave.H"
#include "post/SurfaceError.H"

namespace fs = std::filesystem;
using namespace sphtest;

namespace {

using Theory = sph::SolitaryWaveTheory;

sph::SolitaryWave wave(double a, double xc, double d = 0.21, Theory theory = Theory::firstOrder) {
    sph::SolitaryWave w;
    w.depth = d;
    w.amplitude = a;
    w.crest = xc;
    w.gravity = 9.81;
    w.theory = theory;
    return w;
}

// Samples of w every dx over [x0, x1] with Gaussian noise of `noise` m (fixed seed).
std::vector<sph::ElevationSample> sample(const sph::SolitaryWave& w, double x0, double x1, double dx, double noise) {
    std::mt19937 rng(42);
    std::normal_distribution<double> gauss(0, noise);
    std::vector<sph::ElevationSample> s;
    for (double x = x0; x <= x1; x += dx) s.push_back({x, w.elevation(x) + (noise > 0 ? gauss(rng) : 0)});
    return s;
}

sph::SolitaryWaveModel model(double d = 0.21, Theory theory = Theory::firstOrder) {
    sph::SolitaryWaveModel m;
    m.depth = d;
    m.gravity = 9.81;
    m.theory = theory;
    return m;
}

// The largest |H_third - H_first| over |x - x_c| <= 10/k (Eq. 13's k) for amplitude eps d.
double largestDifferenceFromEq13(double eps, double d = 0.21) {
    const sph::SolitaryWave first = wave(eps * d, 0, d), third = wave(eps * d, 0, d, Theory::thirdOrder);
    const double length = 1 / first.inverseLength();
    double largest = 0;
    for (double x = -10 * length; x <= 10 * length; x += 0.005 * length)
        largest = std::max(largest, std::abs(third.elevation(x) - first.elevation(x)));
    return largest;
}

} // namespace

TEST(SolitaryWave, ProfileAndSpeedAreSeedEq13) {
    const sph::SolitaryWave w = wave(0.07, 1.5);
    EXPECT_DOUBLE_EQ(w.elevation(1.5), 0.07);
    EXPECT_NEAR(w.elevation(1.2), w.elevation(1.8), 1e-15);
    const double k = std::sqrt(3 * 0.07 / (4 * 0.21 * 0.21 * 0.21));
    EXPECT_NEAR(w.elevation(1.5 + 1 / k), 0.07 / std::pow(std::cosh(1.0), 2), 1e-15);
    EXPECT_DOUBLE_EQ(w.speed(), std::sqrt(9.81 * 0.28));
}

TEST(SolitaryWave, ThirdOrderCrestIsTheAmplitudeAndTheProfileSymmetric) {
    const sph::SolitaryWave w = wave(0.07, 1.5, 0.21, Theory::thirdOrder);
    EXPECT_NEAR(w.elevation(1.5), 0.07, 1e-15);
    for (double dx = 0.01; dx < 3; dx += 0.01) {
        EXPECT_NEAR(w.elevation(1.5 - dx), w.elevation(1.5 + dx), 1e-15) << dx;
        EXPECT_LT(w.elevation(1.5 + dx), 0.07) << dx;  // the crest is the highest point
        EXPECT_GE(w.elevation(1.5 + dx), 0.0) << dx;
    }
    // Not Eq. 13 at this eps = 1/3: wider on the flanks (NOTES.md: its best sech^2 is 7 % wider).
    const double k = std::sqrt(3 * 0.07 / (4 * 0.21 * 0.21 * 0.21));
    EXPECT_GT(w.elevation(1.5 + 1 / k) - wave(0.07, 1.5).elevation(1.5 + 1 / k), 0.02 * 0.07);
    EXPECT_NEAR(w.speed(), std::sqrt(9.81 * 0.21 * (1 + 1.0 / 3 - 1.0 / 180 - 3.0 / 70 / 27)), 1e-12);
}

TEST(SolitaryWave, ThirdOrderIsCloseToTheExactSolitaryWave) {
    // The exact (Euler) solitary wave of eps = 0.2, computed independently by Petviashvili iterations of
    // the Babenko equation (Clamond & Dutykh's method, 8192 modes): eta/d at x/d = 1, 2, 3, 4 from the
    // crest, and the Froude number c / sqrt(g d).
    const double d = 1, eps = 0.2;
    const double x[] = {1, 2, 3, 4}, exact[] = {0.174341, 0.120687, 0.072035, 0.039539};
    const sph::SolitaryWave third = wave(eps * d, 0, d, Theory::thirdOrder), first = wave(eps * d, 0, d);
    for (int i = 0; i < 4; ++i) {
        EXPECT_NEAR(third.elevation(x[i]), exact[i], 3e-4) << x[i];
        EXPECT_GT(std::abs(first.elevation(x[i]) - exact[i]), 1.5e-3) << x[i];  // Eq. 13 is 5-20 times further off
    }
    EXPECT_NEAR(third.speed() / std::sqrt(9.81 * d), 1.094345, 1e-4);
    EXPECT_GT(first.speed() / std::sqrt(9.81 * d) - 1.094345, 1e-3);
}

TEST(SolitaryWave, ThirdOrderReducesToEq13ForSmallAmplitude) {
    // The difference from Eq. 13 is O(eps^2) d: halving eps quarters it.
    for (double eps : {0.004, 0.002, 0.001}) {
        const double difference = largestDifferenceFromEq13(eps);
        EXPECT_LT(difference, 0.21 * eps * eps) << eps;
        EXPECT_NEAR(difference / largestDifferenceFromEq13(eps / 2), 4.0, 0.1) << eps;
        const sph::SolitaryWave first = wave(eps * 0.21, 0), third = wave(eps * 0.21, 0, 0.21, Theory::thirdOrder);
        EXPECT_NEAR(third.speed() * third.speed(), first.speed() * first.speed(), 9.81 * 0.21 * eps * eps / 19) << eps;
    }
}

TEST(SolitaryWave, ThirdOrderFitRecoversItsWaveAndMovesAtItsSpeed) {
    const sph::SolitaryWave truth = wave(0.065, 1.63, 0.21, Theory::thirdOrder);
    const auto samples = sample(truth, 0.5, 3.9, 0.01, 0);
    const sph::SolitaryWave fit = sph::fitSolitaryWave(model(0.21, Theory::thirdOrder), 1.0, samples);
    EXPECT_EQ(fit.theory, Theory::thirdOrder);
    EXPECT_NEAR(fit.amplitude, 0.065, 1e-9);
    EXPECT_NEAR(fit.crest, 1.63, 1e-9);
    // Eq. 13 fitted to the same samples misses them: the theory is what is fitted.
    const sph::SolitaryWave eq13 = sph::fitSolitaryWave(model(), 1.0, samples);
    EXPECT_GT(std::abs(eq13.amplitude - 0.065), 1e-4);

    // Crest given as x0 + c t with the third-order c of the fitted amplitude (Eq. 13's c is 0.23 % faster:
    // 2.6 mm further at t = 0.7 s).
    sph::SolitaryWaveModel moving = model(0.21, Theory::thirdOrder);
    moving.crest = sph::SolitaryWaveModel::Crest::moving;
    moving.crestOrigin = 1.63 - truth.speed() * 0.7;
    const sph::SolitaryWave movingFit = sph::fitSolitaryWave(moving, 0.7, samples);
    EXPECT_NEAR(movingFit.amplitude, 0.065, 1e-8);
    EXPECT_NEAR(movingFit.crest, 1.63, 1e-8);
    EXPECT_NEAR(moving.crestAt(0.7, 0.065), 1.63, 1e-12);
    moving.theory = Theory::firstOrder;
    EXPECT_GT(moving.crestAt(0.7, 0.065) - 1.63, 2e-3);
}

TEST(SolitaryWave, FitRecoversAmplitudeAndCrestFromNoisySamples) {
    const sph::SolitaryWave truth = wave(0.075, 1.63);
    const auto samples = sample(truth, 0.5, 3.9, 0.01, 0.002);
    const sph::SolitaryWave fit = sph::fitSolitaryWave(model(), 1.0, samples);
    EXPECT_NEAR(fit.amplitude, 0.075, 1e-3);
    EXPECT_NEAR(fit.crest, 1.63, 5e-3);
    // With a spike far from the wave (a splash) the crest scan still starts at the wave.
    auto splashed = sample(truth, 0.5, 3.9, 0.01, 0);
    splashed.push_back({3.5, 0.09});
    EXPECT_NEAR(sph::fitSolitaryWave(model(), 1.0, splashed).crest, 1.63, 5e-3);
}

TEST(SolitaryWave, GivenParametersAreKeptOrMoveAtTheWaveSpeed) {
    const sph::SolitaryWave truth = wave(0.06, 2.0);
    const auto samples = sample(truth, 0.5, 3.9, 0.01, 0.001);
    sph::SolitaryWaveModel m = model();
    m.fitAmplitude = false;
    m.amplitude = 0.05;
    sph::SolitaryWave fit = sph::fitSolitaryWave(m, 1.0, samples);
    EXPECT_EQ(fit.amplitude, 0.05);
    EXPECT_NEAR(fit.crest, 2.0, 5e-3);

    // Crest given as x0 + c t with c = sqrt(g (d + a)) of the fitted amplitude.
    m = model();
    m.crest = sph::SolitaryWaveModel::Crest::moving;
    m.crestOrigin = 2.0 - truth.speed() * 0.8;
    fit = sph::fitSolitaryWave(m, 0.8, samples);
    EXPECT_NEAR(fit.amplitude, 0.06, 1e-3);
    EXPECT_NEAR(fit.crest, 2.0, 2e-3);

    // Crest from a table, linear between entries; outside it is an error.
    m.crest = sph::SolitaryWaveModel::Crest::table;
    m.crestTable = {{0.5, 1.0}, {1.5, 3.0}};
    EXPECT_DOUBLE_EQ(m.crestAt(1.0, 0.06), 2.0);
    EXPECT_THROW(m.crestAt(1.6, 0.06), sph::FatalError);
}

TEST(SolitaryWave, FitRejectsDataWithoutAWave) {
    std::vector<sph::ElevationSample> flat = {{0.1, -0.001}, {0.2, -0.002}};
    EXPECT_THROW(sph::fitSolitaryWave(model(), 1.0, flat), sph::FatalError);
    EXPECT_THROW(sph::fitSolitaryWave(model(), 1.0, {}), sph::FatalError);
}

TEST(SolitaryWave, ShapeFloorSeparatesTheShapeFromTheFit) {
    // A sech^2 20 % wider than Eq. 13 allows for its amplitude: Eq. 13's best fit misses it by several
    // per cent, but a sech^2 of free width matches it, so the floor is ~0.
    const sph::SolitaryWave eq13 = wave(0.06, 2.0);
    std::vector<sph::ElevationSample> wide;
    for (double x = 1.0; x <= 3.0; x += 0.005) {
        const double s = 1 / std::cosh(eq13.inverseLength() / 1.2 * (x - 2.0));
        wide.push_back({x, 0.06 * s * s});
    }
    const sph::SolitaryWave fitted = sph::fitSolitaryWave(model(), 1.0, wide);
    std::vector<double> y, eta;
    for (const sph::ElevationSample& e : wide) {
        y.push_back(fitted.elevation(e.x));
        eta.push_back(e.eta);
    }
    const double fitError = sph::relativeError(y, eta);
    EXPECT_GT(fitError, 3.0);
    const sph::ShapeFloor wideFloor = sph::sech2ShapeFloor(fitted, wide);
    EXPECT_LT(wideFloor.percent, 0.05);
    // ... and it finds the width: 1.2 times Eq. 13's for the amplitude 0.06 m.
    EXPECT_NEAR(eq13.inverseLength() / wideFloor.inverseLength, 1.2, 1e-3);
    EXPECT_NEAR(wideFloor.amplitude, 0.06, 1e-5);
    // An asymmetric wave (the back face steeper, as the runs show): no sech^2 follows it, the floor stays
    // above zero and below the fitted Eq. 13's error.
    std::vector<sph::ElevationSample> skewed;
    for (double x = 1.0; x <= 3.0; x += 0.005) {
        const double k = eq13.inverseLength() * (x < 2.0 ? 1.4 : 1.0);
        const double s = 1 / std::cosh(k * (x - 2.0));
        skewed.push_back({x, 0.06 * s * s});
    }
    const sph::SolitaryWave fittedSkewed = sph::fitSolitaryWave(model(), 1.0, skewed);
    y.clear();
    eta.clear();
    for (const sph::ElevationSample& e : skewed) {
        y.push_back(fittedSkewed.elevation(e.x));
        eta.push_back(e.eta);
    }
    const double floor = sph::sech2ShapeFloor(fittedSkewed, skewed).percent;
    EXPECT_GT(floor, 1.0);
    EXPECT_LE(floor, sph::relativeError(y, eta) + 1e-9);
}

TEST(SolitaryWave, RelativeErrorIsSeedEq15) {
    EXPECT_EQ(sph::relativeError({0.01, 0.05, 0.02}, {0.01, 0.05, 0.02}), 0.0);
    // A known offset: sum |0.004| / sum |y| = 0.012 / 0.08.
    EXPECT_NEAR(sph::relativeError({0.01, 0.05, 0.02}, {0.014, 0.054, 0.016}), 100 * 0.012 / 0.08, 1e-12);
    EXPECT_THROW(sph::relativeError({0, 0}, {0.1, 0.1}), sph::FatalError);
    EXPECT_THROW(sph::relativeError({0.1}, {0.1, 0.1}), sph::FatalError);
}

namespace {

std::string errorDict(const std::string& amplitude = "fit", const std::string& crest = "fit",
                      const std::string& extra = "", const std::string& solution = "solitaryWave",
                      const std::string& plotTimes = "(0)", const std::string& heightOffset = "0") {
    return "FoamFile { format ascii; class dictionary; location \"system\"; object sphErrorDict; }\n"
           "solution " + solution + ";\nplotTimes " + plotTimes + ";\n"
           "solitaryWaveCoeffs\n{\n    depth 0.2;\n    amplitude " + amplitude + ";\n    crest " + crest +
           ";\n    window (0 0.4);\n    startTime 0;\n    surface particles;\n    heightOffset " + heightOffset +
           ";\n" + extra + "}\n";
}

// The 2D tank case of TestSupport (made, time 0) with a synthetic sphSurface result at time 0: the
// wave a = 0.03, x_c = 0.2 in still water 0.2 deep sampled every 0.01 m with upward normals, plus
// particles facing down (the underside of the fluid), which sphError must ignore.
struct SyntheticSurface {
    TempDir dir{"error"};
    std::string c = dir.path;
    sph::SolitaryWave truth;
    std::vector<double> heights;
    explicit SyntheticSurface(Theory theory = Theory::firstOrder) : truth(wave(0.03, 0.2, 0.2, theory)) {
        writeTankCase(c);
        EXPECT_EQ(runApp("sphMakeCase", "-case " + c).exitCode, 0);
        std::ostringstream csv;
        csv.precision(17);
        csv << "x,y,nx,ny,lambda\n";
        for (int i = 0; i <= 40; ++i) {
            const double x = 0.01 * i;
            heights.push_back(truth.elevation(x));
            csv << x << "," << 0.2 + heights.back() << ",0,1,0.5\n" << x << ",0.01,0,-1,0.5\n";
        }
        writeFile(c + "/postProcessing/sphSurface/0/surface.csv", csv.str());
        writeFile(c + "/system/sphErrorDict", errorDict());
    }
};

} // namespace

TEST(SolitaryWave, SphErrorOnExactSurfaceIsZeroAndPlots) {
    SyntheticSurface s;
    const RunResult r = runApp("sphError", "-case " + s.c);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("Mean relative error = "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("over 1 times in [0, 0]"), std::string::npos) << r.output;
    const std::string out = s.c + "/postProcessing/sphError/";
    const std::string csv = readFile(out + "error.csv");
    EXPECT_EQ(csv.rfind("time,error_percent,samples,amplitude,crest,amplitude_source,crest_source,sech2_width_over_eq13,sech2_floor_percent\n", 0), 0u) << csv;
    EXPECT_NE(csv.find(",41,"), std::string::npos) << csv;  // the 41 upward-facing samples only
    EXPECT_NE(csv.find("fitted,fitted"), std::string::npos) << csv;
    std::istringstream rows(csv);
    std::string header, row;
    std::getline(rows, header);
    std::getline(rows, row);
    EXPECT_LT(std::atof(row.substr(row.find(',') + 1).c_str()), 1e-4) << row;
    for (const char* png : {"error.png", "profile_0.png"}) EXPECT_GT(fs::file_size(out + png), 1000u) << png;
    EXPECT_TRUE(fs::exists(out + "profile_0.csv"));
}

TEST(SolitaryWave, SphErrorComparesWithTheTheoryItIsGiven) {
    // A third-order surface (eps = 0.15): zero error against the third-order theory, not against Eq. 13.
    SyntheticSurface s(Theory::thirdOrder);
    auto meanError = [&](const std::string& theoryEntry) {
        writeFile(s.c + "/system/sphErrorDict", errorDict("fit", "fit", theoryEntry, "solitaryWave", "()"));
        const RunResult r = runApp("sphError", "-case " + s.c);
        EXPECT_EQ(r.exitCode, 0) << r.output;
        const std::size_t at = r.output.find("Mean relative error = ");
        EXPECT_NE(at, std::string::npos) << r.output;
        return std::make_pair(std::atof(r.output.c_str() + at + 22), r.output);
    };
    const auto [third, thirdLog] = meanError("    theory thirdOrder;\n");
    EXPECT_LT(third, 1e-4) << thirdLog;
    EXPECT_NE(thirdLog.find("theory thirdOrder (third order, Grimshaw 1971 / Fenton 1972)"), std::string::npos) << thirdLog;
    const auto [first, firstLog] = meanError("");  // absent: firstOrder
    EXPECT_GT(first, 0.1) << firstLog;  // 0.16 %: the window is only 1 d either side of the crest
    EXPECT_NE(firstLog.find("theory firstOrder (seed Eq. 13)"), std::string::npos) << firstLog;
    EXPECT_EQ(meanError("    theory firstOrder;\n").first, first);
}

TEST(SolitaryWave, SphErrorWithGivenWaveAndOffsetMatchesEq15) {
    SyntheticSurface s;
    // Given a and x_c (x0 + c t at t = 0), detected heights raised by 1 mm: eps = 41 mm / sum H.
    writeFile(s.c + "/system/sphErrorDict", errorDict("0.03", "0.2", "", "solitaryWave", "()", "0.001"));
    const RunResult r = runApp("sphError", "-case " + s.c);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    double sum = 0;
    for (double h : s.heights) sum += h;
    const std::string csv = readFile(s.c + "/postProcessing/sphError/error.csv");
    EXPECT_NE(csv.find("given,given"), std::string::npos) << csv;
    const std::string row = csv.substr(csv.find('\n') + 1);
    EXPECT_NEAR(std::atof(row.substr(row.find(',') + 1).c_str()), 100 * 41 * 0.001 / sum, 1e-5) << csv;
}

TEST(SolitaryWave, SphErrorRejectsBadInput) {
    SyntheticSurface s;
    const std::string dict = s.c + "/system/sphErrorDict";
    writeFile(dict, errorDict("fit", "fit", "", "cnoidalWave"));
    expectRejected(runApp("sphError", "-case " + s.c), {"sphErrorDict", "cnoidalWave", "expected", "solitaryWave"});
    writeFile(dict, errorDict("fit", "fit", "    celerity 2;\n"));
    expectRejected(runApp("sphError", "-case " + s.c), {"sphErrorDict:", "unknown keyword 'celerity'"});
    writeFile(dict, errorDict("fit", "fit", "    theory secondOrder;\n"));
    expectRejected(runApp("sphError", "-case " + s.c),
                   {"sphErrorDict:13:", "keyword 'theory'", "secondOrder", "expected firstOrder or thirdOrder"});
    writeFile(dict, errorDict("fit", "maybe"));
    expectRejected(runApp("sphError", "-case " + s.c), {"keyword 'crest'", "expected fit"});
    writeFile(dict, errorDict("-0.1"));
    expectRejected(runApp("sphError", "-case " + s.c), {"keyword 'amplitude'", "positive"});
    writeFile(dict, errorDict("fit", "((1 0.2) (2 0.3))"));
    expectRejected(runApp("sphError", "-case " + s.c), {"keyword 'crest'", "not the compared time 0"});
    writeFile(dict, errorDict("fit", "fit", "", "solitaryWave", "(0.5)"));
    expectRejected(runApp("sphError", "-case " + s.c), {"keyword 'plotTimes'", "not a time directory at or after startTime"});
    writeFile(dict, errorDict());
    expectRejected(runApp("sphError", "-case " + s.c + " -time 0.7"), {"-time 0.7", "available times: 0"});

    // gnuplot missing: the numbers are written, the failure to plot is an error saying so.
    const std::string path = std::getenv("PATH");
    setenv("PATH", "/nonexistent", 1);
    const RunResult noPlot = runApp("sphError", "-case " + s.c);
    setenv("PATH", path.c_str(), 1);
    expectRejected(noPlot, {"gnuplot was not found", "writePlots off"});
    EXPECT_TRUE(fs::exists(s.c + "/postProcessing/sphError/error.csv"));

    fs::remove_all(s.c + "/postProcessing");
    expectRejected(runApp("sphError", "-case " + s.c), {"surface.csv", "run sphSurface first"});
    fs::remove(dict);
    expectRejected(runApp("sphError", "-case " + s.c), {dict, "cannot open"});
    writeFile(dict, errorDict());
    fs::remove_all(s.c + "/0");
    expectRejected(runApp("sphError", "-case " + s.c), {"no time directories"});
}

TEST(SolitaryWave, SphErrorRejects3DCase) {
    TempDir dir("error3d");
    copyTutorial("damBreak3D", dir.path, 0.1, 0.05);
    writeFile(dir.path + "/system/sphErrorDict", errorDict());
    ASSERT_EQ(runApp("sphMakeCase", "-case " + dir.path + " -dp 0.1").exitCode, 0);
    expectRejected(runApp("sphError", "-case " + dir.path), {"sphErrorDict", "keyword 'solution'", "2D solution", "3D"});
}
