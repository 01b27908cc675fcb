// fieldMinMax (OpenFOAM's name): the fluid's density and pressure ranges and its largest speed,
//     functions { minMax { type fieldMinMax; executeInterval 10; } }
// one line of postProcessing/<name>/<startTime>/<name>.dat an execution. The engine reduces them where the
// particles are (Engine::extremes: on the CUDA backend two reductions on the device, a few numbers back); the
// pressures follow from the densities by the equation of state.
#include "functionObjects/FunctionObject.H"
#include "functionObjects/SeriesFile.H"
#include "solver/Engine.H"

namespace sph {

namespace {

class FieldMinMax : public FunctionObject {
public:
    FieldMinMax(const std::string& name, const RunStart& start)
        : FunctionObject(name),
          series_(start, name, "fieldMinMax " + name + ": the fluid's density (kg/m3), pressure (Pa) and speed (m/s) ranges",
                  {"min(rho)", "max(rho)", "min(p)", "max(p)", "max(|U|)"}) {}

    void execute(Engine& engine, std::int64_t step, double time) override {
        const FieldExtremes e = engine.extremes();
        series_.write(time, step, {e.minDensity, e.maxDensity, e.minPressure, e.maxPressure, e.maxSpeed});
    }

private:
    SeriesFile series_;
};

std::unique_ptr<FunctionObject> makeFieldMinMax(const std::string& name, const Dictionary&, const RunStart& start) {
    return std::make_unique<FieldMinMax>(name, start);
}

const FunctionObjectTable::Add addFieldMinMax("fieldMinMax", makeFieldMinMax);

} // namespace

} // namespace sph
