#include "setup/SampleElimination.H"
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include "setup/Geometry.H"

namespace sph {

namespace {

// The candidates by the cells of a grid of spacing `cell`.
class CellGrid {
public:
    CellGrid(const std::vector<BoundaryParticle>& points, double cell) : points_(points), cell_(cell) {
        for (std::size_t i = 0; i < points.size(); ++i) cells_[key(coords(points[i].x))].push_back(i);
    }
    // f(j, distance) for every other candidate j within `radius` of candidate i.
    template <class F>
    void forNeighbours(std::size_t i, double radius, F f) const {
        const std::array<long long, 3> c = coords(points_[i].x);
        for (long long a = -1; a <= 1; ++a)
            for (long long b = -1; b <= 1; ++b)
                for (long long d = -1; d <= 1; ++d) {
                    const auto it = cells_.find(key({c[0] + a, c[1] + b, c[2] + d}));
                    if (it == cells_.end()) continue;
                    for (std::size_t j : it->second) {
                        if (j == i) continue;
                        const double r = norm(points_[j].x - points_[i].x);
                        if (r < radius) f(j, r);
                    }
                }
    }

private:
    std::array<long long, 3> coords(const Point& x) const {
        return {static_cast<long long>(std::floor(x[0] / cell_)), static_cast<long long>(std::floor(x[1] / cell_)),
                static_cast<long long>(std::floor(x[2] / cell_))};
    }
    static std::uint64_t key(const std::array<long long, 3>& c) {
        const std::uint64_t mask = (1u << 21) - 1;
        return ((std::uint64_t(c[0]) & mask) << 42) | ((std::uint64_t(c[1]) & mask) << 21) |
               (std::uint64_t(c[2]) & mask);
    }
    const std::vector<BoundaryParticle>& points_;
    double cell_;
    std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells_;
};

// A max-heap of the candidates by weight that can lower one's weight in place.
class WeightHeap {
public:
    explicit WeightHeap(const std::vector<double>& weight) : w_(weight), heap_(weight.size()), at_(weight.size()) {
        for (std::size_t i = 0; i < heap_.size(); ++i) heap_[i] = at_[i] = i;
        for (std::size_t i = heap_.size() / 2; i-- > 0;) down(i);
    }
    std::size_t pop() {
        const std::size_t top = heap_[0];
        place(0, heap_.back());
        heap_.pop_back();
        at_[top] = npos;
        if (!heap_.empty()) down(0);
        return top;
    }
    void lower(std::size_t i, double by) {
        w_[i] -= by;
        if (at_[i] != npos) down(at_[i]);
    }
    bool contains(std::size_t i) const { return at_[i] != npos; }

private:
    static constexpr std::size_t npos = std::size_t(-1);
    void place(std::size_t slot, std::size_t i) {
        heap_[slot] = i;
        at_[i] = slot;
    }
    void down(std::size_t slot) {
        const std::size_t i = heap_[slot];
        for (;;) {
            std::size_t child = 2 * slot + 1;
            if (child >= heap_.size()) break;
            if (child + 1 < heap_.size() && w_[heap_[child + 1]] > w_[heap_[child]]) ++child;
            if (!(w_[heap_[child]] > w_[i])) break;
            place(slot, heap_[child]);
            slot = child;
        }
        place(slot, i);
    }
    std::vector<double> w_;
    std::vector<std::size_t> heap_, at_;
};

} // namespace

std::vector<std::size_t> eliminateSamples(const std::vector<BoundaryParticle>& candidates, std::size_t keep,
                                          double area) {
    const std::size_t n = candidates.size();
    std::vector<std::size_t> kept;
    if (keep >= n) {
        for (std::size_t i = 0; i < n; ++i) kept.push_back(i);
        return kept;
    }
    // Yuksel's weight (1 - d / 2 r_max)^8, the distance clamped below at r_min so that near pairs do not dominate.
    const double rMax = std::sqrt(area / (2 * std::sqrt(3.0) * keep)), reach = 2 * rMax;
    const double rMin = rMax * (1 - std::pow(double(keep) / n, 1.5)) * 0.65;
    auto weight = [&](double d) { return std::pow(1 - std::max(d, rMin) / reach, 8); };
    auto facing = [&](std::size_t i, std::size_t j) { return dot(candidates[i].normal, candidates[j].normal) > -0.5; };
    const CellGrid grid(candidates, reach);
    std::vector<double> w(n, 0.0);
    for (std::size_t i = 0; i < n; ++i)
        grid.forNeighbours(i, reach, [&](std::size_t j, double d) {
            if (facing(i, j)) w[i] += weight(d);
        });
    WeightHeap heap(w);
    for (std::size_t left = n; left > keep; --left) {
        const std::size_t i = heap.pop();
        grid.forNeighbours(i, reach, [&](std::size_t j, double d) {
            if (heap.contains(j) && facing(i, j)) heap.lower(j, weight(d));
        });
    }
    for (std::size_t i = 0; i < n; ++i)
        if (heap.contains(i)) kept.push_back(i);
    return kept;
}

} // namespace sph
