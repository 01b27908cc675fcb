// Additions to memory that other threads add to at the same time: a pair evaluated once gives its second particle's
// share to that particle's sums (solver/PairOnceRates.H). The order in which the shares arrive varies from run to
// run on both backends, and float addition is not associative: such sums do not repeat bit for bit.
#pragma once
#include "core/Qualifiers.H"
#include "core/Vec.H"

namespace sph {

template <class Real>
SPH_HD SPH_INLINE void atomicAddTo(Real* sum, Real value) {
#if defined(__CUDA_ARCH__)
    atomicAdd(sum, value);
#else
#pragma omp atomic
    *sum += value;
#endif
}

// The slots of a record; on Hopper one vector atomic for a float record (sm_90's float4 atomicAdd: the slots one
// by one took 1.6 times as long in tests/gpu/scatter/scatterCost.cu, NOTES).
template <class Real>
SPH_HD SPH_INLINE void atomicAddTo(Packed4<Real>* sum, const Packed4<Real>& value) {
#if defined(__CUDA_ARCH__) && __CUDA_ARCH__ >= 900
    if constexpr (sizeof(Real) == sizeof(float))
        atomicAdd(reinterpret_cast<float4*>(sum), make_float4(value.v[0], value.v[1], value.v[2], value.v[3]));
    else
#endif
        for (int k = 0; k < 4; ++k) atomicAddTo(&sum->v[k], value.v[k]);
}

} // namespace sph
