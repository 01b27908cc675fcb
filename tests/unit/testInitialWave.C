// sphMakeCase's initial solitary wave (a fluid block's `solitaryWave { depth; amplitude; crest; theory; }`): the
// block filled up to the wave's surface, every column within dp/2 of d + H(x); the extra water the wave's volume
// 2a/k (Eq. 13: the integral of a sech^2(k x)); the pressure hydrostatic from the surface above each particle; the
// long-wave velocity, u = c H / (d + H) horizontally, largest at the crest, the vertical one rising in front of it
// and falling behind; the still-water depth d for the walls' scaling, not the crest's; bad input named by file and
// line. Expected values are the formulas', computed here.
#include <gtest/gtest.h>
#include <cmath>
#include <map>
#include "TestSupport.H"
#include "dictionary/Dictionary.H"
#include "eos/Tait.H"
#include "setup/MakeCase.H"

using namespace sph;
using namespace sphtest;

namespace {

const double d = 0.21, a = 0.06, crest = 1.0, dp = 0.01, g = 9.81;

void writeWaveCase(const std::string& c, const std::string& wave, const std::string& top = "0.28", int dim = 2) {
    writeFile(c + "/constant/fluidProperties", Dictionary::header("constant", "fluidProperties") +
                                                   "rho0 1000;\ngamma 7;\nspeedOfSound 20;\ngravity " +
                                                   (dim == 2 ? "(0 -9.81)" : "(0 0 -9.81)") + ";\n");
    const std::string box = dim == 2 ? "min (0 0); max (3 " + top + ");" : "min (0 0 0); max (3 0.1 " + top + ");";
    writeFile(c + "/system/sphMakeCaseDict",
              Dictionary::header("system", "sphMakeCaseDict") + "dimension " + std::to_string(dim) + ";\ndp " +
                  std::to_string(dp) + ";\nhOverDp 1.3;\n" +
                  (dim == 2 ? "domain { min (-0.1 -0.1); max (3.1 0.5); }\n" : "domain { min (-0.1 -0.1 -0.1); max (3.1 0.2 0.5); }\n") +
                  "fluid\n{\n    water { type box; " + box + "\n        solitaryWave { " + wave + " } }\n}\n");
}

double eta(double x) { return a / std::pow(std::cosh(std::sqrt(3 * a / (4 * d * d * d)) * (x - crest)), 2); }

} // namespace

TEST(InitialWave, FillsToTheWaveWithItsVolumePressureAndVelocity) {
    TempDir dir("initialWave");
    writeWaveCase(dir.path, "depth 0.21; amplitude 0.06; crest 1;");
    const MadeCase made = makeCase(dir.path, 0);
    const CaseState& s = made.state;
    const double k = std::sqrt(3 * a / (4 * d * d * d)), c = std::sqrt(g * (d + a));
    // Volume: 300 columns of 21 rows of still water, plus the wave's 2a/k (the tails beyond the block, 1.5e-5 of it),
    // less at most its tails where H < dp/2, which no lattice row reaches (sech^2(k x*) = dp / 2a: a fraction
    // 1 - tanh(k x*) of the volume, 4.3 % here; measured 2.3 % fewer).
    const double stillParticles = 300 * 21, waveParticles = 2 * a / k / (dp * dp);
    const double tails = 1 - std::sqrt(1 - dp / (2 * a));
    EXPECT_LE(double(s.fluidCount()) - stillParticles, waveParticles);
    EXPECT_GE(double(s.fluidCount()) - stillParticles, (1 - tails) * waveParticles);
    // Each column's top particle centre is within dp/2 below d + H of its x (kept: centre below the surface).
    std::map<long, double> columnTop;
    for (std::size_t i = 0; i < s.fluidCount(); ++i) {
        const long col = std::lround(s.position[0][i] / dp - 0.5);
        columnTop[col] = std::max(columnTop.count(col) ? columnTop[col] : -1.0, s.position[1][i]);
    }
    ASSERT_EQ(columnTop.size(), 300u);
    for (const auto& [col, top] : columnTop) {
        const double x = (col + 0.5) * dp, surface = d + eta(x);
        EXPECT_LT(top, surface) << x;
        EXPECT_GE(top, surface - dp - 1e-12) << x;
    }
    const Tait<double> eos(1000, 1000 * 20 * 20 / 7.0, 7, 0);   // P0 = rho0 c0^2 / gamma, no background
    double largestU = 0, crestU = 0;
    for (std::size_t i = 0; i < s.fluidCount(); ++i) {
        const double x = s.position[0][i], y = s.position[1][i], h = d + eta(x);
        EXPECT_NEAR(s.density[i], eos.density(1000 * g * (h - y)), 1e-9 * 1000) << x << " " << y;
        EXPECT_NEAR(s.velocity[0][i], c * eta(x) / h, 1e-9);
        largestU = std::max(largestU, s.velocity[0][i]);
        if (std::abs(x - crest) < dp) crestU = s.velocity[0][i];
        // Rising ahead of the crest, falling behind it, zero on the bed.
        if (x > crest + 0.1 && x < crest + 1) {
            EXPECT_GT(s.velocity[1][i], 0) << x;
        }
        if (x < crest - 0.1 && x > crest - 1) {
            EXPECT_LT(s.velocity[1][i], 0) << x;
        }
    }
    EXPECT_NEAR(largestU, c * a / (d + a), 1e-3 * largestU);
    EXPECT_NEAR(crestU, largestU, 1e-3 * largestU);
    // The still water's depth, not the crest's: what the walls scale by.
    EXPECT_NEAR(made.parameters.stillWaterDepth, d, 1e-12);
    EXPECT_NEAR(made.parameters.stillWaterLevel, d, 1e-12);
}

