// sphError's gauges: a wave gauge's record in time (functionObjects/WaveGauges.C, the level at a fixed x) against
// the solitary wave passing that x, by the relative error of seed Eq. 15 over time,
//     eps = sum_i |H(x, t_i) - eta_i| / sum_i |H(x, t_i)| x 100 %,   eta_i = level_i - still-water level,
// with sphErrorDict's optional
//     gauges
//     {
//         functionObject  gauges;   // the waveGauges entry of controlDict: postProcessing/gauges/<startTime>/gauges.dat
//         theory          firstOrder;   // as solitaryWaveCoeffs: firstOrder (seed Eq. 13) | thirdOrder
//         depth           case;     // case | d [m]
//         amplitude       fit;      // fit | a [m]
//         startTime       0.5;      // records before it are left out
//         crestWindow     2;        // optional: only |t - t0| <= n / (k c), the body of the wave passing
//     }
// The wave is fitted IN TIME at each gauge: at fixed x the wave is H(x - x_c(t)) with x_c = x_0 + c t, so a sample
// at t_i is the wave at time t0 at the position x - c (t_i - t0); the samples are mapped so and fitted in space by
// fitSolitaryWave (the amplitude, if `fit`, and the crest), c taken again from the fitted amplitude, three times
// (c depends on a by sqrt(g (d + a)): the third pass moves t0 by well under a sample). t0 is when the crest passes
// the gauge. The gauge's NaN lines (no surface found) are left out. Every start folder of the record is read, a
// later one replacing the lines from its first time on (a restart's).
// Writes postProcessing/sphError/gauges.csv: x, error_percent, samples, amplitude, amplitude_source, arrival_time.
#pragma once
#include <iosfwd>
#include <string>
#include <vector>
#include "post/SolitaryWave.H"
#include "solver/Parameters.H"

namespace sph {

class Dictionary;

// A waveGauges record: the gauges' x and, per time, their levels (NaN where no surface was found).
struct GaugeRecord {
    std::vector<double> x;                   // from the header's gauge(x) columns
    std::vector<double> time;
    std::vector<std::vector<double>> level;  // level[gauge][row]
};
// postProcessing/<name>/<startTime>/<name>.dat of every start folder; none is an error naming the folder.
GaugeRecord readGaugeRecord(const std::string& caseDir, const std::string& name);

struct GaugeErrorSettings {
    std::string functionObject;
    SolitaryWaveModel wave;        // its crest is always fitted (in time)
    double stillWaterLevel = 0;
    double startTime = 0;
    double crestWindow = 0;        // 0: every sample from startTime on
};

struct GaugeError {
    double x = 0, error = 0;
    std::size_t samples = 0;
    double amplitude = 0, arrival = 0;   // the fitted (or given) a and t0
};

// Each gauge of the record against the wave passing it.
std::vector<GaugeError> compareGauges(const GaugeRecord& record, const GaugeErrorSettings& settings);

// sphErrorDict's gauges entry into s (read with the rest of it: readSurfaceErrorSettings); false (s untouched)
// without one. A bad entry is an error naming its line.
bool readGaugeErrorSettings(const Dictionary& sphErrorDict, const PhysicsParameters& p, GaugeErrorSettings& s);
// Reads the record of s.functionObject, compares, writes gauges.csv and a line a gauge to `log`.
void compareGaugesOfCase(const std::string& caseDir, const GaugeErrorSettings& s, std::ostream& log);

} // namespace sph
