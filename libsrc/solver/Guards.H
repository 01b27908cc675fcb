// The guards after each step, one rule for the device's check and the host's diagnosis: cheap enough for every
// step (x, u, rho and the wall flag of each particle). Codes, worst first: 4 a non-finite value, 3 a particle
// outside the domain, 2 a particle behind a wall (flagged by the midpoint rates), 1 a density outside
// [rho0 (1 - band), rho0 (1 + band)], 0 good. The max over the particles is the step's verdict.
#pragma once
#include "core/Math.H"
#include "core/Vec.H"
#include "solver/FluidView.H"

namespace sph {

enum GuardCode { guardPassed = 0, guardDensity = 1, guardBehindWall = 2, guardOutside = 3, guardNonFinite = 4 };

// A value past 1e30 counts as non-finite: it is one step from overflowing, and the float build has no
// other way to tell.
template <class Real, int Dim>
SPH_HD SPH_INLINE int guardCode(const Real* x, const Real* u, Real rho, bool behindWall, const Real* lo,
                                const Real* hi, Real rhoMin, Real rhoMax) {
    bool finite = rho == rho && mabs(rho) < Real(1e30);
    bool inside = true;
    for (int d = 0; d < Dim; ++d) {
        finite = finite && x[d] == x[d] && u[d] == u[d] && mabs(u[d]) < Real(1e30);
        inside = inside && x[d] >= lo[d] && x[d] <= hi[d];
    }
    if (!finite) return guardNonFinite;
    if (!inside) return guardOutside;
    if (behindWall) return guardBehindWall;
    return rho < rhoMin || rho > rhoMax ? guardDensity : guardPassed;
}

// What a code means, for the log.
inline const char* guardMeaning(int code) {
    switch (code) {
        case guardNonFinite: return "non-finite value";
        case guardOutside: return "left the domain";
        case guardBehindWall: return "crossed a wall";
        case guardDensity: return "density outside rho0 (1 +- densityBand)";
        default: return "passed";
    }
}

// The device's pass, reduced to the worst code with the corrector (backends/Combinators.H, ThenReduce).
template <class Real, int Dim>
struct GuardCheck {
    FluidView<Real, Dim> f;
    Real lo[Dim], hi[Dim];
    Real rhoMin, rhoMax;
    bool skipGhosts;   // a ghost is checked by the rank that owns it
    SPH_HD void operator()(int i, Real& worst, Real& unused) const {
        unused = Real(0);
        if (skipGhosts && f.id[i] < 0) {
            worst = Real(0);
            return;
        }
        const Packed4<Real> xRho = f.xRho[i], uP = f.uP[i];
        worst = Real(guardCode<Real, Dim>(xRho.v, uP.v, xRho.v[3], f.behindWall[i] != 0, lo, hi, rhoMin, rhoMax));
    }
};

} // namespace sph
