// Modified dynamic boundary conditions (mDBC) after English, Domínguez, Vacondio, Crespo, Stansby, Lind, Chiapponi
// & Gómez-Gesteira (2022, Comp. Part. Mech. 9, 1): the dummy walls' particles and pair (DummyWall.H: the same
// layers, the same interaction, slip condition, backstop and crossing guard), with each wall particle's density
// extrapolated from a ghost node instead of its own place. The ghost node is the particle mirrored through the
// surface it stands for, x_g = x_w + 2 d n (d its depth behind the surface, CaseState::solidDepth; a box's edge or
// corner mirrors through the edge or corner), inside the fluid, where the kernel support is mostly full. There a
// first-order corrected interpolation (Liu & Liu 2006) gives the density and its gradient from the Taylor
// expansion rho_j = rho_g + (x_j - x_g) . grad rho_g tested with W_gj V_j and grad W_gj V_j (V_j = m / rho_j):
//   [ sum W V             sum (x_j - x_g)^T W V      ] [ rho_g      ]   [ sum rho_j W V      ]
//   [ sum grad W V        sum grad W (x_j - x_g)^T V ] [ grad rho_g ] = [ sum rho_j grad W V ],
// and the wall particle takes rho_w = rho_g + (x_w - x_g) . grad rho_g, its pressure by Tait (held at the
// background, as the dummy walls'). A linear density field (hydrostatics, a wall's acceleration, a pressure that
// rises toward a corner) is reproduced exactly, with no gravity term: mDBC needs no body force of its own. Where
// the matrix is near singular (a ghost node with few fluid neighbours: a thin film, a free surface) the
// determinant of the dimensionless matrix (lengths in h; about 1 with a full support) falls below `determinant`
// (mdbcCoeffs, default 1e-3) and the Shepard sum alone is taken, as DualSPHysics does below its own limit.
// The velocity for the pair's viscosity is the dummy walls' slip condition with the Shepard velocity at the ghost
// node. sphSchemes: `boundary mdbc; mdbcCoeffs { slip freeSlip; determinant 1e-3; }` (and dummyCoeffs' keywords).
// Costs over the dummy walls: a depth a boundary particle (stored), and 2 + 4 Dim + Dim (Dim + 1) / 2 sums a wall
// particle (20 in 3D, the symmetric block's share once) and a (Dim+1) solve per extrapolation.
#pragma once
#include "boundaries/DummyWall.H"
#include "core/SmallSolve.H"

namespace sph {

template <class Real, int Dim>
struct MdbcWall : DummyWall<Real, Dim> {
    using Dummy = DummyWall<Real, Dim>;
    static constexpr const char* name = "mdbc";
    static constexpr const char* coeffsName = "mdbcCoeffs";
    static constexpr bool ghostNodes = true;

    Real mass, h, inverseH, minimumDeterminant;

    MdbcWall() = default;
    explicit MdbcWall(const PhysicsParameters& p)
        : Dummy(p), mass(Real(p.mass)), h(Real(p.h)), inverseH(Real(1 / p.h)),
          minimumDeterminant(Real(p.boundaryCoeffs.number("determinant", 1e-3))) {}
    static void read(const Dictionary& coeffs, const PhysicsParameters&, Coefficients& c) {
        Dummy::readWall(coeffs, c, {"determinant"});
        readNumber(coeffs, "determinant", Bound::nonNegative, c);
    }

    // Wall particle k's state from the fluid around its ghost node (the group's displacement and velocity; its
    // acceleration is in the density gradient). A split step as the dummy walls' (backends' forEachSplit).
    template <class Kernel>
    struct Extrapolation {
        static constexpr int N = Dim + 1;
        FluidView<Real, Dim> f;
        CellGrid<Real, Dim> grid;
        const int* cellStart;
        SolidView<Real, Dim> s;
        SolidGroupView<Real, Dim> group;
        Vec<Real, Dim> gravity;   // the engine's argument for every extrapolation; mDBC takes none
        int first;
        Kernel kernel;
        Tait<Real> eos;
        MdbcWall wall;
        const int* order = nullptr;   // forEachFluidWithin's

