// quadtwist — the batched calls of math/math.hpp: several arguments in SLEEF's vector forms,
// four lanes in AVX where the CPU has it (batched_avx.cpp), else two in SSE2; every lane has the
// bits of the scalar function (tests/math/lanes_test.cpp), so a batched call and the scalar
// calls it replaces give the same outputs.
#include "quadtwist/math/math.hpp"

#if defined(__x86_64__)
#include "quadtwist/math/vector.hpp"
#endif

namespace quadtwist::math {

#if defined(__x86_64__)
namespace detail {
void sincos4_avx(const double* x, double* s, double* c) noexcept;
void sin4_avx(const double* x, double* y) noexcept;
void log4_avx(const double* x, double* y) noexcept;
void cbrt4_avx(const double* x, double* y) noexcept;
}  // namespace detail

namespace {

void sincos4_sse2(const double* x, double* s, double* c) noexcept {
  for (int i = 0; i < 4; i += 2) {
    __m128d vs, vc;
    vec::sincos(_mm_loadu_pd(x + i), vs, vc);
    _mm_storeu_pd(s + i, vs);
    _mm_storeu_pd(c + i, vc);
  }
}
void sin4_sse2(const double* x, double* y) noexcept {
  for (int i = 0; i < 4; i += 2) _mm_storeu_pd(y + i, vec::sin(_mm_loadu_pd(x + i)));
}
void log4_sse2(const double* x, double* y) noexcept {
  for (int i = 0; i < 4; i += 2) _mm_storeu_pd(y + i, vec::log(_mm_loadu_pd(x + i)));
}
void cbrt4_sse2(const double* x, double* y) noexcept {
  for (int i = 0; i < 4; i += 2) _mm_storeu_pd(y + i, vec::cbrt(_mm_loadu_pd(x + i)));
}

/// Four lanes a call, picked once for this CPU.
struct Calls {
  void (*sincos4)(const double*, double*, double*) noexcept;
  void (*sin4)(const double*, double*) noexcept;
  void (*log4)(const double*, double*) noexcept;
  void (*cbrt4)(const double*, double*) noexcept;
};
Calls pick() noexcept {
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx")) {
    return {&detail::sincos4_avx, &detail::sin4_avx, &detail::log4_avx, &detail::cbrt4_avx};
  }
  return {&sincos4_sse2, &sin4_sse2, &log4_sse2, &cbrt4_sse2};
}
const Calls kCalls = pick();

/// f over n values, four at a time (the last call's unused lanes hold 1.0).
template <class F>
void each4(const double* x, double* y, int n, F f) noexcept {
  for (int i = 0; i < n; i += 4) {
    const int m = n - i < 4 ? n - i : 4;
    if (m == 4) {
      f(x + i, y + i);
      continue;
    }
    double a[4] = {1.0, 1.0, 1.0, 1.0}, r[4];
    for (int l = 0; l < m; ++l) a[l] = x[i + l];
    f(a, r);
    for (int l = 0; l < m; ++l) y[i + l] = r[l];
  }
}

}  // namespace

void sincos_n(const double* x, double* s, double* c, int n) noexcept {
  if (n == 3) {  // sincos3, the plant's angles in every RK4 stage: unrolled
    const double a[4] = {x[0], x[1], x[2], 0.0};
    double vs[4], vc[4];
    kCalls.sincos4(a, vs, vc);
    s[0] = vs[0];
    s[1] = vs[1];
    s[2] = vs[2];
    c[0] = vc[0];
    c[1] = vc[1];
    c[2] = vc[2];
    return;
  }
  for (int i = 0; i < n; i += 4) {
    const int m = n - i < 4 ? n - i : 4;
    double a[4] = {}, vs[4], vc[4];
    for (int l = 0; l < m; ++l) a[l] = x[i + l];
    kCalls.sincos4(a, vs, vc);
    for (int l = 0; l < m; ++l) {
      s[i + l] = vs[l];
      c[i + l] = vc[l];
    }
  }
}

void sin_n(const double* x, double* y, int n) noexcept { each4(x, y, n, kCalls.sin4); }

void log_n(const double* x, double* y, int n) noexcept { each4(x, y, n, kCalls.log4); }

void pow_two_thirds3(const double (&x)[3], double (&y)[3]) noexcept {
  double a[4] = {}, r[4];
  for (int i = 0; i < 3; ++i) {
    const double v = x[i] < 0.0 ? -x[i] : x[i];
    // Outside [2^-500, 2^500] pow_two_thirds scales first: the scalar form there.
    if (v > 0x1p500 || (v < 0x1p-500 && v > 0.0)) {
      for (int j = 0; j < 3; ++j) y[j] = pow_two_thirds(x[j]);
      return;
    }
    a[i] = v * v;
  }
  kCalls.cbrt4(a, r);
  for (int i = 0; i < 3; ++i) y[i] = r[i];
}
#else
void sincos_n(const double* x, double* s, double* c, int n) noexcept {
  for (int i = 0; i < n; ++i) sincos(x[i], s[i], c[i]);
}
void sin_n(const double* x, double* y, int n) noexcept {
  for (int i = 0; i < n; ++i) y[i] = sin(x[i]);
}
void log_n(const double* x, double* y, int n) noexcept {
  for (int i = 0; i < n; ++i) y[i] = log(x[i]);
}
void pow_two_thirds3(const double (&x)[3], double (&y)[3]) noexcept {
  for (int i = 0; i < 3; ++i) y[i] = pow_two_thirds(x[i]);
}
#endif

}  // namespace quadtwist::math
