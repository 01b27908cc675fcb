// The cell list ("bookkeeping" of the seed, section 2.5): a regular grid of cells over a box, particles
// sorted by cell, and cellStart[c] .. cellStart[c+1] the sorted range of cell c. A cell is the kernel
// support 2h divided by `reach` (1 or 2), so the neighbours of a particle lie within `reach` cells of
// its own. x is the fastest cell index, so the 2 reach + 1 cells of a row form one contiguous range: a
// neighbour query visits 2 reach + 1 ranges in 2D and (2 reach + 1)^2 in 3D. Half-support cells
// (reach 2) scan (5/6)^Dim of the volume that support-wide cells do (0.58 in 3D), in more ranges.
#pragma once
#include <cmath>
#include <limits>
#include <string>
#include <vector>
#include "core/FatalError.H"
#include "core/Math.H"
#include "core/Vec.H"

namespace sph {

template <class Real, int Dim>
struct CellGrid {
    Real origin[Dim];
    Real invCellSize;
    int n[Dim];
    int reach = 1;

    // Cells of support / cellsPerSupport (a hair wider, so rounding in the cell index never hides a pair
    // inside the support) covering [lo, hi].
    static CellGrid forSupport(const double* lo, const double* hi, double support, int cellsPerSupport) {
        CellGrid g = covering(lo, hi, support * (1.0 + 1e-6) / cellsPerSupport);
        g.reach = cellsPerSupport;
        return g;
    }

    // Cubic cells of exactly cellSize from lo, enough of them to cover hi.
    static CellGrid covering(const double* lo, const double* hi, double cellSize) {
        CellGrid g;
        for (int d = 0; d < Dim; ++d) {
            g.origin[d] = Real(lo[d]);
            g.n[d] = 1;
            while (lo[d] + g.n[d] * cellSize < hi[d]) ++g.n[d];
        }
        g.invCellSize = Real(1.0 / cellSize);
        // A cell index is an int and cellStart has a cell more: past that the counts wrapped round (a dam break of
        // 412M particles in its 1.3 m^3 domain asked for 3.2e9 half-support cells and then for 2^64 - 4e9 bytes).
        double cells = 1;
        std::string shape;
        for (int d = 0; d < Dim; ++d) {
            cells *= g.n[d];
            shape += (d ? " x " : "") + std::to_string(g.n[d]);
        }
        if (cells > double(std::numeric_limits<int>::max() - 1))
            throw FatalError("the neighbour grid over the domain would have " + shape + " = " + std::to_string(std::llround(cells)) +
                             " cells of " + std::to_string(cellSize) + " m, more than the " +
                             std::to_string(std::numeric_limits<int>::max() - 1) + " a cell index holds: a smaller domain "
                             "(sphMakeCaseDict), a larger dp, or `neighbourSearch { cellsPerSupport 1; }` (sphSchemes: cells "
                             "of the whole support, 8 times fewer in 3D)");
        return g;
    }

    int cellCount() const {
        int c = 1;
        for (int d = 0; d < Dim; ++d) c *= n[d];
        return c;
    }

    SPH_HD SPH_INLINE void coords(const Vec<Real, Dim>& x, int* c) const {
        for (int d = 0; d < Dim; ++d) c[d] = static_cast<int>(mfloor((x[d] - origin[d]) * invCellSize));
    }
    SPH_HD SPH_INLINE int linear(const int* c) const {
        return Dim == 2 ? c[0] + n[0] * c[1] : c[0] + n[0] * (c[1] + n[1] * c[Dim - 1]);
    }
    SPH_HD SPH_INLINE void decode(int index, int* c) const {
        c[0] = index % n[0];
        index /= n[0];
        if (Dim == 2) {
            c[1] = index;
        } else {
            c[1] = index % n[1];
            c[Dim - 1] = index / n[1];
        }
    }
    // Cell of a point, clamped into the grid: every particle gets a cell, even one that left the box.
    SPH_HD SPH_INLINE int clampedIndex(const Vec<Real, Dim>& x) const {
        int c[Dim];
        coords(x, c);
        for (int d = 0; d < Dim; ++d) c[d] = c[d] < 0 ? 0 : (c[d] >= n[d] ? n[d] - 1 : c[d]);
        return linear(c);
    }

