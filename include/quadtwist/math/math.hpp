// quadtwist — the project's math (docs/determinism.md): every transcendental function on the
// path from a scenario to its outputs (plant, reference, disturbance, wind, rotors, sensors,
// random normals, controllers, metrics) goes through this header, so a scenario and its seed
// give the same bits on every x86-64 CPU, every libc and every lane width.
//
// Over SLEEF's deterministic functions (the `Sleef_cinz_…` family: the same bits on every
// platform and every vector width, no FMA used), the 1.0-ulp variants (`u10`). The scalar
// functions here are SLEEF's pure-C ones (`…d1_u10purec`), which return the same bits as the
// SSE2, AVX and AVX-512 lanes of src/batch/ (tests/math/lanes_test.cpp). sqrt stays the IEEE
// one (exact) and is not here.
//
//   sin, cos, sincos, tan, asin, acos, atan, atan2, exp, expm1, log, log10, pow, cbrt   ≤ 1 ulp
//   pow_two_thirds(x) = |x|^(2/3) = cbrt(x·x)   (docs/decisions.md, decision 158)
//
// The embeddable law takes its math as a policy of its templates (embedded/scalar.hpp):
// `LawMath` below is the host's (SLEEF, double and float); a flight computer keeps the
// target's libm (embedded::BuiltinMath).
#pragma once

#include <sleef.h>

