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

    SPH_HD void operator()(int r) const {
        double* o = out + r * width;
        for (int w = 0; w < width; ++w) o[w] = 0;
        const int last = (r + 1) * rowsPerSum < inRows ? (r + 1) * rowsPerSum : inRows;
        for (int row = r * rowsPerSum; row < last; ++row)
            for (int w = 0; w < width; ++w) o[w] += in[row * width + w];
    }
};

} // namespace sph
