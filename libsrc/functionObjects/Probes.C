// probes (OpenFOAM's name and keywords): the fluid's fields at fixed points,
//     functions { p1 { type probes; executeInterval 1; fields (p U rho); probeLocations ((0.1 0.05) (0.3 0.1)); } }
// points of 2 numbers in 2D, 3 in 3D. Each field is Shepard-interpolated over the fluid particles within the
// kernel's support, f = sum_j f_j W_j V_j / sum_j W_j V_j with V_j = m / rho_j (p_j from rho_j by the equation of
// state), and is NaN where that denominator, the fluid fraction (about 1 inside the fluid, 1/2 on its surface), is
// below minFluidFraction (default 0.1; no particle within the support gives 0): a probe in the air, or in
// spray too thin to stand for the fluid, reads NaN, not the value of one stray particle.
// One file a field, postProcessing/<name>/<startTime>/<field>.dat, as OpenFOAM's probes write: time, step, then a
// column a probe (U: a column a component and probe). The sums come from the engine (Engine::sampleAhead: the
// rows of cells around a point spread over the device's threads, a few numbers a point back), a step behind
// (functionObjects/SampleBehind.H): a step's line is written once the next step has passed its guards.
#include <algorithm>
#include <limits>
#include <memory>
#include "dictionary/Dictionary.H"
#include "functionObjects/FunctionObject.H"
#include "functionObjects/PointList.H"
#include "functionObjects/SampleBehind.H"
#include "functionObjects/SeriesFile.H"
#include "solver/Engine.H"

namespace sph {

namespace {

const std::vector<std::string> probeFields = {"p", "U", "rho"};

class Probes : public SampleBehind<Probes> {
public:
    Probes(const std::string& name, const Dictionary& dict, const RunStart& start)
        : SampleBehind(name), dim_(start.physics.dimension), points_(readPoints(dict, "probeLocations", dim_)),
          fields_(dict.wordList("fields")), minFraction_(dict.scalar("minFluidFraction", 0.1)) {
        if (!(minFraction_ > 0)) dict.fail("minFluidFraction", "must be positive (a fraction of the fluid's 1)");
        if (fields_.empty()) dict.fail("fields", "expected at least one of p, U and rho");
        for (const std::string& field : fields_) {
            if (std::find(probeFields.begin(), probeFields.end(), field) == probeFields.end())
                dict.fail("fields", "unknown field '" + field + "': probes sample p, U and rho");
            std::string description = "probes " + name + ": " + field + " (" + unit(field) +
                                      "), Shepard-interpolated, NaN where the fluid fraction sum W V < " +
                                      numberText(minFraction_);
            std::vector<std::string> columns;
            for (std::size_t k = 0; k < points_.size(); ++k) {
                description += "\n# Probe " + std::to_string(k) + " " + pointText(points_[k], dim_);
                if (field == "U")
                    for (int d = 0; d < dim_; ++d) columns.push_back(std::string("U") + "xyz"[d] + pointText(points_[k], dim_));
                else
                    columns.push_back(field + pointText(points_[k], dim_));
            }
            series_.push_back(std::make_unique<SeriesFile>(start, name, description, columns, field));
        }
    }

    const std::vector<std::array<double, 3>>& samplePoints() const { return points_; }
    // A step's line from its sums (SampleBehind).
    void record(const std::vector<PointSums>& sums, std::int64_t step, double time) {
        for (std::size_t f = 0; f < fields_.size(); ++f) {
            std::vector<double> values;
            for (const PointSums& s : sums) {
                const bool fluid = s.weight >= minFraction_;
                const double nan = std::numeric_limits<double>::quiet_NaN();
                if (fields_[f] == "U")
                    for (int d = 0; d < dim_; ++d) values.push_back(fluid ? s.velocity[d] / s.weight : nan);
                else
                    values.push_back(fluid ? (fields_[f] == "p" ? s.pressure : s.density) / s.weight : nan);
            }
            series_[f]->write(time, step, values);
        }
    }

private:
    static std::string unit(const std::string& field) { return field == "p" ? "Pa" : field == "U" ? "m/s" : "kg/m3"; }

    int dim_;
    std::vector<std::array<double, 3>> points_;
    std::vector<std::string> fields_;
    double minFraction_;
    std::vector<std::unique_ptr<SeriesFile>> series_;
};

std::unique_ptr<FunctionObject> makeProbes(const std::string& name, const Dictionary& dict, const RunStart& start) {
    return std::make_unique<Probes>(name, dict, start);
}

const FunctionObjectTable::Add addProbes("probes", makeProbes, {"fields", "probeLocations", "minFluidFraction"});

} // namespace

} // namespace sph
