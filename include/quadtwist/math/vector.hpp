// quadtwist — the vector forms of the project's math (math/math.hpp, docs/determinism.md): SLEEF's
// deterministic functions on one SIMD register of doubles, for the simulator's lanes
// (src/batch/kernel_impl.hpp). Each returns, lane by lane, the bits of the scalar function of
// math.hpp (tests/math/lanes_test.cpp): SSE2 (2 lanes), AVX (4) and AVX-512 without FMA (8),
// each declared only where the translation unit is compiled for that instruction set.
//
//   sin(v), sincos(v, s, c), log(v), asin(v), atan(v), pow(b, e), cbrt(v)   ≤ 1 ulp, as math.hpp
#pragma once

#include <sleef.h>

namespace quadtwist::math::vec {

#if defined(__SSE2__)
[[gnu::always_inline]] inline void sincos(__m128d v, __m128d& s, __m128d& c) noexcept {
  const Sleef___m128d_2 r = Sleef_cinz_sincosd2_u10sse2(v);
  s = r.x;
  c = r.y;
}
[[nodiscard, gnu::always_inline]] inline __m128d sin(__m128d v) noexcept {
  return Sleef_cinz_sind2_u10sse2(v);
}
[[nodiscard, gnu::always_inline]] inline __m128d log(__m128d v) noexcept {
  return Sleef_cinz_logd2_u10sse2(v);
}
[[nodiscard, gnu::always_inline]] inline __m128d asin(__m128d v) noexcept {
  return Sleef_cinz_asind2_u10sse2(v);
}
[[nodiscard, gnu::always_inline]] inline __m128d atan(__m128d v) noexcept {
  return Sleef_cinz_atand2_u10sse2(v);
}
[[nodiscard, gnu::always_inline]] inline __m128d pow(__m128d b, __m128d e) noexcept {
  return Sleef_cinz_powd2_u10sse2(b, e);
}
[[nodiscard, gnu::always_inline]] inline __m128d cbrt(__m128d v) noexcept {
  return Sleef_cinz_cbrtd2_u10sse2(v);
}
#endif

#if defined(__AVX__)
[[gnu::always_inline]] inline void sincos(__m256d v, __m256d& s, __m256d& c) noexcept {
  const Sleef___m256d_2 r = Sleef_cinz_sincosd4_u10avx(v);
  s = r.x;
  c = r.y;
}
[[nodiscard, gnu::always_inline]] inline __m256d sin(__m256d v) noexcept {
  return Sleef_cinz_sind4_u10avx(v);
}
[[nodiscard, gnu::always_inline]] inline __m256d log(__m256d v) noexcept {
  return Sleef_cinz_logd4_u10avx(v);
}
[[nodiscard, gnu::always_inline]] inline __m256d asin(__m256d v) noexcept {
  return Sleef_cinz_asind4_u10avx(v);
}
[[nodiscard, gnu::always_inline]] inline __m256d atan(__m256d v) noexcept {
  return Sleef_cinz_atand4_u10avx(v);
}
[[nodiscard, gnu::always_inline]] inline __m256d pow(__m256d b, __m256d e) noexcept {
  return Sleef_cinz_powd4_u10avx(b, e);
}
[[nodiscard, gnu::always_inline]] inline __m256d cbrt(__m256d v) noexcept {
  return Sleef_cinz_cbrtd4_u10avx(v);
}
#endif

#if defined(__AVX512F__)
[[gnu::always_inline]] inline void sincos(__m512d v, __m512d& s, __m512d& c) noexcept {
  const Sleef___m512d_2 r = Sleef_cinz_sincosd8_u10avx512fnofma(v);
  s = r.x;
  c = r.y;
}
[[nodiscard, gnu::always_inline]] inline __m512d sin(__m512d v) noexcept {
  return Sleef_cinz_sind8_u10avx512fnofma(v);
}
[[nodiscard, gnu::always_inline]] inline __m512d log(__m512d v) noexcept {
  return Sleef_cinz_logd8_u10avx512fnofma(v);
}
[[nodiscard, gnu::always_inline]] inline __m512d asin(__m512d v) noexcept {
  return Sleef_cinz_asind8_u10avx512fnofma(v);
}
[[nodiscard, gnu::always_inline]] inline __m512d atan(__m512d v) noexcept {
  return Sleef_cinz_atand8_u10avx512fnofma(v);
}
[[nodiscard, gnu::always_inline]] inline __m512d pow(__m512d b, __m512d e) noexcept {
  return Sleef_cinz_powd8_u10avx512fnofma(b, e);
}
[[nodiscard, gnu::always_inline]] inline __m512d cbrt(__m512d v) noexcept {
  return Sleef_cinz_cbrtd8_u10avx512fnofma(v);
}
#endif

}  // namespace quadtwist::math::vec
