// quadtwist tests — math/vector.hpp's 8-lane forms (avx512), built for that instruction set
// and called only where the CPU has it (lanes_isa.hpp).
#include <immintrin.h>

#include "math/lanes_isa_impl.hpp"

namespace quadtwist::test::lanes {

void eval_avx512(Fn f, const double* x, const double* y, int n, double fill_x, double fill_y,
                 double* out) noexcept {
  eval_width<8>(
      f, x, y, n, fill_x, fill_y, out, [](const double* p) { return _mm512_loadu_pd(p); },
      [](double* p, __m512d v) { _mm512_storeu_pd(p, v); });
}

}  // namespace quadtwist::test::lanes
