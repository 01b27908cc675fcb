// The cell list finds exactly the pairs that brute force finds, in 2D and 3D, including particles on
// cell faces and particles outside the grid (clamped into the edge cells), with full rows of cells and
// with rows cut to the support sphere, in double and in float far from the origin.
#include <gtest/gtest.h>
#include <array>
#include <random>
#include <set>
#include <utility>
#include "backends/HostBackend.H"
#include "grid/CellGrid.H"

using namespace sph;

// Particles in [offset - 0.1, offset + 1.1]^Dim (some outside the grid over [offset, offset + 1]).
template <int Dim, class Real = double>
void checkAgainstBruteForce(int n, unsigned seed, int cellsPerSupport, bool cutRows = false, double offset = 0) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> uniform(-0.1, 1.1);  // some particles outside [0, 1]
    const double h = 0.04;
    const Real support = Real(2 * h);
    std::vector<Vec<Real, Dim>> x(n);
    for (auto& p : x)
        for (int d = 0; d < Dim; ++d) p[d] = Real(offset + uniform(rng));
    // A few particles exactly on cell faces.
    for (int i = 0; i < 10; ++i)
        for (int d = 0; d < Dim; ++d) x[i][d] = Real(offset + 2 * h * (i % 5));
    const double lo[3] = {offset, offset, offset}, hi[3] = {offset + 1, offset + 1, offset + 1};
    const CellGrid<Real, Dim> grid = CellGrid<Real, Dim>::forSupport(lo, hi, 2 * h, cellsPerSupport);
    auto inGrid = [&](const Vec<Real, Dim>& p) {
        for (int d = 0; d < Dim; ++d)
            if (p[d] < Real(offset) || p[d] > Real(offset + 1)) return false;
        return true;
    };
    std::vector<int> cell(n);
    for (int i = 0; i < n; ++i) cell[i] = grid.clampedIndex(x[i]);
    HostBackend::Array<int> order, cellStart;
    HostBackend::sortByKey(n, grid.cellCount(), cell.data(), order, cellStart);
    // The sort is stable and complete.
    std::vector<int> position(n);
    for (int k = 0; k < n; ++k) position[order.data()[k]] = k;
    for (int k = 1; k < n; ++k) {
        const int a = order.data()[k - 1], b = order.data()[k];
        ASSERT_TRUE(cell[a] < cell[b] || (cell[a] == cell[b] && a < b));
    }

    std::set<std::pair<int, int>> found, expected;
    for (int i = 0; i < n; ++i) {
        int c[Dim];
        grid.decode(cell[i], c);
        grid.forNeighbourRanges(c, cellStart.data(), [&](int begin, int end) {
            for (int k = begin; k < end; ++k) {
                const int j = order.data()[k];
                const Vec<Real, Dim> r = x[i] - x[j];
                if (j != i && dot(r, r) < support * support) found.insert({i, j});
            }
        }, cutRows, x[i]);
    }
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const Vec<Real, Dim> r = x[i] - x[j];
            // Particles outside the grid are clamped into edge cells: brute force counts them the same
            // way only when both are inside, so compare on pairs with both particles in the grid.
            if (j != i && inGrid(x[i]) && inGrid(x[j]) && dot(r, r) < support * support) expected.insert({i, j});
        }
    std::set<std::pair<int, int>> foundInside;
    for (const auto& pr : found) {
        if (inGrid(x[pr.first]) && inGrid(x[pr.second])) foundInside.insert(pr);
        // Symmetric: i finds j exactly when j finds i (momentum conservation depends on it).
        EXPECT_TRUE(found.count({pr.second, pr.first})) << pr.first << " " << pr.second;
    }
    EXPECT_EQ(foundInside, expected);
    EXPECT_GT(expected.size(), std::size_t(n));  // the test is not vacuous
}

