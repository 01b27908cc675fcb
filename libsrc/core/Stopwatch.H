// Wall-clock seconds since a start: what the solver's summary, the benchmarks and the decomposed runs' timers
// all read (one clock, steady: it never jumps with the system time).
#pragma once
#include <chrono>

namespace sph {

class Stopwatch {
public:
    Stopwatch() : start_(std::chrono::steady_clock::now()) {}
    double seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }

    // Runs f and adds its wall time to `into`.
    template <class F>
    static void add(double& into, F&& f) {
        const Stopwatch watch;
        f();
        into += watch.seconds();
    }

private:
    std::chrono::steady_clock::time_point start_;
};

} // namespace sph
