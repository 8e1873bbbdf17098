// quadtwist — the batched kernel (batch_lanes.hpp) on 2 doubles per vector (xsimd::sse2); built
// with -msse2 -ffp-contract=off (bench/batch/CMakeLists.txt), called only where
// __builtin_cpu_supports finds the ISA (docs/performance.md#a-batched-kernel-measured).
#include "batch_lanes.hpp"

namespace quadtwist::batch {

void run_sse2(const KernelArgs& a, Math m) { run_lanes<xsimd::batch<double, xsimd::sse2>>(a, m); }

}  // namespace quadtwist::batch
