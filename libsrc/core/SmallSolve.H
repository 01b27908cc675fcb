// A small dense linear solve, A x = b for N up to 4, in registers: Gaussian elimination with partial pivoting
// whose row exchanges are selects between fixed rows (every index is known at compile time once the loops are
// unrolled, so a GPU thread keeps the matrix in registers instead of its local memory). For the first-order
// corrected interpolations of the boundary kinds (boundaries/MdbcWall.H), on the host and the device alike.
#pragma once
#include "core/Math.H"
#include "core/Qualifiers.H"

namespace sph {

// Solves A x = b in place (A and b are overwritten) and returns |det A|, the product of the pivots' magnitudes;
// a singular A gives 0 and x undefined.
template <int N, class Real>
SPH_HD SPH_INLINE Real solveSmall(Real (&A)[N][N], Real (&b)[N], Real (&x)[N]) {
    Real determinant = Real(1);
SPH_UNROLL
    for (int c = 0; c < N; ++c) {
SPH_UNROLL
        for (int r = c + 1; r < N; ++r) {
            const bool larger = mabs(A[r][c]) > mabs(A[c][c]);
SPH_UNROLL
            for (int k = c; k < N; ++k) {
                const Real upper = A[c][k], lower = A[r][k];
                A[c][k] = larger ? lower : upper;
                A[r][k] = larger ? upper : lower;
            }
            const Real upper = b[c], lower = b[r];
            b[c] = larger ? lower : upper;
            b[r] = larger ? upper : lower;
        }
        determinant *= mabs(A[c][c]);
        if (determinant == Real(0)) return Real(0);
        const Real inverse = Real(1) / A[c][c];
SPH_UNROLL
        for (int r = c + 1; r < N; ++r) {
            const Real factor = A[r][c] * inverse;
SPH_UNROLL
            for (int k = c + 1; k < N; ++k) A[r][k] -= factor * A[c][k];
            b[r] -= factor * b[c];
        }
    }
SPH_UNROLL
    for (int r = N - 1; r >= 0; --r) {
        Real sum = b[r];
SPH_UNROLL
        for (int k = r + 1; k < N; ++k) sum -= A[r][k] * x[k];
        x[r] = sum / A[r][r];
    }
    return determinant;
}

} // namespace sph
