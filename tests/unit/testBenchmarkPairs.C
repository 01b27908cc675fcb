// sphBenchmark's pair count (solver/Benchmark.C countInteractions), which gives its pairs/s column: the count of
// every stride-th fluid particle's pairs, times the stride, that a case above 4M fluid particles gets, is the full
// count to a per cent on the dam break's lattice (the water's free surface, walls and corners sampled alike) even
// from 416 particles (measured +0.2 %; the scale run samples 4M), and the full count is what brute force finds.
#include <gtest/gtest.h>
#include <cmath>
#include "TestSupport.H"
#include "caseio/CaseSettings.H"
#include "setup/MakeCase.H"
#include "solver/Benchmark.H"

using namespace sphtest;

TEST(BenchmarkPairs, FullCountIsBruteForceAndASampleIsWithinAPerCent) {
    TempDir dam("pairsDam");
    copyTutorial("damBreak3D", dam.path, 0.1, 0.05);
    sph::MadeCase made = sph::makeCase(dam.path, 0.05);
    sph::readSchemes(dam.path, made.parameters);
    const sph::CaseState& s = made.state;
    const double support2 = made.parameters.supportRadius() * made.parameters.supportRadius();
    std::size_t brute = 0;
    for (std::size_t i = 0; i < s.fluidCount(); ++i) {
        auto near = [&](const std::vector<double>* x, std::size_t j) {
            double r2 = 0;
            for (int d = 0; d < 3; ++d) r2 += (s.position[d][i] - x[d][j]) * (s.position[d][i] - x[d][j]);
            return r2 < support2;
        };
        for (std::size_t j = 0; j < s.fluidCount(); ++j) brute += j != i && near(s.position, j);
        for (std::size_t j = 0; j < s.solidCount(); ++j) brute += near(s.solidPosition, j);
    }
    EXPECT_EQ(sph::countInteractions(s, made.parameters), brute);

    sph::MadeCase fine = sph::makeCase(dam.path, 0.012);   // 53k fluid
    sph::readSchemes(dam.path, fine.parameters);
    const double full = double(sph::countInteractions(fine.state, fine.parameters));
    for (const int stride : {7, 101}) {
        const double sampled = double(sph::countInteractions(fine.state, fine.parameters, stride));
        std::printf("[pairs] %zu fluid: %.0f pairs; 1 in %d particles' times %d: %.0f (%+.3f %%)\n", fine.state.fluidCount(),
                    full, stride, stride, sampled, 100 * (sampled / full - 1));
        EXPECT_NEAR(sampled / full, 1, stride < 10 ? 1e-3 : 1e-2) << stride;
    }
}
