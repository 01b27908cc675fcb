// Qualifier macros shared by the CPU (g++/OpenMP) and CUDA (nvcc) builds: every equation is written
// once as a SPH_HD function and compiled for whichever side includes it.
#pragma once

#if defined(__CUDACC__)
#define SPH_HD __host__ __device__
#define SPH_INLINE __forceinline__
// A loop over a compile-time range unrolled, so that arrays it indexes stay in a GPU thread's registers.
#define SPH_UNROLL _Pragma("unroll")
#else
#define SPH_HD
#define SPH_INLINE inline
#define SPH_UNROLL
#endif