TEST(NeighbourGrid, EqualsBruteForce2D) { checkAgainstBruteForce<2>(3000, 1, 1); }
TEST(NeighbourGrid, EqualsBruteForce3D) { checkAgainstBruteForce<3>(4000, 2, 1); }
TEST(NeighbourGrid, HalfSupportCellsEqualBruteForce2D) { checkAgainstBruteForce<2>(3000, 3, 2); }
TEST(NeighbourGrid, HalfSupportCellsEqualBruteForce3D) { checkAgainstBruteForce<3>(4000, 4, 2); }
TEST(NeighbourGrid, RowsCutToTheSupportEqualBruteForce) {
    checkAgainstBruteForce<2>(3000, 5, 2, true);
    checkAgainstBruteForce<3>(4000, 6, 2, true);
    checkAgainstBruteForce<3>(4000, 7, 1, true);
}
TEST(NeighbourGrid, RowsCutToTheSupportEqualBruteForceInFloatFarFromTheOrigin) {
    checkAgainstBruteForce<2, float>(3000, 8, 2, true, 4.0);
    checkAgainstBruteForce<3, float>(4000, 9, 2, true, 4.0);
}

// Cut rows visit about 2/3 of the cells of the full rows around a point (3D, half-support cells): the
// cells the support sphere reaches, found by sampling points over a cell.
TEST(NeighbourGrid, RowsCutToTheSupportVisitTwoThirdsOfTheCells) {
    const double lo[3] = {0, 0, 0}, hi[3] = {1, 1, 1};
    const CellGrid<double, 3> grid = CellGrid<double, 3>::forSupport(lo, hi, 0.1, 2);
    std::vector<int> start(grid.cellCount() + 1);
    for (std::size_t k = 0; k < start.size(); ++k) start[k] = static_cast<int>(k);  // one per cell
    std::mt19937 rng(10);
    std::uniform_real_distribution<double> inCell(0, 1);
    const int centre[3] = {10, 10, 10};
    double cells = 0;
    const int samples = 2000;
    for (int k = 0; k < samples; ++k) {
        Vec<double, 3> x;
        for (int d = 0; d < 3; ++d) x[d] = (centre[d] + inCell(rng)) / grid.invCellSize;
        grid.forNeighbourRanges(centre, start.data(), [&](int begin, int end) { cells += end - begin; }, true, x);
    }
    EXPECT_GT(cells / samples, 0.6 * 125);
    EXPECT_LT(cells / samples, 0.72 * 125);
}

TEST(NeighbourGrid, RowsAreContiguousRanges) {
    const double lo[3] = {0, 0, 0}, hi[3] = {1, 0.5, 0.25};
    const CellGrid<double, 3> grid = CellGrid<double, 3>::covering(lo, hi, 0.1);
    EXPECT_EQ(grid.n[0], 10);
    EXPECT_EQ(grid.n[1], 5);
    EXPECT_EQ(grid.n[2], 3);
    int c[3];
    grid.decode(grid.linear(std::array<int, 3>{7, 3, 2}.data()), c);
    EXPECT_EQ(c[0], 7);
    EXPECT_EQ(c[1], 3);
    EXPECT_EQ(c[2], 2);
    // A corner cell visits 2 x 2 rows (3D: y and z clipped), each one range.
    int corner[3] = {0, 0, 0}, ranges = 0;
    std::vector<int> start(grid.cellCount() + 1, 0);
    grid.forNeighbourRanges(corner, start.data(), [&](int, int) { ++ranges; });
    EXPECT_EQ(ranges, 4);
    // Half-support cells: an interior cell visits 5 x 5 rows of 5 cells each.
    const CellGrid<double, 3> fine = CellGrid<double, 3>::forSupport(lo, hi, 0.1, 2);
    EXPECT_EQ(fine.n[0], 20);
    std::vector<int> fineStart(fine.cellCount() + 1);
    for (std::size_t k = 0; k < fineStart.size(); ++k) fineStart[k] = static_cast<int>(k);  // one per cell
    int interior[3] = {10, 5, 2}, cells = 0;
    ranges = 0;
    fine.forNeighbourRanges(interior, fineStart.data(), [&](int begin, int end) { ++ranges; cells += end - begin; });
    EXPECT_EQ(ranges, 25);
    EXPECT_EQ(cells, 125);
}

