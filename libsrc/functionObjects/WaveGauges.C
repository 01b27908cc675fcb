#include "functionObjects/WaveGauges.H"
#include <cmath>
#include <limits>
#include <memory>
#include "dictionary/Dictionary.H"
#include "functionObjects/FunctionObject.H"
#include "functionObjects/PointList.H"
#include "functionObjects/SampleBehind.H"
#include "functionObjects/SeriesFile.H"
#include "solver/Engine.H"

namespace sph {

double surfaceLevel(const std::vector<double>& fraction, double zTop, double spacing, double minThickness) {
    const std::size_t n = fraction.size();
    for (std::size_t s = 0; s < n; ++s) {
        if (!(fraction[s] >= 0.5)) continue;
        std::size_t end = s;   // the fluid run from s down
        while (end < n && fraction[end] >= 0.5) ++end;
        if (end == n || double(end - 1 - s) * spacing >= minThickness) {
            if (s == 0) return zTop;
            const double above = fraction[s - 1], below = fraction[s];
            return zTop - spacing * (double(s - 1) + (above - 0.5) / (above - below));
        }
        s = end;   // too thin: spray; go on below it
    }
    return std::numeric_limits<double>::quiet_NaN();
}

namespace {

class WaveGauges : public SampleBehind<WaveGauges> {
public:
    WaveGauges(const std::string& name, const Dictionary& dict, const RunStart& start)
        : SampleBehind(name), physics_(start.physics) {
        const int dim = physics_.dimension, vertical = dim - 1;
        const std::vector<std::array<double, 3>> gauges = readPoints(dict, "gaugeLocations", dim - 1);
        zTop_ = dict.scalar("zMax", physics_.domainMax[vertical]);
        const double zMin = dict.scalar("zMin", physics_.domainMin[vertical]);
        if (!(zTop_ > zMin)) dict.fail(dict.found("zMax") ? "zMax" : "zMin", "zMax must be above zMin");
        const double intervals = std::ceil((zTop_ - zMin) / (0.25 * physics_.dp));
        if (!(intervals <= 1e6))
            dict.fail(dict.found("zMax") ? "zMax" : "zMin", "the line from zMin to zMax would take " + numberText(intervals) +
                                                                " samples of dp/4 (at most 1e6): bound it closer to the water");
        samples_ = static_cast<std::size_t>(intervals) + 1;
        spacing_ = (zTop_ - zMin) / double(samples_ - 1);
        std::string description = "waveGauges " + name + ": the free surface's height (m) on vertical lines, where the "
                                  "fluid fraction sum W V crosses 1/2, sampled every " + numberText(spacing_) +
                                  " m from " + numberText(zMin) + " to " + numberText(zTop_);
        std::vector<std::string> columns;
        for (std::size_t g = 0; g < gauges.size(); ++g) {
            description += "\n# Gauge " + std::to_string(g) + " " + pointText(gauges[g], dim - 1);
            columns.push_back("gauge" + pointText(gauges[g], dim - 1));
            for (std::size_t s = 0; s < samples_; ++s) {
                std::array<double, 3> x = gauges[g];
                x[vertical] = zTop_ - double(s) * spacing_;
                points_.push_back(x);
            }
        }
        series_ = std::make_unique<SeriesFile>(start, name, description, columns);
    }

    const std::vector<std::array<double, 3>>& samplePoints() const { return points_; }
    // A step's line from its sums (SampleBehind).
    void record(const std::vector<PointSums>& sums, std::int64_t step, double time) {
        std::vector<double> levels, fraction(samples_);
        for (std::size_t first = 0; first < sums.size(); first += samples_) {
            for (std::size_t s = 0; s < samples_; ++s) fraction[s] = sums[first + s].weight;
            levels.push_back(surfaceLevel(fraction, zTop_, spacing_, physics_.h));
        }
        series_->write(time, step, levels);
    }

private:
    PhysicsParameters physics_;
    double zTop_ = 0, spacing_ = 0;
    std::size_t samples_ = 0;
    std::vector<std::array<double, 3>> points_;   // a gauge's samples from the top down, gauge after gauge
    std::unique_ptr<SeriesFile> series_;
};

std::unique_ptr<FunctionObject> makeWaveGauges(const std::string& name, const Dictionary& dict, const RunStart& start) {
    return std::make_unique<WaveGauges>(name, dict, start);
}

const FunctionObjectTable::Add addWaveGauges("waveGauges", makeWaveGauges, {"gaugeLocations", "zMin", "zMax"});

} // namespace

} // namespace sph
