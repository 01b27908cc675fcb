// sphBenchmark's work (see applications/utilities/sphBenchmark).
#pragma once
#include <string>
#include <vector>
#include "caseio/CaseState.H"
#include "solver/Engine.H"
#include "solver/Parameters.H"

namespace sph {

struct BenchmarkOptions {
    std::string caseDir = ".";
    std::vector<double> dp;                 // empty: the dictionary's
    std::vector<std::string> precisions = {"float", "double"};
    std::vector<std::string> backends;      // empty: cpu, plus cuda when present
    std::vector<int> threads;               // empty: all cores
    std::vector<int> cellsPerSupport;       // empty: the case's sphSchemes
    std::vector<int> chunks;                // rates-loop candidate chunk; empty: the case's sphSchemes
    std::vector<int> cutRows;               // 0 full rows, 1 rows cut to the support sphere; empty: sphSchemes
    std::vector<int> threadsPerParticle;    // threads sharing a particle's rates (0 the backend's); empty: sphSchemes
    std::vector<int> pairsOnce;             // 0 each pair from both particles, 1 once; empty: sphSchemes
    std::vector<std::string> integrators;   // empty: the case's sphSchemes (a scene: rungeKutta2 and verlet)
    std::string scene;                      // non-empty: runSceneBenchmark's scene instead of the case
    int steps = 200;
    std::string csv;
};

int runBenchmark(const BenchmarkOptions& options);
// A built-in scene (solver/BenchmarkScene.C: damBreakDualSPHysics, issue 20's dam break) run to its end time for each
// integrator and h/dp: steps, wall time, force evaluations per second, simulated seconds per wall second.
int runSceneBenchmark(const BenchmarkOptions& options);

// A short timed run of an engine, no writes: `warmUp` untimed steps (first launches, caches), then `steps` timed
// ones, or fewer when maxSeconds have passed (at least one). A step that fails its guards (solver/Guards.H) is a
// FatalError naming `what`.
struct TimedSample {
    int steps = 0;
    long evaluations = 0;   // the rate evaluations the timed steps made (one or two a step: the integrator's)
    double seconds = 0;     // wall time of the timed steps
    double simulated = 0;   // the simulated time they advanced
};
TimedSample timeSteps(Engine& engine, const TimeStepControl& control, int warmUp, int steps, double maxSeconds,
                      const std::string& what);

// Pairs within the kernel support seen by the fluid particles in one force evaluation: fluid-fluid
// (each ordered pair, as the gather loop evaluates them) and fluid-boundary; with stride > 1 those of every
// stride-th fluid particle, times stride (an estimate for very large cases).
std::size_t countInteractions(const CaseState& state, const PhysicsParameters& p, int stride = 1);
constexpr std::size_t pairSampleLimit = 4000000;   // fluid particles counted in full

std::vector<double> parseList(const std::string& text);
std::vector<std::string> parseWords(const std::string& text);

} // namespace sph