// The rows one at a time (CellGrid::rowRange, which the probes' work items take) are forNeighbourRanges' ranges in
// its order, with empty rows where it skips one: at a corner, on a face, inside, and outside the grid; 2D and 3D.
template <int Dim>
void checkRowsOneAtATime(int reach) {
    const double lo[3] = {0, 0, 0}, hi[3] = {1, 0.7, 0.5};
    const CellGrid<double, Dim> grid = CellGrid<double, Dim>::forSupport(lo, hi, 0.2, reach);
    std::vector<int> start(grid.cellCount() + 1);
    for (std::size_t k = 0; k < start.size(); ++k) start[k] = static_cast<int>(3 * k + k % 2);   // uneven cells
    const int points[4][3] = {{0, 0, 0}, {grid.n[0] - 1, 2, grid.n[Dim - 1] - 1}, {3, 3, 2}, {-1, grid.n[1] + 1, 1}};
    for (const auto& c : points) {
        std::vector<std::pair<int, int>> visited, rows;
        grid.forNeighbourRanges(c, start.data(), [&](int begin, int end) { visited.emplace_back(begin, end); });
        for (int q = 0; q < grid.rowCount(); ++q) {
            int begin = -1, end = -1;
            grid.rowRange(c, start.data(), q, begin, end);
            if (end > begin) rows.emplace_back(begin, end);
            else EXPECT_EQ(begin, end);
        }
        EXPECT_EQ(rows, visited) << "cell (" << c[0] << ", " << c[1] << ", " << c[2] << ")";
    }
    EXPECT_EQ(grid.rowCount(), Dim == 2 ? 2 * reach + 1 : (2 * reach + 1) * (2 * reach + 1));
}
TEST(NeighbourGrid, RowsOneAtATimeAreTheQuerysRanges) {
    checkRowsOneAtATime<2>(1);
    checkRowsOneAtATime<2>(2);
    checkRowsOneAtATime<3>(1);
    checkRowsOneAtATime<3>(3);
}

// A grid whose cell count does not fit a cell index is refused with what to change, not wrapped round into a
// negative count (the 412M-particle dam break in its 2.1 x 0.6 x 1.05 m domain: 3221322075 half-support cells, whose
// cellStart asked the H200 for 2^64 - 4294580880 bytes, 2026-12-24); the same
// domain in support-wide cells (8 times fewer) is made.
TEST(NeighbourGrid, TooManyCellsIsAClearError) {
    const double lo[3] = {-0.05, -0.05, -0.05}, hi[3] = {2.05, 0.55, 1.0}, support = 2 * 1.3 * 0.000572;
    try {
        CellGrid<float, 3>::forSupport(lo, hi, support, 2);
        FAIL() << "expected a FatalError";
    } catch (const FatalError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("2825 x 807 x 1413 = 3221322075"), std::string::npos) << what;
        EXPECT_NE(what.find("cellsPerSupport 1"), std::string::npos) << what;
    }
    const CellGrid<float, 3> wide = CellGrid<float, 3>::forSupport(lo, hi, support, 1);
    EXPECT_EQ(wide.cellCount(), wide.n[0] * wide.n[1] * wide.n[2]);
    EXPECT_GT(wide.cellCount(), 400000000);
}

// The skip of a group far from a fluid particle (solver/Rates.H, forEachBoundaryNeighbour): mayFind is false exactly
// where the query would visit no particle for query cells inside the grid, and never false where it would visit one
// for cells up to three outside it (there it looks at the nearest cell inside), with
// particles in a few clusters (walls: most cells of the grid have none around them).
template <int Dim>
void checkMayFind(int cellsPerSupport) {
    std::mt19937 rng(11 + Dim + cellsPerSupport);
    std::uniform_real_distribution<double> uniform(0, 1), spread(-0.03, 0.03);
    const double lo[3] = {0, 0, 0}, hi[3] = {1, 1, 1};
    const CellGrid<double, Dim> grid = CellGrid<double, Dim>::forSupport(lo, hi, 0.08, cellsPerSupport);
    std::vector<int> cell;
    for (int cluster = 0; cluster < 4; ++cluster) {
        Vec<double, Dim> centre;
        for (int d = 0; d < Dim; ++d) centre[d] = uniform(rng);
        for (int k = 0; k < 20; ++k) {
            Vec<double, Dim> x = centre;
            for (int d = 0; d < Dim; ++d) x[d] += spread(rng);
            cell.push_back(grid.clampedIndex(x));
        }
    }
    HostBackend::Array<int> order, cellStart;
    HostBackend::sortByKey(static_cast<int>(cell.size()), grid.cellCount(), cell.data(), order, cellStart);
    const std::vector<unsigned char> occupied = grid.occupiedAround(cellStart.data());
    ASSERT_EQ(occupied.size(), std::size_t(grid.cellCount()));
    int queries = 0, skipped = 0;
    int c[Dim];
    const int zLo = Dim == 3 ? -3 : 0, zHi = Dim == 3 ? grid.n[Dim - 1] + 3 : 1;
    for (int z = zLo; z < zHi; ++z)
        for (int y = -3; y < grid.n[1] + 3; ++y)
            for (int x = -3; x < grid.n[0] + 3; ++x) {
                c[0] = x;
                c[1] = y;
                if (Dim == 3) c[Dim - 1] = z;
                int visited = 0;
                grid.forNeighbourRanges(c, cellStart.data(), [&](int begin, int end) { visited += end - begin; });
                const bool may = grid.mayFind(c, occupied.data());
                bool inside = true;
                for (int d = 0; d < Dim; ++d) inside = inside && c[d] >= 0 && c[d] < grid.n[d];
                // Inside the grid exactly; outside, never a skip that loses a particle.
                if (inside) ASSERT_EQ(may, visited > 0) << "cell " << x << " " << y << " " << (Dim == 3 ? z : 0);
                else if (!may) ASSERT_EQ(visited, 0) << "cell " << x << " " << y << " " << (Dim == 3 ? z : 0);
                ++queries;
                skipped += !may;
            }
    EXPECT_GT(skipped, queries / 2);   // the clusters leave most of the grid empty: the test is not vacuous
    EXPECT_LT(skipped, queries);
}

