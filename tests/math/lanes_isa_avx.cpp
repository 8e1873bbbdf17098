// quadtwist tests — math/vector.hpp's 4-lane forms (avx), built for that instruction set
// and called only where the CPU has it (lanes_isa.hpp).
#include <immintrin.h>

#include "math/lanes_isa_impl.hpp"

namespace quadtwist::test::lanes {

void eval_avx(Fn f, const double* x, const double* y, int n, double fill_x, double fill_y,
              double* out) noexcept {
  eval_width<4>(
      f, x, y, n, fill_x, fill_y, out, [](const double* p) { return _mm256_loadu_pd(p); },
      [](double* p, __m256d v) { _mm256_storeu_pd(p, v); });
}

}  // namespace quadtwist::test::lanes
