// The second pass of a sum spread over many work items: out row r is the sum of the `rowsPerSum` rows of `in` from
// r * rowsPerSum on (fewer where `inRows` ends first), `width` doubles each, added in order. A GPU thread runs a
// loop at the latency of its loads, so a long serial sum (a probe's hundreds of candidates, a forces item's 64
// particles) is first cut into short ones that run side by side, then added up here; the order of the additions
// is fixed, so a backend's result does not change from run to run.
#pragma once
#include "core/Qualifiers.H"

namespace sph {

struct SumRows {
    const double* in;
    double* out;
    int width;
    int rowsPerSum;
    int inRows;

    // A column at a time into a register: adding into out itself made every addition wait for a load and a store
    // of device memory (0.8 ms a forces call on an H100, 2026-12-24), where the column's loads can all be in flight.
    SPH_HD void operator()(int r) const {
        const int first = r * rowsPerSum, last = first + rowsPerSum < inRows ? first + rowsPerSum : inRows;
        for (int w = 0; w < width; ++w) {
            double sum = 0;
            for (int row = first; row < last; ++row) sum += in[row * width + w];
            out[r * width + w] = sum;
        }
    }
};

} // namespace sph
