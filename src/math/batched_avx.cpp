// quadtwist — the batched calls of math/math.hpp in AVX, four lanes a call (batched.cpp calls
// them only where the CPU has AVX). Built with -mavx; it defines these functions only, so no
// code for AVX stands in for the library's own.
#include <immintrin.h>

#include "quadtwist/math/vector.hpp"

namespace quadtwist::math::detail {

void sincos4_avx(const double* x, double* s, double* c) noexcept {
  __m256d vs, vc;
  vec::sincos(_mm256_loadu_pd(x), vs, vc);
  _mm256_storeu_pd(s, vs);
  _mm256_storeu_pd(c, vc);
}

void sin4_avx(const double* x, double* y) noexcept {
  _mm256_storeu_pd(y, vec::sin(_mm256_loadu_pd(x)));
}

void log4_avx(const double* x, double* y) noexcept {
  _mm256_storeu_pd(y, vec::log(_mm256_loadu_pd(x)));
}

void cbrt4_avx(const double* x, double* y) noexcept {
  _mm256_storeu_pd(y, vec::cbrt(_mm256_loadu_pd(x)));
}

}  // namespace quadtwist::math::detail
