// Dummy-particle walls after Adami, Hu & Adams (2012, J. Comput. Phys. 231, 7057): fixed wall particles in
// as many layers as the kernel support needs, one fluid spacing apart, which take part in the fluid's
// continuity and momentum equations as neighbours. Before each evaluation of the rates every wall particle w
// gets its pressure from the fluid around it (Adami Eq. 27), with the hydrostatic and the wall's acceleration
// terms,
//   p_w = (sum_f p_f W_wf + (g - a_w) . sum_f rho_f (x_w - x_f) W_wf) / sum_f W_wf,
// its density from the equation of state's inverse at p_w (so that its pressure term is the fluid's, Tait), and
// a velocity for the pair's viscosity: no slip  u~_w = 2 u_wall - u_f (the Shepard average u_f of the fluid's,
// Adami Eq. 22-23), free slip  u~_w = u_f mirrored across the wall (its normal part, relative to the wall,
// reversed). The pair is the fluid pair of interactions/FluidPair.H with the wall particle's (rho, p, c, u~)
// and the fluid's mass (as DualSPHysics treats its boundary particles, DBC and mDBC), its continuity term then
// taken with the wall's own velocity instead of u~; density diffusion is a fluid-fluid term and is left out. A
// wall particle with no fluid in its support, or whose extrapolated pressure is below the background pressure,
// keeps that background (rho0): a wall that sucks the fluid in
// at a free surface makes it stick (Adami's walls are clamped the same way in most codes; mDBC clamps the
// density at rho0); and a pair's pressure sum never goes below twice the background (a wall never pulls a
// fluid particle whose own pressure is negative). A fluid particle that gets past the wall's surface anyway (a
// thin film at an impact, water squeezed under a body that stops 1 dp above the floor: the extrapolated pressure
// lags the push, and past the first layer that layer pushes it further in) meets a backstop, a push along the
// normal that grows with the depth past the surface (in interact); in front of the surface there is none.
// mDBC (English et al. 2022; MdbcWall.H) shares these particles and this pair and extrapolates from a ghost node
// mirrored into the fluid instead, by a first-order corrected interpolation; the two are compared in NOTES.
// sphSchemes: `boundary dummy; dummyCoeffs { slip noSlip|freeSlip|partialSlip; valueFraction 0.5; backstop 1; }`
// (free slip by default: the tutorials' viscosity is the artificial one, an inviscid model; backstop 0 turns the
// backstop off). partialSlip blends the two velocities, valueFraction times the no-slip one and the rest the
// free-slip one (OpenFOAM's partialSlip: 1 is no slip, 0 free slip); only partialSlip reads valueFraction.
#pragma once
#include <cmath>
#include "core/Math.H"
#include "core/Vec.H"
#include "dictionary/Dictionary.H"
#include "eos/Tait.H"
#include "grid/CellGrid.H"
#include "solver/FluidView.H"
#include "boundaries/WallLayout.H"
#include "solver/Parameters.H"

namespace sph {

// Calls visit(xRho, uP, r, r2) for each fluid particle within the support of the point x (r = x - its position, r2
// = |r|^2 < support2), share `part` of `parts` of the candidates (backends' forEachSplit): a wall extrapolation's
// loop. order: null in a step (the fluid in cell order), else the binning of the current positions, whose sorted
// position s holds particle order[s] (EngineImpl::boundaryForces).
template <class Real, int Dim, class Visit>
SPH_HD SPH_INLINE void forEachFluidWithin(const FluidView<Real, Dim>& f, const CellGrid<Real, Dim>& grid, const int* cellStart,
                                          const int* order, const Vec<Real, Dim>& x, Real support2, int part, int parts,
                                          const Visit& visit) {
    int c[Dim];
    grid.coords(x, c);
    grid.forNeighbourRanges(c, cellStart, [&](int begin, int end) {
        for (int sorted = begin + part; sorted < end; sorted += parts) {
            const int j = order ? order[sorted] : sorted;
            const Packed4<Real> xRho = loadRecord(f.xRho, j);
            const Vec<Real, Dim> r = x - vectorPart<Real, Dim>(xRho);
            const Real r2 = dot(r, r);
            if (r2 < support2) visit(xRho, loadRecord(f.uP, j), r, r2);
        }
    });
}

template <class Real, int Dim>
struct DummyWall {
    static constexpr const char* name = "dummy";
    static constexpr const char* coeffsName = "dummyCoeffs";
    static constexpr bool coeffsRequired = false;
    // The engine keeps each wall particle's extrapolated state (SolidView's wall arrays) and runs Extrapolation
    // before each evaluation of the rates.
    static constexpr bool carriesPressure = true;
    static constexpr bool ghostNodes = false;   // extrapolated at the wall particle itself (MdbcWall.H: at its mirror)

