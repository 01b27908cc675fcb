// sphError's gauges (post/GaugeError.H): a synthetic waveGauges record of Eq. 13's wave at x = 1, 2, 3 m gives an
// error of 0 with the amplitude and the crest's passage fitted in time; the same record 10 % too high against the
// wave of the given amplitude gives 10 %; a restart's start folder replaces the lines of the earlier one from its
// first time on.
#include <gtest/gtest.h>
#include <cmath>
#include <filesystem>
#include <sstream>
#include "TestSupport.H"
#include "post/GaugeError.H"

using namespace sphtest;

namespace {

const double depth = 0.21, a = 0.07, x0 = -1, g = 9.81;
const double gaugeX[] = {1, 2, 3};

sph::SolitaryWave wave() { return {depth, a, 0, g, sph::SolitaryWaveTheory::firstOrder}; }

// A record's header and its lines every 5 ms over [from, to]: the level (still water at `depth`) at each gauge,
// `scale` times the wave above still water; `damaged` writes 5 m instead (lines a restart must replace).
const std::string header = "# waveGauges g: synthetic\n# Time\tstep\tgauge(1)\tgauge(2)\tgauge(3)\n";

std::string lines(double from, double to, double scale, bool damaged = false) {
    std::ostringstream o;
    o.precision(17);
    const sph::SolitaryWave w = wave();
    for (int k = int(std::lround(from / 0.005)); k * 0.005 <= to + 1e-12; ++k) {
        const double t = k * 0.005;
        o << t << "\t" << k;
        for (const double x : gaugeX) o << "\t" << (damaged ? 5.0 : depth + scale * w.elevation(x - x0 - w.speed() * t));
        o << "\n";
    }
    return o.str();
}

void writeRecord(const std::string& caseDir, const std::string& startTime, const std::string& text) {
    const std::string dir = caseDir + "/postProcessing/g/" + startTime;
    std::filesystem::create_directories(dir);
    writeFile(dir + "/g.dat", text);
}

sph::GaugeErrorSettings settings(bool fitAmplitude) {
    sph::GaugeErrorSettings s;
    s.functionObject = "g";
    s.wave.depth = depth;
    s.wave.gravity = g;
    s.wave.fitAmplitude = fitAmplitude;
    s.wave.amplitude = a;
    s.stillWaterLevel = depth;
    s.crestWindow = 2;
    return s;
}

} // namespace

TEST(GaugeError, AnalyticRecordGivesNoErrorAndItsArrivalTimes) {
    TempDir dir("gaugeExact");
    // The first folder's lines past 2 s are a killed run's leftovers (damaged), replaced by folder 2's.
    writeRecord(dir.path, "0", header + lines(0, 2, 1) + lines(2.005, 3, 1, true));
    writeRecord(dir.path, "2", header + lines(2, 4, 1));
    const sph::GaugeRecord record = sph::readGaugeRecord(dir.path, "g");
    ASSERT_EQ(record.x, std::vector<double>({1, 2, 3}));
    ASSERT_EQ(record.time.size(), 801u);   // 0 .. 4 s every 5 ms
    const std::vector<sph::GaugeError> errors = sph::compareGauges(record, settings(true));
    ASSERT_EQ(errors.size(), 3u);
    const double c = wave().speed();
    for (std::size_t k = 0; k < 3; ++k) {
        SCOPED_TRACE("gauge " + std::to_string(gaugeX[k]));
        EXPECT_LT(errors[k].error, 1e-4);
        EXPECT_NEAR(errors[k].amplitude, a, 1e-7);
        EXPECT_NEAR(errors[k].arrival, (gaugeX[k] - x0) / c, 1e-6);
        // |t - t0| <= 2 / (k c): 2 / (2.38 x 1.66) = 0.507 s, every 5 ms.
        EXPECT_NEAR(double(errors[k].samples), 2 * 2 / (wave().inverseLength() * c) / 0.005, 2.0);
    }
}

TEST(GaugeError, RecordTenPercentHighGivesTenPercentAgainstTheGivenAmplitude) {
    TempDir dir("gaugeHigh");
    writeRecord(dir.path, "0", header + lines(0, 4, 1.1));
    const std::vector<sph::GaugeError> errors = sph::compareGauges(sph::readGaugeRecord(dir.path, "g"), settings(false));
    for (const sph::GaugeError& e : errors) {
        EXPECT_NEAR(e.error, 10, 1e-3) << "gauge " << e.x;
        EXPECT_EQ(e.amplitude, a);
    }
}

TEST(GaugeError, MissingRecordIsNamed) {
    TempDir dir("gaugeMissing");
    try {
        sph::readGaugeRecord(dir.path, "g");
        FAIL() << "expected an error";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("postProcessing/g/<startTime>/g.dat"), std::string::npos) << e.what();
    }
}
