// The CPU backend: plain host arrays and OpenMP loops. The generic engine (solver/EngineImpl.H) is
// written against this small interface; backends/CudaBackend.cuh provides the same on the device.
#pragma once
#include <algorithm>
#include <cstddef>
#include <vector>
#include "backends/Combinators.H"

namespace sph {

struct HostBackend {
    static constexpr const char* name = "cpu";
    static constexpr int neighbourChunk = 1;   // rates loop: the plain loop is fastest on a CPU (NOTES)
    static constexpr bool cutRows = false;     // full rows: cutting them costs a CPU more than it saves (NOTES)

    template <class T>
    class Array {
    public:
        void resize(std::size_t n) { data_.resize(n); }
        std::size_t size() const { return data_.size(); }
        T* data() { return data_.data(); }
        const T* data() const { return data_.data(); }
        void swap(Array& other) { data_.swap(other.data_); }
        std::size_t bytes() const { return data_.size() * sizeof(T); }
    private:
        std::vector<T> data_;
    };

    // The particle loop. Static chunks of the cell-sorted order keep each thread on neighbouring memory;
    // dynamic scheduling evens out the cost difference between free-surface and interior particles.
    template <class F>
    static void forEach(int n, const F& f) {
#pragma omp parallel for schedule(dynamic, 256)
        for (int i = 0; i < n; ++i) f(i);
    }

    // Raises out[0] and out[1] to the two maxima of f(i) -> (a, b) over i < n (the words start at 0: zero);
    // f may also do the work of a step (backends/Combinators.H, ThenReduce), so the loop is scheduled as forEach's.
    template <class Real, class F>
    static void max2Into(int n, const F& f, Real* out) {
        Real a = out[0], b = out[1];
#pragma omp parallel for reduction(max : a, b) schedule(dynamic, 256)
        for (int i = 0; i < n; ++i) {
            Real ai, bi;
            f(i, ai, bi);
            a = std::max(a, ai);
            b = std::max(b, bi);
        }
        out[0] = a;
        out[1] = b;
    }

    // max2Into for a SplitThenReduce (backends/Combinators.H) whose particles are split into `parts` shares: each
    // particle's shares one after another, joined in the device's order (lane k takes lane k + offset's sum, offset
    // parts/2 first), so that both backends give the same sums for the same split. The CPU itself is best at 1
    // (threadsPerParticle).
    template <class Real, class F>
    static void max2IntoSplit(int n, int parts, const F& f, Real* out) {
        if (parts == 1) return max2Into(n, f, out);
        Real a = out[0], b = out[1];
#pragma omp parallel for reduction(max : a, b) schedule(dynamic, 256)
        for (int i = 0; i < n; ++i) {
            if (f.active()) f.split.finish(i, joinedShares(f.split, i, parts));
            Real ai, bi;
            f.reduction(i, ai, bi);
            a = std::max(a, ai);
            b = std::max(b, bi);
        }
        out[0] = a;
        out[1] = b;
    }
    // A split step with nothing to reduce: split.finish(i, the shares of i joined as max2IntoSplit joins them).
    template <class Split>
    static void forEachSplit(int n, int parts, const Split& split) {
#pragma omp parallel for schedule(dynamic, 256)
        for (int i = 0; i < n; ++i) split.finish(i, joinedShares(split, i, parts));
    }
    // The shares of i, met in the device's tree (pairs `offset` apart, offset halving), so both backends add alike.
    template <class Split>
    static typename Split::Partial joinedShares(const Split& split, int i, int parts) {
        if (parts == 1) return split.partial(i, 0, 1);
        typename Split::Partial share[maxThreadsPerParticle];
        for (int part = 0; part < parts; ++part) share[part] = split.partial(i, part, parts);
        for (int offset = parts / 2; offset > 0; offset /= 2)
            for (int part = 0; part < offset; ++part) Split::add(share[part], share[part + offset]);
        return share[0];
    }
    // Threads that share a particle's rates when the scene does not say: one (a CPU core has no idle lanes).
    static int threadsPerParticle(int /*n*/) { return 1; }
    static long long residentThreads() { return 0; }   // the host splits no particle's work over threads

    template <class T>
    static void zero(Array<T>& a, std::size_t first, std::size_t count) { std::fill_n(a.data() + first, count, T{}); }

    // Host memory a copy from the device may land in without a wait (pinned on the device backend).
    template <class T>
    using HostBuffer = std::vector<T>;
    // The first count elements of a into h, without waiting on the device backend (here at once).
    template <class T>
    static void downloadAsync(const Array<T>& a, std::size_t count, HostBuffer<T>& h) { h.assign(a.data(), a.data() + count); }
    // Waits for everything queued (nothing is, here).
    static void synchronize() {}

    // A few words to the host (the device backend waits here for what was queued before).
    template <class T>
    static void read(const Array<T>& a, T* host) { std::copy(a.data(), a.data() + a.size(), host); }

    // Stable counting sort by key in [0, nKeys): order[k] is the k-th particle in key order (ties in
    // index order), cellStart[c] the first sorted position of key c, cellStart[nKeys] = n. Serial and
    // O(n + nKeys): a few percent of a step even at a million particles. The engine's form takes its
    // scratch, as the device's sort does; the host's needs none kept.
    struct SortScratch {
        std::size_t bytes() const { return 0; }
        static double bytesFor(double /*n*/, double /*nKeys*/) { return 0; }
    };
    static void sortByKey(int n, int nKeys, const int* key, Array<int>& order, Array<int>& cellStart, SortScratch&) {
        sortByKey(n, nKeys, key, order, cellStart);
    }
    static void sortByKey(int n, int nKeys, const int* key, Array<int>& order, Array<int>& cellStart) {
        order.resize(n);
        cellStart.resize(std::size_t(nKeys) + 1);
        int* start = cellStart.data();
        std::fill(start, start + nKeys + 1, 0);
        for (int i = 0; i < n; ++i) ++start[key[i] + 1];
        for (int c = 0; c < nKeys; ++c) start[c + 1] += start[c];
        std::vector<int> next(start, start + nKeys);
        int* o = order.data();
        for (int i = 0; i < n; ++i) o[next[key[i]]++] = i;
    }

    // A fixed sequence of loops, which the device backend records once and replays (CudaBackend::Sequence).
    struct Sequence {
        void reset() {}
        template <class F>
        void run(const F& enqueue) { enqueue(); }
    };

    template <class T>
    static void upload(Array<T>& a, const std::vector<T>& host) {
        a.resize(host.size());
        std::copy(host.begin(), host.end(), a.data());
    }
    template <class T>
    static void download(const Array<T>& a, std::vector<T>& host) {
        host.resize(a.size());
        if (a.size()) std::copy(a.data(), a.data() + a.size(), host.data());
    }
};

} // namespace sph
