// Every device instantiation against the CPU: each combination of the scheme tables the engine factory
// instantiates (kernel x viscosity x density diffusion x boundary, solver/EngineFactory.H), in 2D and 3D and in
// both precisions, run from the same state on both backends and compared per field with the other GPU tests'
// bounds (GpuComparison.H). The combinations are read from the tables, so a new entry is run without editing
// this file. The run-time choices come along: the integrators take turns over the combinations, and the 2D case
// has a moving body, the 3D one none. Skipped (GTEST_SKIP) where no CUDA device is present.
#include <gtest/gtest.h>
#include <exception>
#include <set>
#include <string>
#include <vector>
#include "GpuComparison.H"
#include "boundaries/Boundaries.H"
#include "core/TypeList.H"
#include "diffusion/Diffusions.H"
#include "integrators/Integrators.H"
#include "kernels/Kernels.H"
#include "viscosity/Viscosities.H"

using namespace sph;
using namespace sphtest;

namespace {

// Few steps on small cases, since the CPU engine runs every combination too and is most of the time (both
// sides of all 48 took 21 s on one core of the 2-core workstation, so the CPU's half is about 10 s); the
// differences grow with the steps, so the bounds, set at 200 steps, hold with room.
constexpr int steps = 50;

// Coefficients with which every entry acts. One that would not (artificial viscosity with tau 0, laminar with
// nu 0) is replaced by its table's first entry, and its instantiation would go untested: checked below. Each
// entry reads only its own keys, so the viscosities share one set. With these, in 50 steps on the CPU in double,
// each term moves the result far beyond the double bound (against the same scheme without it, largest relative
// difference): artificial 7e-3 and laminar 7e-4 of the largest speed, deltaSPH 3e-5 in density, the Wendland
// kernel 2e-2 in speed, the symplectic corrector against RK2 6e-8 in speed. The float bound (1e-2 in speed)
// is looser than some of these: the double comparison is the one that holds each term to the CPU's.
void setActingCoefficients(PhysicsParameters& p) {
    p.viscosityCoeffs.numbers["tau"] = 0.05;    // artificial: the tutorials' value
    p.viscosityCoeffs.numbers["nu"] = 1e-3;     // laminar: 1000 times water's, so the term is not lost in rounding
    p.diffusionCoeffs.numbers["delta"] = 0.1;   // deltaSPH
}

// Whether the table's entry `name` acts with these coefficients (its inUse, the factory's test).
template <class List>
bool acts(const std::string& name, const PhysicsParameters& p) {
    bool used = false;
    withType(List{}, name, [&](auto entry) { used = decltype(entry)::type::inUse(p); });
    return used;
}

// The run-time choices one precision's combinations ran.
struct Covered {
    std::set<std::string> integrators;
    std::set<bool> withBody;
};

// Every scheme combination of the tables on one case.
template <class Real, int Dim>
void compareEveryScheme(const MadeCase& made, Covered& covered) {
    using ViscosityTable = Viscosities<Real, Dim>;
    using DiffusionTable = Diffusions<Real, Dim>;
    const std::vector<std::string> kernels = typeNames(Kernels<Real, Dim>{}), viscosities = typeNames(ViscosityTable{}),
                                   diffusions = typeNames(DiffusionTable{}), boundaries = typeNames(Boundaries<Real, Dim>{}),
                                   integrators = typeNames(Integrators{});
    const int precisionBytes = sizeof(Real);
    for (std::size_t k = 0; k < kernels.size(); ++k)
        for (std::size_t v = 0; v < viscosities.size(); ++v)
            for (std::size_t d = 0; d < diffusions.size(); ++d)
                for (std::size_t b = 0; b < boundaries.size(); ++b) {
                    MadeCase scheme = made;
                    PhysicsParameters& p = scheme.parameters;
                    p.kernel = kernels[k];
                    p.viscosity = viscosities[v];
                    p.densityDiffusion = diffusions[d];
                    p.boundary = boundaries[b];
                    // The integrators take turns by the sum of the entries' places and the dimension: each entry of
                    // every axis meets each integrator, and with two integrators a scheme runs one in 2D and the
                    // other in 3D.
                    p.integrator = integrators[(k + v + d + b + Dim) % integrators.size()];
                    const std::string what = std::string("cuda against cpu, ") + (precisionBytes == 4 ? "float" : "double") +
                                             ", " + std::to_string(Dim) + "D, kernel " + p.kernel + ", viscosity " +
                                             p.viscosity + ", density diffusion " + p.densityDiffusion + ", boundary " +
                                             p.boundary + ", " + p.integrator + ", " + (p.bodies.empty() ? "no" : std::to_string(p.bodies.size())) +
                                             " moving " + (p.bodies.size() == 1 ? "body, " : "bodies, ") +
                                             std::to_string(steps) + " steps";
                    SCOPED_TRACE(what);
                    if (!acts<ViscosityTable>(p.viscosity, p) || !acts<DiffusionTable>(p.densityDiffusion, p)) {
                        ADD_FAILURE() << "an entry does not act with the test's coefficients: the factory would run the "
                                         "table's first instead (give it its coefficients in setActingCoefficients)";
                        continue;
                    }
                    try {
                        expectWithin(cpuAgainstGpu(scheme, precisionBytes, steps), boundFor(precisionBytes), what);
                    } catch (const std::exception& e) {   // the next combinations still run
                        ADD_FAILURE() << e.what();
                    }
                    covered.integrators.insert(p.integrator);
                    covered.withBody.insert(!p.bodies.empty());
                }
}

// One precision: Scott Russell's tank in 2D at dp 0.0233 (1526 fluid particles, the falling box a moving body)
// and the dam break in 3D at dp 0.04 (1008 fluid particles, no body), every scheme on each.
template <class Real>
void compareEverySchemeIn() {
    MadeCase wave = tutorialCase("scottRussellWave2D", 0.0233), damBreak = tutorialCase("damBreak3D", 0.04);
    for (MadeCase* made : {&wave, &damBreak}) {
        setActingCoefficients(made->parameters);
        // The tutorials' one repulsive layer stands in for every kind's layers: a kind with ghost nodes mirrors it
        // dp away (its particles lie on the surface, depth 0, which such a kind refuses).
        for (double& depth : made->state.solidDepth) depth = 0.5 * made->parameters.dp;
    }
    Covered covered;
    compareEveryScheme<Real, 2>(wave, covered);
    compareEveryScheme<Real, 3>(damBreak, covered);
    const std::vector<std::string> integrators = typeNames(Integrators{});
    EXPECT_EQ(covered.integrators, std::set<std::string>(integrators.begin(), integrators.end()));
    EXPECT_EQ(covered.withBody, (std::set<bool>{false, true}));
}

} // namespace

TEST(GpuSchemes, EveryInstantiationInDouble) {
    REQUIRE_GPU();
    compareEverySchemeIn<double>();
}

TEST(GpuSchemes, EveryInstantiationInFloat) {
    REQUIRE_GPU();
    compareEverySchemeIn<float>();
}