// Fenton's third-order wave: its elevation (post/SolitaryWave.C, H(x_c) = a exactly) is what the block is filled to,
// column by column, and its speed what the velocity carries.
TEST(InitialWave, ThirdOrderFillsToFentonsWave) {
    TempDir dir("initialWaveThird");
    writeWaveCase(dir.path, "depth 0.21; amplitude 0.06; crest 1; theory thirdOrder;");
    const CaseState s = makeCase(dir.path, 0).state;
    SolitaryWave fenton;
    fenton.depth = d;
    fenton.amplitude = a;
    fenton.crest = crest;
    fenton.gravity = g;
    fenton.theory = SolitaryWaveTheory::thirdOrder;
    std::map<long, double> columnTop;
    double largestU = 0;
    for (std::size_t i = 0; i < s.fluidCount(); ++i) {
        const long col = std::lround(s.position[0][i] / dp - 0.5);
        columnTop[col] = std::max(columnTop.count(col) ? columnTop[col] : -1.0, s.position[1][i]);
        largestU = std::max(largestU, s.velocity[0][i]);
    }
    for (const auto& [col, top] : columnTop) {
        const double surface = d + fenton.elevation((col + 0.5) * dp);
        EXPECT_LT(top, surface);
        EXPECT_GE(top, surface - dp - 1e-12);
    }
    EXPECT_NEAR(largestU, fenton.speed() * a / (d + a), 1e-3 * largestU);
    EXPECT_LT(fenton.speed(), std::sqrt(g * (d + a)));   // not Eq. 13's speed
}

TEST(InitialWave, BadInputIsNamedByFileAndLine) {
    TempDir dir("initialWaveBad");
    for (const auto& [wave, top, dim, expected] : std::vector<std::tuple<std::string, std::string, int, std::string>>{
             {"depth 0.21; amplitude 0.06; crest 1;", "0.25", 2, "its solitary wave's crest needs depth + amplitude"},
             {"depth 0.21; amplitude -0.06; crest 1;", "0.28", 2, "amplitude"},
             {"depth 0.21; amplitude 0.06; crest 1; theory stokes;", "0.28", 2, "expected firstOrder or thirdOrder"},
             {"depth 0.21; amplitude 0.06; crest 1; period 2;", "0.28", 2, "period"},
             {"depth 0.21; amplitude 0.06; crest 1;", "0.28", 3, "a 2D case"}}) {
        writeWaveCase(dir.path, wave, top, dim);
        const std::string message = errorOf([&] { makeCase(dir.path, 0); });
        EXPECT_NE(message.find("system/sphMakeCaseDict:"), std::string::npos) << message;
        EXPECT_NE(message.find(expected), std::string::npos) << message;
    }
}
