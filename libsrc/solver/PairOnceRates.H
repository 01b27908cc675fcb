// Each pair evaluated once (sphSchemes `neighbourSearch { pairs once; }`, NOTES "Each pair once"): a particle takes
// the pairs in the later half of its neighbour ranges (CellGrid::forLaterNeighbourRanges), the terms of both sides of
// each (FluidPair::accumulateBoth), its own into registers and its partner's by an atomic addition into the
// partner's record of sums; its walls as EvaluateRates takes them; then its own sums by one more atomic addition.
// FinishPairRates turns each record into the rates, with the CFL maxima. Half the pair terms and candidate tests of
// EvaluateRates, for an atomic a pair; the shares arrive in a varying order, so a run does not repeat bit for bit
// (the default, each pair from both particles, does).
#pragma once
#include <cstddef>
#include <type_traits>
#include "core/Atomics.H"
#include "diffusion/NoDiffusion.H"
#include "solver/Rates.H"

namespace sph {

// A particle's sums as the pairs leave them: the acceleration in the vector slots, the density sum (without the
// leading rho_i) in the last; in 2D the density diffusion's sum in slot 2, in 3D in an array of its own.
template <class Real, int Dim, class S>
struct PairSums {
    Packed4<Real>* record;
    Real* diffusion;   // 3D with a density diffusion; null otherwise
    static constexpr bool diffusionInRecord = Dim == 2;
    static constexpr bool withDiffusion = !std::is_same<typename S::Diffusion, NoDiffusion<Real, Dim>>::value;
    static constexpr bool diffusionArray = withDiffusion && !diffusionInRecord;
    // The records the engine keeps for n particles: room for a decomposed run's changing count.
    static std::size_t recordsFor(std::size_t n) { return n + n / 8; }
    static std::size_t bytesPerRecord() { return sizeof(Packed4<Real>) + (diffusionArray ? sizeof(Real) : 0); }

    SPH_HD SPH_INLINE void add(int j, Real density, Real diffusionSum, const Vec<Real, Dim>& acceleration) const {
        Packed4<Real> share = packed<Real, Dim>(acceleration, density);
        if constexpr (diffusionInRecord) share.v[2] = diffusionSum;
        atomicAddTo(record + j, share);
        if constexpr (diffusionArray) atomicAddTo(diffusion + j, diffusionSum);
    }
};

template <class Real, int Dim, class S, bool withBodies>
struct PairOnceRates {
    EvaluateRates<Real, Dim, S, withBodies> rates;   // the views, the grid, the pair, the walls and the chunk
    PairSums<Real, Dim, S> sums;

    using Particle = typename FluidPair<Real, Dim, S>::Particle;

    SPH_HD void operator()(int i) const {
        const EvaluateRates<Real, Dim, S, withBodies>& r = rates;
        const Particle pi = r.particle(i);
        Real density = Real(0), diffusion = Real(0);
        Vec<Real, Dim> acceleration = Vec<Real, Dim>::zero();
        const auto both = [&](int j) {
            const Particle pj = r.particle(j);
            const Vec<Real, Dim> rij = pi.x - pj.x;
            Real densityJ = Real(0), diffusionJ = Real(0);
            Vec<Real, Dim> accelerationJ = Vec<Real, Dim>::zero();
            r.pair.accumulateBoth(pi, pj, rij, dot(rij, rij), density, diffusion, acceleration, densityJ, diffusionJ, accelerationJ);
            sums.add(j, densityJ, diffusionJ, accelerationJ);
        };
        const auto inside = [&](int j) {
            const Vec<Real, Dim> rij = pi.x - vectorPart<Real, Dim>(loadRecord(r.f.xRho, j));
            return dot(rij, rij) < r.support2;
        };
        int c[Dim];
        r.grid.decode(r.f.cell[i], c);
        r.grid.forLaterNeighbourRanges(c, r.cellStart, i, [&](int begin, int end) {
            if (r.chunk == 1) {
                for (int j = begin; j < end; ++j)
                    if (inside(j)) both(j);
                return;
            }
            forEachInsideChunked(begin, end, 0, 1, r.chunk, -1, inside, both);
        });
        r.f.behindWall[i] = r.addWalls(pi, density, acceleration, 0, 1);
        sums.add(i, density, diffusion, acceleration);
    }
};

// The rates from the sums (EvaluateRates::finish's). Zeroing the sums here as well, for the next evaluation, took
// this launch from 0.047 to 0.086 ms at 1M particles (H100), more than the memset it saves (NOTES).
template <class Real, int Dim, class S>
struct FinishPairRates {
    FluidView<Real, Dim> f;
    PairSums<Real, Dim, S> sums;
    Vec<Real, Dim> gravity;
    SPH_HD void operator()(int i) const {
        const Packed4<Real> s = sums.record[i];
        store<Real, Dim>(f.a, i, vectorPart<Real, Dim>(s) + gravity);
        Real diffusion = Real(0);
        if constexpr (PairSums<Real, Dim, S>::diffusionInRecord) diffusion = s.v[2];
        else if constexpr (PairSums<Real, Dim, S>::diffusionArray) diffusion = sums.diffusion[i];
        f.drho[i] = f.density(i) * s.v[3] + diffusion;
    }
};

} // namespace sph