TEST(NeighbourGrid, MayFindIsFalseExactlyWhereAQueryFindsNothing) {
    checkMayFind<2>(1);
    checkMayFind<2>(2);
    checkMayFind<3>(1);
    checkMayFind<3>(2);
}

// Each pair evaluated once (solver/PairOnceRates.H): the later half of the ranges finds every pair that the full
// ranges find, once, from one of its particles, with particles outside the grid (clamped into its edge cells) too.
template <int Dim>
void checkLaterHalf(int n, unsigned seed, int cellsPerSupport) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> uniform(-0.1, 1.1);
    const double h = 0.04, support2 = 4 * h * h;
    std::vector<Vec<double, Dim>> x(n);
    for (auto& p : x)
        for (int d = 0; d < Dim; ++d) p[d] = uniform(rng);
    const double lo[3] = {0, 0, 0}, hi[3] = {1, 1, 1};
    const CellGrid<double, Dim> grid = CellGrid<double, Dim>::forSupport(lo, hi, 2 * h, cellsPerSupport);
    std::vector<int> key(n);
    for (int i = 0; i < n; ++i) key[i] = grid.clampedIndex(x[i]);
    HostBackend::Array<int> order, cellStart;
    HostBackend::sortByKey(n, grid.cellCount(), key.data(), order, cellStart);
    // Sorted positions and cells, as the engine holds them.
    std::vector<Vec<double, Dim>> xs(n);
    std::vector<int> cell(n);
    for (int k = 0; k < n; ++k) {
        xs[k] = x[order.data()[k]];
        cell[k] = key[order.data()[k]];
    }
    std::set<std::pair<int, int>> full, half;
    for (int i = 0; i < n; ++i) {
        int c[Dim];
        grid.decode(cell[i], c);
        grid.forNeighbourRanges(c, cellStart.data(), [&](int begin, int end) {
            for (int j = begin; j < end; ++j) {
                const Vec<double, Dim> r = xs[i] - xs[j];
                if (j != i && dot(r, r) < support2) full.insert({std::min(i, j), std::max(i, j)});
            }
        });
        grid.forLaterNeighbourRanges(c, cellStart.data(), i, [&](int begin, int end) {
            for (int j = begin; j < end; ++j) {
                ASSERT_NE(j, i);
                const Vec<double, Dim> r = xs[i] - xs[j];
                if (dot(r, r) < support2) EXPECT_TRUE(half.insert({std::min(i, j), std::max(i, j)}).second) << "twice: " << i << " " << j;
            }
        });
    }
    EXPECT_EQ(half, full);
    EXPECT_GT(full.size(), std::size_t(n));   // not vacuous
}

TEST(NeighbourGrid, LaterHalfOfTheRangesFindsEachPairOnce) {
    checkLaterHalf<2>(3000, 21, 1);
    checkLaterHalf<2>(3000, 22, 2);
    checkLaterHalf<3>(4000, 23, 1);
    checkLaterHalf<3>(4000, 24, 2);
}
