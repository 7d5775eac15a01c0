#pragma once

// kernels_isa.cpp is compiled into one symbol per path: hdrl_kernels_sse2, hdrl_kernels_avx2...
// The library's own compilation of it is the baseline path, HDRL_BASELINE_KERNEL_PATH (sse2,
// neon or native); CMake defines HDRL_HAVE_KERNELS_AVX2 and _AVX512 for the wider paths it built.

#include "hdrl/hdc/kernels.hpp"

#define HDRL_KERNEL_PATH_SYMBOL_(path) hdrl_kernels_##path
#define HDRL_KERNEL_PATH_SYMBOL(path) HDRL_KERNEL_PATH_SYMBOL_(path)

extern "C" {
extern const hdrl::KernelPath HDRL_KERNEL_PATH_SYMBOL(HDRL_BASELINE_KERNEL_PATH);
#ifdef HDRL_HAVE_KERNELS_AVX2
extern const hdrl::KernelPath hdrl_kernels_avx2;
#endif
#ifdef HDRL_HAVE_KERNELS_AVX512
extern const hdrl::KernelPath hdrl_kernels_avx512;
#endif
}
