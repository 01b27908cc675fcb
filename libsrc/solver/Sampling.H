// Kernel sums at a few points: what the probes and wave gauges (functionObjects/) interpolate from. The fluid
// particles within the support of a point are found through the cell grid, as the rates loop finds them
// (solver/Rates.H), and summed:
//     sum_j W_j V_j   with V_j = m / rho_j   (the fluid fraction: about 1 inside the fluid, 1/2 at its surface,
//                                             0 beyond a support from it)
// and the same weights times p_j (from rho_j by the equation of state, in double, as the written fields are),
// rho_j and u_j. The sums are in double whatever the run's precision (a few hundred points: the cost is nil).
// The grid's cells bin the particles by their current positions, or by where they were at the step's sort with the
// grid's reach widened by as many cells as they can have moved since (EngineImpl::sampleAhead).
// A work item sums one row of cells around one point (CellGrid::rowRange), and SumRows (solver/PartialSums.H) adds
// a point's rows in order: a thread a point would loop over all its candidates (about 750 for a 3D probe) at the
// latency of its loads, and a run sampling four probes every step would wait for that loop every step.
#pragma once
#include "eos/Tait.H"
#include "grid/CellGrid.H"
#include "solver/FluidView.H"
#include "solver/PartialSums.H"

namespace sph {

// The sums of one point, in this order: weight, weight x p, weight x rho, weight x u (Dim components).
template <int Dim>
constexpr int sampleWidth = 3 + Dim;

// Work item k * grid.rowCount() + q: row q of the cells around point k.
template <class Real, int Dim, class Kernel>
struct SamplePointRow {
    FluidView<Real, Dim> f;
    CellGrid<Real, Dim> grid;
    const int* cellStart;   // of a binning that holds every particle within `grid.reach` cells of its own
    const int* order;       // sorted position -> particle; null: the fluid is stored in cell order
    const Real* points;     // Dim numbers a point
    double* sums;           // sampleWidth<Dim> numbers a work item
    Kernel kernel;
    Real support2;
    Real mass;
    Tait<double> eos;

    SPH_HD void operator()(int item) const {
        const int k = item / grid.rowCount();
        Vec<Real, Dim> x;
        bool inReach = true;
        for (int d = 0; d < Dim; ++d) {
            x[d] = points[k * Dim + d];
            // Beyond the grid's reach (or not a number): no particle within the support, an empty row; inside, the
            // cell coordinates are well within an int's range.
            const Real cell = (x[d] - grid.origin[d]) * grid.invCellSize;
            inReach = inReach && cell > Real(-grid.reach - 1) && cell < Real(grid.n[d] + grid.reach + 1);
        }
        int begin = 0, end = 0;
        if (inReach) {
            int c[Dim];
            grid.coords(x, c);
            grid.rowRange(c, cellStart, item - k * grid.rowCount(), begin, end);
        }
        double out[sampleWidth<Dim>] = {};   // in registers, stored once (solver/PartialSums.H says why)
        for (int s = begin; s < end; ++s) {
            const int j = order ? order[s] : s;
            const Packed4<Real> xRho = f.xRho[j];
            const Vec<Real, Dim> r = x - vectorPart<Real, Dim>(xRho);
            const Real r2 = dot(r, r);
            if (!(r2 < support2)) continue;
            const double rho = double(xRho.v[3]);
            const double wv = double(kernel.value(msqrt(r2))) * double(mass) / rho;
            out[0] += wv;
            out[1] += wv * eos.pressure(rho);
            out[2] += wv * rho;
            const Packed4<Real> uP = f.uP[j];
            for (int d = 0; d < Dim; ++d) out[3 + d] += wv * double(uP.v[d]);
        }
        for (int w = 0; w < sampleWidth<Dim>; ++w) sums[item * sampleWidth<Dim> + w] = out[w];
    }
};

} // namespace sph
