// Everything an engine needs to advance the particles, gathered once from the case dictionaries.
// Plain data (double precision); each engine converts to its own precision.
#pragma once
#include <array>
#include <string>
#include <vector>
#include "bodies/BodyMotion.H"
#include "dictionary/Coefficients.H"

namespace sph {

constexpr int maxNeighbourChunk = 32;   // the bits of the rates loop's candidate mask (solver/Rates.H)

// The words of neighbourSearch.rows (and sphBenchmark -rows), indexed by PhysicsParameters::cutRows.
constexpr const char* rowsWords[2] = {"full", "sphere"};
inline int cutRowsFromWord(const std::string& word) { return word == rowsWords[1] ? 1 : word == rowsWords[0] ? 0 : -1; }
// The words of neighbourSearch.pairs (and sphBenchmark -pairs): each pair from both its particles (bit for bit
// repeatable, the default), or once (solver/PairOnceRates.H).
constexpr const char* pairsWords[2] = {"twice", "once"};
inline int pairsOnceFromWord(const std::string& word) { return word == pairsWords[1] ? 1 : word == pairsWords[0] ? 0 : -1; }

// A named part of the fixed boundary (sphMakeCaseDict's walls and solids, in their order): its particles are the
// solid ids startId .. startId + particles - 1 (sphMakeCase numbers each part's particles together, and the ids
// travel with the particles), as OpenFOAM's boundary file gives a patch by startFace and nFaces.
struct BoundaryPatch {
    std::string name;
    std::string type;   // wall or solid
    long long startId = 0, particles = 0;
};

// The index of the patch whose ids hold `id`, -1 for none (a moving body's particle).
inline int patchOf(const std::vector<BoundaryPatch>& patches, long long id) {
    for (std::size_t k = 0; k < patches.size(); ++k)
        if (id >= patches[k].startId && id < patches[k].startId + patches[k].particles) return static_cast<int>(k);
    return -1;
}

struct PhysicsParameters {
    int dimension = 2;
    double dp = 0, h = 0, mass = 0;
    double domainMin[3] = {0, 0, 0}, domainMax[3] = {0, 0, 0};
    // fluid
    double rho0 = 1000, gamma = 7, P0 = 0, chi = 0;
    double gravity[3] = {0, 0, 0};
    // schemes: the entry chosen on each axis by name (the tables: kernels/Kernels.H, viscosity/Viscosities.H,
    // diffusion/Diffusions.H, boundaries/Boundaries.H, integrators/Integrators.H) and the coefficients its
    // sphSchemes sub-dictionary gave (the entry reads them, with its own keys, defaults and bounds)
    std::string kernel = "cubicSpline";
    std::string viscosity = "artificial";
    Coefficients viscosityCoeffs;
    std::string densityDiffusion = "none";
    Coefficients diffusionCoeffs;
    std::string boundary = "repulsive";
    Coefficients boundaryCoeffs;
    std::string integrator = "rungeKutta2";
    std::string wallsMadeFor = "repulsive";   // the boundary kind whose layers sphMakeCase made (particleProperties)
    Coefficients integratorCoeffs;
    double solidSpacing = 0;             // boundary particle spacing (Monaghan-Kos db)
    double stillWaterLevel = 0;          // height of the initial free surface (Monaghan-Kos eps(z))
    double stillWaterDepth = 1;          // h0: initial depth of the fluid
    std::vector<BodyMotion> bodies;
    std::vector<BoundaryPatch> patches;  // empty for a case made before patches were recorded: one group
    double densityBand = 0.5;            // guard: density must stay within rho0 (1 +- band)
    int cellsPerSupport = 2;             // neighbour-grid cells across the support 2h (1 or 2; NOTES: 2 is faster)
    int neighbourChunk = 0;              // candidates tested before their pairs run: 1 = plain loop, 0 = the
                                         // backend's best (CPU 1, CUDA 32; NOTES: benchmarks)
    int cutRows = -1;                    // rows of cells cut to the support sphere: 1 yes, 0 no (full rows),
                                         // -1 the backend's best (NOTES: benchmarks)
    int threadsPerParticle = 0;          // threads that share a particle's rates: a power of two up to 32, 0 the
                                         // backend's choice by the fluid count (NOTES: threads per particle)
    bool pairsOnce = false;              // each pair evaluated once, its partner's share by atomics (NOTES: each pair once)

    double soundSpeed() const;          // c0 = sqrt(gamma P0 / rho0)
    double supportRadius() const { return 2 * h; }
    double gravityMagnitude() const;
    // The unit vector against gravity (zero without gravity): what "height" and "depth" are measured along.
    std::array<double, 3> up() const;
};

// Time-step control (host side): seed's CFL condition, cut at once, grown by at most 20% a step,
// capped by maxDeltaT, and shortened to land exactly on the next write time.
struct TimeStepControl {
    double minDeltaTFraction = 1e-4;   // guard: dt below this fraction of the first dt is a collapse
    double maxCFL = 0.2;
    double maxDeltaT = 1e30;
    double growth = 1.2;

    // maxSignal = max_i (c_i + |u_i|), maxAcceleration = max_i |a_i|.
    double choose(double h, double maxSignal, double maxAcceleration, double previous, double untilWrite) const;
};

} // namespace sph
