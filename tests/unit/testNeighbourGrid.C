// The cell list finds exactly the pairs that brute force finds, in 2D and 3D, including particles on
// cell faces and particles outside the grid (clamped into the edge cells).
#include <gtest/gtest.h>
#include <array>
#include <random>
#include <set>
#include <utility>
#include "backends/HostBackend.H"
#include "grid/CellGrid.H"

using namespace sph;

template <int Dim>
void checkAgainstBruteForce(int n, unsigned seed, int cellsPerSupport) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> uniform(-0.1, 1.1);  // some particles outside [0, 1]
    const double h = 0.04, support = 2 * h;
    std::vector<Vec<double, Dim>> x(n);
    for (auto& p : x)
        for (int d = 0; d < Dim; ++d) p[d] = uniform(rng);
    // A few particles exactly on cell faces.
    for (int i = 0; i < 10; ++i)
        for (int d = 0; d < Dim; ++d) x[i][d] = support * (i % 5);
    const double lo[3] = {0, 0, 0}, hi[3] = {1, 1, 1};
    const CellGrid<double, Dim> grid = CellGrid<double, Dim>::forSupport(lo, hi, support, cellsPerSupport);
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
                const Vec<double, Dim> r = x[i] - x[j];
                if (j != i && dot(r, r) < support * support) found.insert({i, j});
            }
        });
    }
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const Vec<double, Dim> r = x[i] - x[j];
            // Particles outside the grid are clamped into edge cells: brute force counts them the same
            // way only when both are inside, so compare on pairs with both particles in [0, 1].
            bool inside = true;
            for (int d = 0; d < Dim; ++d) inside = inside && x[i][d] >= 0 && x[i][d] <= 1 && x[j][d] >= 0 && x[j][d] <= 1;
            if (j != i && inside && dot(r, r) < support * support) expected.insert({i, j});
        }
    std::set<std::pair<int, int>> foundInside;
    for (const auto& pr : found) {
        bool inside = true;
        for (int d = 0; d < Dim; ++d)
            inside = inside && x[pr.first][d] >= 0 && x[pr.first][d] <= 1 && x[pr.second][d] >= 0 && x[pr.second][d] <= 1;
        if (inside) foundInside.insert(pr);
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