    Real noSlipShare;   // of the wall velocity: 0 free slip, 1 no slip (partialSlip's valueFraction)
    Real support2;
    Real halfSpacing;   // dp/2
    Real twiceBackground;   // 2 chi
    Real lateral2;      // Dim (dp/2)^2: a fluid particle behind a wall particle within this of its normal line
    Real inverseSpacing;   // 1/dp
    Real backstop;      // dummyCoeffs' backstop / dp^2

    static double noSlipShareOf(const PhysicsParameters& p) {
        const std::string slip = p.boundaryCoeffs.word("slip", "freeSlip");
        return slip == "noSlip" ? 1 : slip == "partialSlip" ? p.boundaryCoeffs.number("valueFraction", 0) : 0;
    }

    DummyWall() = default;
    explicit DummyWall(const PhysicsParameters& p)
        : noSlipShare(Real(noSlipShareOf(p))), support2(Real(p.supportRadius() * p.supportRadius())),
          halfSpacing(Real(0.5 * p.dp)), twiceBackground(Real(2 * p.chi)),
          lateral2(Real(0.25 * Dim * p.dp * p.dp)), inverseSpacing(Real(1 / p.dp)),
          backstop(Real(p.boundaryCoeffs.number("backstop", 1) / (p.dp * p.dp))) {}
    static void read(const Dictionary& coeffs, const PhysicsParameters&, Coefficients& c) { readWall(coeffs, c, {}); }
    // The keywords of every wall whose particles carry pressure (MdbcWall.H adds its own as `more`).
    static void readWall(const Dictionary& coeffs, Coefficients& c, std::vector<std::string> more) {
        more.insert(more.end(), {"slip", "valueFraction", "backstop"});
        coeffs.checkKeys(more);
        if (coeffs.found("slip")) c.words["slip"] = coeffs.word("slip", {"noSlip", "freeSlip", "partialSlip"});
        const bool partial = c.word("slip", "freeSlip") == "partialSlip";
        if (partial && !coeffs.found("valueFraction"))
            coeffs.fail("slip", "partialSlip needs `valueFraction` (0 free slip .. 1 no slip)");
        if (!partial && coeffs.found("valueFraction"))
            coeffs.fail("valueFraction", "is read only with `slip partialSlip;`");
        readNumber(coeffs, "valueFraction", Bound::nonNegative, c);
        if (partial && c.number("valueFraction", 0) > 1) coeffs.fail("valueFraction", "must be at most 1 (no slip)");
        readNumber(coeffs, "backstop", Bound::nonNegative, c);
    }

    // The layers sphMakeCase makes (setup/MakeCase.C): enough that a fluid particle dp/2 from the wall has the
    // whole support filled, at the fluid's spacing, the first dp/2 behind the wall's surface (the fluid lattice
    // continued through the wall).
    static WallLayout layout(const PhysicsParameters& p) {
        return {static_cast<int>(std::ceil(p.supportRadius() / p.dp - 0.5 - 1e-9)), p.dp, 0.5 * p.dp};
    }

    SPH_HD SPH_INLINE Real depthFactor(const Vec<Real, Dim>&) const { return Real(0); }

    // Wall particle k's state from its extrapolated pressure p (held at the background, below which a wall would
    // pull) and the fluid's velocity uf around it (meaningful only withFluid), in a group moving at groupVelocity.
    SPH_HD SPH_INLINE void storeState(const SolidView<Real, Dim>& s, int k, const Tait<Real>& eos, Real p, bool withFluid,
                                      const Vec<Real, Dim>& uf, const Vec<Real, Dim>& groupVelocity) const {
        Vec<Real, Dim> u = groupVelocity;
        if (withFluid) {
            const Vec<Real, Dim> n = load<Real, Dim>(s.normal, k);
            const Vec<Real, Dim> noSlip = Real(2) * groupVelocity - uf, freeSlip = uf - (Real(2) * dot(uf - groupVelocity, n)) * n;
            u = noSlipShare * noSlip + (Real(1) - noSlipShare) * freeSlip;
        }
        p = withFluid ? mmax(p, eos.chi) : eos.chi;
        const Real rho = eos.density(p);
        s.wallRho[k] = rho;
        s.wallP[k] = p;
        s.wallC[k] = eos.soundSpeed(rho);
        store<Real, Dim>(s.wallU, k, u);
    }

    // The wall particle k's state, from its fluid neighbours, with the group's (the fixed walls', or one body's)
    // displacement, velocity and acceleration. A split step (backends' forEachSplit): wall particle first + index's
    // sums over share `part` of `parts` of its candidates (every parts-th of each range), then its state from the
    // shares' sum; one share is the whole particle.
    template <class Kernel>
    struct Extrapolation {
        FluidView<Real, Dim> f;
        CellGrid<Real, Dim> grid;
        const int* cellStart;
        SolidView<Real, Dim> s;
        SolidGroupView<Real, Dim> group;
        Vec<Real, Dim> gravity;   // minus the group's acceleration
        int first;
        Kernel kernel;
        Tait<Real> eos;
        DummyWall wall;
        const int* order = nullptr;   // forEachFluidWithin's