    // The half of forNeighbourRanges' ranges that holds each of its pairs once (each pair evaluated once,
    // solver/PairOnceRates.H): the rows after the query's own in its order (z, then y), and in the query's own row the
    // candidates after `self`, the query particle's sorted index (c its cell: the particles are sorted by cell).
    // forNeighbourRanges finds a pair from both of its particles (the rows are symmetric, full rows only); this finds
    // it from the one whose partner lies in a later row, or later in the same row.
    template <class Visit>
    SPH_HD SPH_INLINE void forLaterNeighbourRanges(const int* c, const int* cellStart, int self, Visit&& visit) const {
        const int xLo = c[0] - reach < 0 ? 0 : c[0] - reach;
        const int xHi = c[0] + reach >= n[0] ? n[0] - 1 : c[0] + reach;
        if (xLo > xHi) return;
        const int zOwn = Dim == 3 ? c[Dim - 1] : 0, zHi = Dim == 3 ? c[Dim - 1] + reach : 0;
        for (int z = zOwn; z <= zHi; ++z) {
            if (Dim == 3 && z >= n[Dim - 1]) break;
            for (int y = z == zOwn ? c[1] : c[1] - reach; y <= c[1] + reach; ++y) {
                if (y < 0 || y >= n[1]) continue;
                int row[Dim];
                row[0] = xLo;
                row[1] = y;
                if (Dim == 3) row[Dim - 1] = z;
                const int first = linear(row);
                const int end = cellStart[first + (xHi - xLo) + 1];
                visit(z == zOwn && y == c[1] ? self + 1 : cellStart[first], end);
            }
        }
    }

    // For particles that never move in the grid (the walls', a body's in its own frame): a flag a cell, set where a
    // particle lies within reach cells of it, so that a query from an unflagged cell can be skipped (mayFind).
    // cellStart as above, on the host.
    std::vector<unsigned char> occupiedAround(const int* cellStart) const {
        std::vector<unsigned char> flag(cellCount(), 0);
        int c[Dim], k[Dim];
        for (int cell = 0; cell < cellCount(); ++cell) {
            if (cellStart[cell + 1] == cellStart[cell]) continue;
            decode(cell, c);
            const int zSpan = Dim == 3 ? reach : 0;
            for (int dz = -zSpan; dz <= zSpan; ++dz)
                for (int dy = -reach; dy <= reach; ++dy)
                    for (int dx = -reach; dx <= reach; ++dx) {
                        k[0] = c[0] + dx;
                        k[1] = c[1] + dy;
                        if (Dim == 3) k[Dim - 1] = c[Dim - 1] + dz;
                        bool inside = true;
                        for (int d = 0; d < Dim; ++d) inside = inside && k[d] >= 0 && k[d] < n[d];
                        if (inside) flag[linear(k)] = 1;
                    }
        }
        return flag;
    }

    // False where a neighbour query from cell coordinates c (in the grid or not) can find nothing, by the flags of
    // occupiedAround: c more than reach cells outside the grid, or the grid's cell nearest c unflagged (a query
    // from just outside the grid visits a part of that cell's neighbourhood).
    SPH_HD SPH_INLINE bool mayFind(const int* c, const unsigned char* occupied) const {
        int k[Dim];
        for (int d = 0; d < Dim; ++d) {
            if (c[d] < -reach || c[d] >= n[d] + reach) return false;
            k[d] = c[d] < 0 ? 0 : (c[d] >= n[d] ? n[d] - 1 : c[d]);
        }
        return occupied[linear(k)] != 0;
    }

    // The rows of cells a neighbour query visits: 2 reach + 1 in 2D, (2 reach + 1)^2 in 3D.
    SPH_HD SPH_INLINE int rowCount() const { return Dim == 2 ? 2 * reach + 1 : (2 * reach + 1) * (2 * reach + 1); }

    // The sorted range [begin, end) of row q (0 .. rowCount() - 1, forNeighbourRanges' order: y fastest) of the
    // cells around cell coordinates c; empty where the row lies outside the grid. For work that spreads one query
    // over several threads, a row each (solver/Sampling.H).
    SPH_HD SPH_INLINE void rowRange(const int* c, const int* cellStart, int q, int& begin, int& end) const {
        begin = end = 0;
        const int xLo = c[0] - reach < 0 ? 0 : c[0] - reach;
        const int xHi = c[0] + reach >= n[0] ? n[0] - 1 : c[0] + reach;
        int row[Dim];
        row[0] = xLo;
        row[1] = c[1] - reach + q % (2 * reach + 1);
        if (Dim == 3) row[Dim - 1] = c[Dim - 1] - reach + q / (2 * reach + 1);
        for (int d = 1; d < Dim; ++d)
            if (row[d] < 0 || row[d] >= n[d]) return;
        if (xLo > xHi) return;
        const int first = linear(row);
        begin = cellStart[first];
        end = cellStart[first + (xHi - xLo) + 1];
    }