        // The system's sums with q = (x_g - x_j) / h and G = h grad W_gj V_j / q (the radial kernel's gradient is
        // along q): its first row is (sum W V, -sum W V q^T), its first column sum G q, its lower block -sum G q q^T,
        // symmetric (Dim (Dim + 1) / 2 sums instead of Dim^2), the right side (sum rho W V, sum rho G q).
        static constexpr int pairsOf = Dim * (Dim + 1) / 2;
        struct Partial {
            Real sumW = Real(0), sumRhoW = Real(0);
            Vec<Real, Dim> sumWq = Vec<Real, Dim>::zero(), sumGq = Vec<Real, Dim>::zero(), sumRhoGq = Vec<Real, Dim>::zero();
            Real sumGqq[pairsOf] = {};   // (a, b) with a <= b, row by row
            Vec<Real, Dim> sumUW = Vec<Real, Dim>::zero();
        };
        SPH_HD SPH_INLINE static void add(Partial& sum, const Partial& share) {
            sum.sumW += share.sumW;
            sum.sumRhoW += share.sumRhoW;
            sum.sumWq += share.sumWq;
            sum.sumGq += share.sumGq;
            sum.sumRhoGq += share.sumRhoGq;
            SPH_UNROLL
            for (int k = 0; k < pairsOf; ++k) sum.sumGqq[k] += share.sumGqq[k];
            sum.sumUW += share.sumUW;
        }

        // From the wall particle to its ghost node.
        SPH_HD SPH_INLINE Vec<Real, Dim> mirror(int k) const { return (Real(2) * s.depth[k]) * load<Real, Dim>(s.normal, k); }

        SPH_HD Partial partial(int index, int part, int parts) const {
            const int k = first + index;
            const Vec<Real, Dim> xg = load<Real, Dim>(s.x, k) + group.displacement + mirror(k);
            Partial sum;
            forEachFluidWithin(f, grid, cellStart, order, xg, wall.support2, part, parts,
                               [&](const Packed4<Real>& xRho, const Packed4<Real>& uP, const Vec<Real, Dim>& r, Real r2) {
                const Real rho = xRho.v[3], volume = wall.mass / rho;
                const Real W = kernel.value(msqrt(r2)) * volume;
                const Real G = kernel.gradFactor(r2) * volume * wall.h * wall.h;
                const Vec<Real, Dim> q = wall.inverseH * r;
                const Vec<Real, Dim> Gq = G * q;
                sum.sumW += W;
                sum.sumRhoW += rho * W;
                sum.sumWq += W * q;
                sum.sumGq += Gq;
                sum.sumRhoGq += rho * Gq;
                int pair = 0;
                SPH_UNROLL
                for (int a = 0; a < Dim; ++a) {
                    SPH_UNROLL
                    for (int b = a; b < Dim; ++b) sum.sumGqq[pair++] += Gq[a] * q[b];
                }
                sum.sumUW += W * vectorPart<Real, Dim>(uP);
            });
            return sum;
        }

        SPH_HD void finish(int index, const Partial& sum) const {
            const int k = first + index;
            const bool withFluid = sum.sumW > Real(0);
            Real rho = withFluid ? sum.sumRhoW / sum.sumW : eos.rho0;   // Shepard's
            Real matrix[N][N], right[N], solution[N];
            matrix[0][0] = sum.sumW;
            right[0] = sum.sumRhoW;
            int pair = 0;
            SPH_UNROLL
            for (int a = 0; a < Dim; ++a) {
                matrix[0][1 + a] = -sum.sumWq[a];
                matrix[1 + a][0] = sum.sumGq[a];
                right[1 + a] = sum.sumRhoGq[a];
                SPH_UNROLL
                for (int b = a; b < Dim; ++b, ++pair) matrix[1 + a][1 + b] = matrix[1 + b][1 + a] = -sum.sumGqq[pair];
            }
            if (withFluid && solveSmall<N>(matrix, right, solution) >= wall.minimumDeterminant) {
                // rho_w = rho_g + (x_w - x_g) . grad rho_g, with the gradient solved for in units of 1/h.
                Vec<Real, Dim> gradient;
                SPH_UNROLL
                for (int a = 0; a < Dim; ++a) gradient[a] = solution[1 + a];
                rho = solution[0] - wall.inverseH * dot(mirror(k), gradient);
            }
            const Vec<Real, Dim> uf = withFluid ? (Real(1) / sum.sumW) * sum.sumUW : Vec<Real, Dim>::zero();
            wall.storeState(s, k, eos, eos.pressure(mmax(rho, eos.rho0)), withFluid, uf, group.velocity);
        }
    };
};

} // namespace sph
