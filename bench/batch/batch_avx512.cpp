// quadtwist — the batched kernel (batch_lanes.hpp) on 8 doubles per vector (xsimd::avx512f); built
// with -mavx512f -ffp-contract=off (bench/batch/CMakeLists.txt), called only where
// __builtin_cpu_supports finds the ISA (docs/performance.md#a-batched-kernel-measured).
#include "batch_lanes.hpp"

namespace quadtwist::batch {

void run_avx512(const KernelArgs& a, Math m) {
  run_lanes<xsimd::batch<double, xsimd::avx512f>>(a, m);
}

}  // namespace quadtwist::batch