    // Calls visit(begin, end) for each contiguous sorted range of the cells around cell coordinates c
    // (which may lie outside the grid: rows and columns outside are skipped).
    template <class Visit>
    SPH_HD SPH_INLINE void forNeighbourRanges(const int* c, const int* cellStart, Visit&& visit) const {
        forNeighbourRanges(c, cellStart, visit, false, Vec<Real, Dim>::zero());
    }
    // With cutToSupport, each row is cut to the cells that the support sphere around the point x (in cell
    // c or not) reaches and rows it misses are skipped: in 3D with reach 2 that visits 0.67 of the cells of
    // the full rows (NOTES).
    template <class Visit>
    SPH_HD SPH_INLINE void forNeighbourRanges(const int* c, const int* cellStart, Visit&& visit, bool cutToSupport,
                                              const Vec<Real, Dim>& x) const {
        const int xLo = c[0] - reach < 0 ? 0 : c[0] - reach;
        const int xHi = c[0] + reach >= n[0] ? n[0] - 1 : c[0] + reach;
        if (xLo > xHi) return;
        // The support radius in cells is reach / (1 + 1e-6) (forSupport); reach + 1e-3 covers that and the
        // rounding of x in float (about 1e-4 of a cell 4 m from the origin).
        const Real radius2 = (Real(reach) + Real(1e-3)) * (Real(reach) + Real(1e-3));
        // Cells on the grid's faces are never cut away: they also hold the particles clamped into the grid,
        // which lie elsewhere (so a pair found one way is found the other way too).
        const bool cut = cutToSupport && xLo > 0 && xHi < n[0] - 1;
        // Squared distance, in cells, from x (f[d] cells from cell c's low corner) to the slab of cells at offset k
        // along axis d.
        auto gap2 = [&](const Real* f, int d, int k) {
            const Real g = mmax(Real(0), mmax(Real(k) - f[d], f[d] - Real(k + 1)));
            return g * g;
        };
        const int zLo = Dim == 3 ? c[Dim - 1] - reach : 0, zHi = Dim == 3 ? c[Dim - 1] + reach : 0;
        for (int z = zLo; z <= zHi; ++z) {
            if (Dim == 3 && (z < 0 || z >= n[Dim - 1])) continue;
            for (int y = c[1] - reach; y <= c[1] + reach; ++y) {
                if (y < 0 || y >= n[1]) continue;
                int rowLo = xLo, rowHi = xHi;
                const bool faceRow = y == 0 || y == n[1] - 1 || (Dim == 3 && (z == 0 || z == n[Dim - 1] - 1));
                if (cut && !faceRow) {
                    // x relative to cell c, in cells, computed again for each row it cuts: held through the loop, it
                    // kept 2 registers more in the float rates kernel when no row is cut (50 instead of 48, NOTES).
                    Real f[Dim];
                    for (int d = 0; d < Dim; ++d) f[d] = (x[d] - origin[d]) * invCellSize - Real(c[d]);
                    const Real left = radius2 - gap2(f, 1, y - c[1]) - (Dim == 3 ? gap2(f, Dim - 1, z - c[Dim - 1]) : Real(0));
                    if (left <= Real(0)) continue;
                    const Real w = msqrt(left);
                    rowLo = mmax(rowLo, c[0] + static_cast<int>(mfloor(f[0] - w)));
                    rowHi = mmin(rowHi, c[0] + static_cast<int>(mfloor(f[0] + w)));
                    if (rowLo > rowHi) continue;
                }
                int row[Dim];
                row[1] = y;
                if (Dim == 3) row[Dim - 1] = z;
                row[0] = rowLo;
                const int first = linear(row);
                visit(cellStart[first], cellStart[first + (rowHi - rowLo) + 1]);
            }
        }
    }
};

} // namespace sph