namespace quadtwist::math {

// ---- double ------------------------------------------------------------------------------
[[nodiscard, gnu::always_inline]] inline double sin(double x) noexcept {
  return Sleef_cinz_sind1_u10purec(x);
}
[[nodiscard, gnu::always_inline]] inline double cos(double x) noexcept {
  return Sleef_cinz_cosd1_u10purec(x);
}
/// s = sin x, c = cos x, one argument reduction.
[[gnu::always_inline]] inline void sincos(double x, double& s, double& c) noexcept {
  const Sleef_double_2 r = Sleef_cinz_sincosd1_u10purec(x);
  s = r.x;
  c = r.y;
}
// ---- batched: several arguments in one vector call (src/math/batched.cpp) ----------------
// Four lanes a call where the CPU has AVX, else SSE2; each result has the bits of the scalar
// function above, so a batched call gives the outputs of the scalar calls it replaces.
/// s[i] = sin x[i], c[i] = cos x[i] for i < n: sincos's bits.
void sincos_n(const double* x, double* s, double* c, int n) noexcept;
/// The plant's three attitude angles: sincos_n of three.
[[gnu::always_inline]] inline void sincos3(const double (&x)[3], double (&s)[3],
                                           double (&c)[3]) noexcept {
  sincos_n(x, s, c, 3);
}
/// y[i] = sin x[i] for i < n (a disturbance's sines): sin's bits.
void sin_n(const double* x, double* y, int n) noexcept;
/// y[i] = log x[i] for i < n (Box–Muller's radii): log's bits.
void log_n(const double* x, double* y, int n) noexcept;
/// y[i] = pow_two_thirds(x[i]) for i < 3 (three axes' |ė|^(2/3)): pow_two_thirds's bits.
void pow_two_thirds3(const double (&x)[3], double (&y)[3]) noexcept;
[[nodiscard, gnu::always_inline]] inline double tan(double x) noexcept {
  return Sleef_cinz_tand1_u10purec(x);
}
[[nodiscard, gnu::always_inline]] inline double asin(double x) noexcept {
  return Sleef_cinz_asind1_u10purec(x);
}
[[nodiscard, gnu::always_inline]] inline double acos(double x) noexcept {
  return Sleef_cinz_acosd1_u10purec(x);
}
[[nodiscard, gnu::always_inline]] inline double atan(double x) noexcept {
  return Sleef_cinz_atand1_u10purec(x);
}
/// atan(y/x) in the quadrant of (x, y) [rad].
[[nodiscard, gnu::always_inline]] inline double atan2(double y, double x) noexcept {
  return Sleef_cinz_atan2d1_u10purec(y, x);
}
[[nodiscard, gnu::always_inline]] inline double exp(double x) noexcept {
  return Sleef_cinz_expd1_u10purec(x);
}
[[nodiscard, gnu::always_inline]] inline double log(double x) noexcept {
  return Sleef_cinz_logd1_u10purec(x);
}
[[nodiscard, gnu::always_inline]] inline double log10(double x) noexcept {
  return Sleef_cinz_log10d1_u10purec(x);
}
/// e^x − 1, accurate near x = 0.
[[nodiscard, gnu::always_inline]] inline double expm1(double x) noexcept {
  return Sleef_cinz_expm1d1_u10purec(x);
}
[[nodiscard, gnu::always_inline]] inline double pow(double b, double e) noexcept {
  return Sleef_cinz_powd1_u10purec(b, e);
}
[[nodiscard, gnu::always_inline]] inline double cbrt(double x) noexcept {
  return Sleef_cinz_cbrtd1_u10purec(x);
}

/// |x|^(2/3), the exponent α2 = 2α1/(1 + α1) of eq. (9) at the paper's α1 = ½
/// (docs/decisions.md, decision 158): cbrt(x·x), within about 1 ulp of the exact value, where
/// pow(|x|, 2.0/3) is a different function (2.0/3 is not 2/3). Where x·x would overflow or lose
/// bits to underflow (|x| outside [2^-500, 2^500]) |x| is first scaled by 2^∓600, exactly, and
/// the result by 2^±400: cbrt((|x| 2^-600)²) 2^400 = |x|^(2/3).
[[nodiscard, gnu::always_inline]] inline double pow_two_thirds(double x) noexcept {
  double a = x < 0.0 ? -x : x;
  if (a > 0x1p500) {
    a *= 0x1p-600;
    return cbrt(a * a) * 0x1p400;
  }
  if (a < 0x1p-500 && a > 0.0) {
    a *= 0x1p600;
    return cbrt(a * a) * 0x1p-400;
  }
  return cbrt(a * a);
}

// ---- float (the embeddable law's host instantiation) ---------------------------------------
[[nodiscard, gnu::always_inline]] inline float sin(float x) noexcept {
  return Sleef_cinz_sinf1_u10purec(x);
}
[[nodiscard, gnu::always_inline]] inline float cos(float x) noexcept {
  return Sleef_cinz_cosf1_u10purec(x);
}
[[nodiscard, gnu::always_inline]] inline float asin(float x) noexcept {
  return Sleef_cinz_asinf1_u10purec(x);
}
[[nodiscard, gnu::always_inline]] inline float atan(float x) noexcept {
  return Sleef_cinz_atanf1_u10purec(x);
}
[[nodiscard, gnu::always_inline]] inline float pow(float b, float e) noexcept {
  return Sleef_cinz_powf1_u10purec(b, e);
}
[[nodiscard, gnu::always_inline]] inline float cbrt(float x) noexcept {
  return Sleef_cinz_cbrtf1_u10purec(x);
}

/// The embeddable law's math policy on the host (embedded/scalar.hpp, docs/embedded.md#math):
/// the functions above for float and double; a lane type's own (its LaneOps) otherwise.
struct LawMath {
  template <class T>
  [[nodiscard, gnu::always_inline]] static T sin(const T& v) noexcept {
    return math::sin(v);
  }
  template <class T>
  [[nodiscard, gnu::always_inline]] static T cos(const T& v) noexcept {
    return math::cos(v);
  }
  template <class T>
  [[nodiscard, gnu::always_inline]] static T asin(const T& v) noexcept {
    return math::asin(v);
  }
  template <class T>
  [[nodiscard, gnu::always_inline]] static T atan(const T& v) noexcept {
    return math::atan(v);
  }
  template <class T, class E>
  [[nodiscard, gnu::always_inline]] static T pow(const T& b, const E& e) noexcept {
    return math::pow(b, static_cast<T>(e));
  }
  template <class T>
  [[nodiscard, gnu::always_inline]] static T pow_two_thirds(const T& v) noexcept {
    return math::pow_two_thirds(v);
  }
  /// The three axes' |v|^(2/3) in one vector call (pow_two_thirds's bits).
  [[gnu::always_inline]] static void pow_two_thirds3(const double (&v)[3],
                                                     double (&y)[3]) noexcept {
    math::pow_two_thirds3(v, y);
  }
};

}  // namespace quadtwist::math
