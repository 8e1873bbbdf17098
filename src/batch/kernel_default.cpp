// quadtwist — the lane kernel in the build's default instruction set (SSE2 on x86-64: 2 lanes);
// kernel_impl.hpp, docs/performance.md#lanes.
#include <xsimd/xsimd.hpp>
#define QUADTWIST_LANE_ARCH xsimd::default_arch
#include "kernel_impl.hpp"

quadtwist::batch::LaneKernel* quadtwist::batch::make_default(const KernelSetup& s) {
  return quadtwist_lanes::make(s);
}
