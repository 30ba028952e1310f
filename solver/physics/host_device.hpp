// The one place the host/device qualifier macros are defined. Physics headers use them so that
// the same function compiles for the CPU (OpenMP) and the GPU (CUDA).
#pragma once

#if defined(__CUDACC__)
#define SCREE_HOSTDEVICE __host__ __device__
#define SCREE_FORCEINLINE __forceinline__
#else
#define SCREE_HOSTDEVICE
#define SCREE_FORCEINLINE inline __attribute__((always_inline))
#endif
