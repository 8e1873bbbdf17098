// quadtwist — the lane kernel in AVX2 (4 lanes), built with -mavx2 -ffp-contract=off and called
// only where the CPU has AVX2 (lanes.cpp); kernel_impl.hpp, docs/performance.md#lanes. Elsewhere
// (another architecture) make_avx2 returns null.
#include "kernel.hpp"

#if defined(__AVX2__)
#include <xsimd/xsimd.hpp>
#define QUADTWIST_LANE_ARCH xsimd::avx2
#include "kernel_impl.hpp"

quadtwist::batch::LaneKernel* quadtwist::batch::make_avx2(const KernelSetup& s) {
  return quadtwist_lanes::make(s);
}
#else
quadtwist::batch::LaneKernel* quadtwist::batch::make_avx2(const KernelSetup& /*s*/) {
  return nullptr;
}
#endif
