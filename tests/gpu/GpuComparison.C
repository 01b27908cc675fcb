#include "GpuComparison.H"
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <utility>
#include "../unit/TestSupport.H"
#include "caseio/CaseSettings.H"

using namespace sph;

namespace sphtest {

FieldError compare(const CaseState& a, const CaseState& b, const PhysicsParameters& p) {
    std::map<int, std::size_t> where;
    for (std::size_t i = 0; i < b.fluidCount(); ++i) where[b.fluidId[i]] = i;
    FieldError e;
    double vmax = 1e-30, rmax = 1e-30, size = 0;
    for (int d = 0; d < p.dimension; ++d) size = std::max(size, p.domainMax[d] - p.domainMin[d]);
    for (std::size_t i = 0; i < a.fluidCount(); ++i) {
        const std::size_t j = where.at(a.fluidId[i]);
        for (int d = 0; d < p.dimension; ++d) {
            e.position = std::max(e.position, std::abs(a.position[d][i] - b.position[d][j]) / size);
            e.velocity = std::max(e.velocity, std::abs(a.velocity[d][i] - b.velocity[d][j]));
            vmax = std::max(vmax, std::abs(a.velocity[d][i]));
        }
        e.density = std::max(e.density, std::abs(a.density[i] - b.density[j]));
        rmax = std::max(rmax, std::abs(a.density[i]));
    }
    e.velocity /= vmax;
    e.density /= rmax;
    return e;
}

MadeCase tutorialCase(const std::string& tutorial, double dp) {
    TempDir dir("gpu_" + tutorial);
    copyTutorial(tutorial, dir.path, 1, 1);
    MadeCase made = makeCase(dir.path, dp);
    readSchemes(dir.path, made.parameters);
    return made;
}

FieldError cpuAgainstGpu(MadeCase made, int precisionBytes, int steps, bool decomposed,
                         const std::function<void(PhysicsParameters&)>& onDevice) {
    if (decomposed) {
        const double middle = 0.5 * (made.parameters.domainMin[0] + made.parameters.domainMax[0]);
        for (std::size_t i = 0; i < made.state.fluidCount(); ++i)
            if (made.state.position[0][i] > middle) made.state.fluidId[i] = -(made.state.fluidId[i] + 1);
    }
    CaseState cpu = made.state, gpu = made.state;
    TimeStepControl control;
    control.maxDeltaT = 2e-5;  // the same dt on both sides (below the CFL limit), so trajectories compare
    for (auto [backend, state] : {std::pair{Backend::cpu, &cpu}, std::pair{Backend::cuda, &gpu}}) {
        PhysicsParameters p = made.parameters;
        if (backend == Backend::cuda && onDevice) onDevice(p);
        auto engine = makeEngine(backend, precisionBytes, p);
        engine->upload(*state);
        if (decomposed) engine->setDecomposed([](double&, double&) {});
        for (int n = 0; n < steps; ++n) {
            engine->step(control, 1e30);
            if (!decomposed) continue;
            engine->download(*state);
            engine->replaceFluid(*state);
        }
        engine->download(*state);
    }
    EXPECT_EQ(cpu.time, gpu.time);
    EXPECT_EQ(cpu.bodyHeight, gpu.bodyHeight);
    return compare(cpu, gpu, made.parameters);
}

void expectWithin(const FieldError& e, const FieldError& bound, const std::string& what) {
    EXPECT_LT(e.position, bound.position) << what;
    EXPECT_LT(e.velocity, bound.velocity) << what;
    EXPECT_LT(e.density, bound.density) << what;
    std::printf("%s: position %.3g velocity %.3g density %.3g\n", what.c_str(), e.position, e.velocity, e.density);
    std::fflush(stdout);
}

} // namespace sphtest
