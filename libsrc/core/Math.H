// Precision-exact math calls for host and device: float arguments call the float functions (powf,
// sqrtf, ...), never a silent promotion to double, so the CPU and CUDA builds evaluate the same calls.
#pragma once
#include <cmath>
#include "core/Qualifiers.H"

namespace sph {

SPH_HD SPH_INLINE float msqrt(float x) { return sqrtf(x); }
SPH_HD SPH_INLINE double msqrt(double x) { return sqrt(x); }
// 1/sqrt(x): the device's reciprocal square root (one instruction), the host's 1/sqrt.
template <class Real>
SPH_HD SPH_INLINE Real mrsqrt(Real x) {
#if defined(__CUDA_ARCH__)
    if constexpr (sizeof(Real) == sizeof(float)) return rsqrtf(x);
    else return rsqrt(x);
#else
    return Real(1) / msqrt(x);
#endif
}
SPH_HD SPH_INLINE float mpow(float x, float y) { return powf(x, y); }
SPH_HD SPH_INLINE double mpow(double x, double y) { return pow(x, y); }
SPH_HD SPH_INLINE float mfloor(float x) { return floorf(x); }
SPH_HD SPH_INLINE double mfloor(double x) { return floor(x); }
SPH_HD SPH_INLINE float mabs(float x) { return fabsf(x); }
SPH_HD SPH_INLINE double mabs(double x) { return fabs(x); }
SPH_HD SPH_INLINE float mcos(float x) { return cosf(x); }
SPH_HD SPH_INLINE double mcos(double x) { return cos(x); }
template <class T>
SPH_HD SPH_INLINE T mmax(T a, T b) { return a > b ? a : b; }
template <class T>
SPH_HD SPH_INLINE T mmin(T a, T b) { return a < b ? a : b; }

// Index of the lowest set bit of a non-zero mask (the device's __ffs, the host's ctz).
SPH_HD SPH_INLINE int lowestSetBit(unsigned mask) {
#if defined(__CUDA_ARCH__)
    return __ffs(mask) - 1;
#else
    return __builtin_ctz(mask);
#endif
}

} // namespace sph