        struct Partial {
            Real sumW = Real(0), sumPW = Real(0);
            Vec<Real, Dim> sumRhoRW = Vec<Real, Dim>::zero(), sumUW = Vec<Real, Dim>::zero();
        };
        SPH_HD SPH_INLINE static void add(Partial& sum, const Partial& share) {
            sum.sumW += share.sumW;
            sum.sumPW += share.sumPW;
            sum.sumRhoRW += share.sumRhoRW;
            sum.sumUW += share.sumUW;
        }

        SPH_HD Partial partial(int index, int part, int parts) const {
            const Vec<Real, Dim> xw = load<Real, Dim>(s.x, first + index) + group.displacement;
            Partial sum;
            forEachFluidWithin(f, grid, cellStart, order, xw, wall.support2, part, parts,
                               [&](const Packed4<Real>& xRho, const Packed4<Real>& uP, const Vec<Real, Dim>& r, Real r2) {
                const Real W = kernel.value(msqrt(r2));
                sum.sumW += W;
                sum.sumPW += uP.v[3] * W;
                sum.sumRhoRW += (xRho.v[3] * W) * r;
                sum.sumUW += W * vectorPart<Real, Dim>(uP);
            });
            return sum;
        }

        SPH_HD void finish(int index, const Partial& sum) const {
            const bool withFluid = sum.sumW > Real(0);
            const Real inverse = withFluid ? Real(1) / sum.sumW : Real(0);
            const Real p = withFluid ? (sum.sumPW + dot(gravity, sum.sumRhoRW)) / sum.sumW : eos.chi;
            wall.storeState(s, first + index, eos, p, withFluid, inverse * sum.sumUW, group.velocity);
        }
    };

    // The wall particle k as the fluid particle pi's neighbour (pi at xg in the group's frame): the fluid pair's
    // terms without density diffusion. Returns true when pi is behind the wall particle: more than dp/2 on its far
    // side (against its normal) and within sqrt(Dim) dp/2 of its normal line (the half-diagonal of a lattice cell,
    // so that no point slips between a layer's particles), i.e. a spacing past the wall's surface, as the
    // repulsive wall's crossing. A particle of a thin film running up a wall, where the pressure that holds it
    // off is near zero, can reach the first layer and come back (measured: 2D column collapse, dp 0.005).
    template <class Pair, class Particle>
    SPH_HD SPH_INLINE bool interact(const Pair& pair, const Particle& pi, const Vec<Real, Dim>& xg, const Vec<Real, Dim>& ug,
                                    const SolidView<Real, Dim>& s, int k, Real, Real& densitySum,
                                    Vec<Real, Dim>& acceleration) const {
        const Vec<Real, Dim> rij = xg - load<Real, Dim>(s.x, k);
        const Real r2 = dot(rij, rij);
        if (r2 >= support2) return false;
        Particle pw;
        pw.x = pi.x - rij;
        pw.u = load<Real, Dim>(s.wallU, k);
        pw.rho = s.wallRho[k];
        // A wall pushes and never pulls: where the fluid particle's pressure is below the background (a film
        // thinning at a free surface), the pair's pressure sum is held at twice the background, so the wall
        // does not draw the particle into itself (the 2D column's run-up film otherwise crept into the far
        // wall and stopped the run, NOTES).
        pw.p = mmax(s.wallP[k], twiceBackground - pi.p);
        pw.c = s.wallC[k];
        Real noDiffusion = Real(0);
        pair.template accumulate<false>(pi, pw, rij, r2, densitySum, noDiffusion, acceleration);
        // The continuity equation sees the wall's own velocity (u_i - ug), not u~ (Adami's Eq. 22-23 are for the
        // viscous term): with u~ a particle leaving a wall lost density twice as fast, and one shot out under the
        // Scott Russell box where it stops fell to half of rho0 (dp 0.0062, NOTES).
        densitySum += pair.mass * pair.kernel.gradFactor(r2) / pw.rho * dot(pw.u - (pi.u - ug), rij);
        const Vec<Real, Dim> n = load<Real, Dim>(s.normal, k);
        const Real psi = dot(rij, n);
        // The backstop: past the wall's surface (dp/2 in front of this layer's particle) a push along the normal,
        // c_i^2 backstop (depth past the surface) / dp^2, shared out laterally by a hat of half-width dp (a
        // partition of unity along a row). Nothing in front of the surface, so still and ordinary flows never feel
        // it (their first fluid row sits 0.3-0.5 dp in front of it, NOTES).
        if (psi < halfSpacing) {
            const Real lateral = Real(1) - msqrt(mmax(r2 - psi * psi, Real(0))) * inverseSpacing;
            if (lateral > Real(0)) acceleration += (backstop * pi.c * pi.c * (halfSpacing - psi) * lateral) * n;
        }
        return psi < -halfSpacing && r2 - psi * psi < lateral2;
    }
};

} // namespace sph
