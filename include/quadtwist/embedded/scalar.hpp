// quadtwist — the embeddable law's scalar helpers (docs/embedded.md): the compiler's math
// builtins overloaded on the scalar type, sign, sig (eq. 3), sat, the surface acceleration
// (eq. 9) and λ2 of eq. (13), and the few lane operations that let the law run on a SIMD lane
// type of several flights as well as on float or double (docs/embedded.md#lanes). Header-only, no
// C++ standard library (it builds with arm-none-eabi-g++ and newlib).
#pragma once

#include <stdint.h>  // NOLINT(modernize-deprecated-headers): no C++ library on the target

namespace quadtwist::embedded {

inline constexpr int kNumAxes = 6;     ///< (x, y, z, φ, θ, ψ) — docs/conventions.md
inline constexpr int kStateSize = 12;  ///< X = (x, y, z, φ, θ, ψ, ẋ, ẏ, ż, φ̇, θ̇, ψ̇)

// ---- lanes (docs/embedded.md#lanes) -----------------------------------------------------
/// Whether T is a plain scalar (float, double), rather than a lane type that holds one value
/// of each of several flights (the simulator's batched campaigns, src/batch/lanes.hpp).
template <class T>
inline constexpr bool kScalar = false;
template <>
inline constexpr bool kScalar<float> = true;
template <>
inline constexpr bool kScalar<double> = true;

/// What a lane type provides, specialized by its own header: `select(m, a, b)` (a where m, else
/// b) and the exact math below (sqrt, abs, copysign), each lane by lane with the IEEE operations
/// of the scalar type; its transcendental functions come with the law's math policy
/// (BuiltinMath below).
template <class T>
struct LaneOps;

/// The result of a comparison of two T: bool for a scalar, a lane mask for a lane type.
template <class T>
using Mask = decltype(T() < T());

/// How the law counts events of T values: int64_t for a scalar; for a lane type the lane type
/// itself (whole numbers in double lanes are exact up to 2^53).
template <class T>
struct CountType {
  using type = T;
};
template <>
struct CountType<float> {
  using type = int64_t;
};
template <>
struct CountType<double> {
  using type = int64_t;
};
template <class T>
using CountOf = typename CountType<T>::type;

/// m ? a : b, lane by lane.
template <class M, class T>
[[nodiscard, gnu::always_inline]] inline T pick(const M& m, const T& a, const T& b) noexcept {
  if constexpr (kScalar<T>) {
    return m ? a : b;
  } else {
    return LaneOps<T>::select(m, a, b);
  }
}

/// v = x where m (the lanes outside m keep v).
template <class M, class T>
[[gnu::always_inline]] inline void assign_if(const M& m, T& v, const T& x) noexcept {
  if constexpr (kScalar<T>) {
    if (m) v = x;
  } else {
    v = LaneOps<T>::select(m, x, v);
  }
}

/// ++c where m.
[[gnu::always_inline]] inline void count_if(bool m, int64_t& c) noexcept {
  if (m) ++c;
}
template <class M, class C>
[[gnu::always_inline]] inline void count_if(const M& m, C& c) noexcept {
  c = LaneOps<C>::select(m, c + C(1), c);
}

// ---- scalar math: the compiler's builtins, overloaded on the scalar type ---------------
namespace math {
inline float sqrt(float v) noexcept { return __builtin_sqrtf(v); }
inline double sqrt(double v) noexcept { return __builtin_sqrt(v); }
inline float abs(float v) noexcept { return __builtin_fabsf(v); }
inline double abs(double v) noexcept { return __builtin_fabs(v); }
inline float pow(float b, float e) noexcept { return __builtin_powf(b, e); }
inline double pow(double b, double e) noexcept { return __builtin_pow(b, e); }
inline float sin(float v) noexcept { return __builtin_sinf(v); }
inline double sin(double v) noexcept { return __builtin_sin(v); }
inline float cos(float v) noexcept { return __builtin_cosf(v); }
inline double cos(double v) noexcept { return __builtin_cos(v); }
inline float asin(float v) noexcept { return __builtin_asinf(v); }
inline double asin(double v) noexcept { return __builtin_asin(v); }
inline float atan(float v) noexcept { return __builtin_atanf(v); }
inline double atan(double v) noexcept { return __builtin_atan(v); }
inline float cbrt(float v) noexcept { return __builtin_cbrtf(v); }
inline double cbrt(double v) noexcept { return __builtin_cbrt(v); }
inline float copysign(float m, float s) noexcept { return __builtin_copysignf(m, s); }
inline double copysign(double m, double s) noexcept { return __builtin_copysign(m, s); }
template <class T>
inline bool isfinite(T v) noexcept {
  return __builtin_isfinite(v);
}
// A lane type: its LaneOps, lane by lane (the scalar overloads above win for float and double).
template <class T>
inline T sqrt(const T& v) noexcept {
  return LaneOps<T>::sqrt(v);
}
template <class T>
inline T abs(const T& v) noexcept {
  return LaneOps<T>::abs(v);
}
template <class T>
inline T copysign(const T& m, const T& s) noexcept {
  return LaneOps<T>::copysign(m, s);
}
}  // namespace math

// ---- the law's math policy (docs/embedded.md#math) ----------------------------------------
/// Whether sig(v)^(2/3) takes the form cbrt(v·v) (decision 158): in double. The float law keeps
/// pow(|v|, 2/3): on a flight computer newlib's cbrtf and the host's part further than their
/// powf do (docs/embedded.md#target-versus-host-float-versus-double).
template <class P>
inline constexpr bool kTwoThirdsForm = sizeof(P) == sizeof(double);

/// The transcendental functions of the law, a policy of its templates (Cascade, AxisLaws,
/// attitude_command, sig): `Math::sin(p)`, `cos(p)` of the scalar P; `asin(t)`, `atan(t)`,
/// `pow(t, p)`, `pow_two_thirds(t)` = |t|^(2/3) of the signal type T and `pow_two_thirds3` of
/// three of them (the axes of one loop, which a host may batch into one vector call). This one, the
/// default, is the compiler's builtins, which lower to the target's libm (a flight computer's
/// newlib); the host uses SLEEF's deterministic functions (quadtwist/math/math.hpp, math::LawMath),
/// and the simulator's lanes their vector forms (src/batch/kernel_impl.hpp).
struct BuiltinMath {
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
  /// |v|^(2/3) = cbrt(v·v) of a double v, |v| first scaled exactly by a power of two where v·v
  /// would overflow or underflow (decision 158; quadtwist/math/math.hpp has the same form).
  template <class T>
  [[nodiscard, gnu::always_inline]] static T pow_two_thirds(const T& v) noexcept {
    static_assert(kTwoThirdsForm<T>, "the cbrt form of |v|^(2/3) is the double law's");
    T a = math::abs(v);
    if (a > T(0x1p500)) {
      a *= T(0x1p-600);
      return math::cbrt(a * a) * T(0x1p400);
    }
    if (a < T(0x1p-500) && a > T(0)) {
      a *= T(0x1p600);
      return math::cbrt(a * a) * T(0x1p-400);
    }
    return math::cbrt(a * a);
  }
  /// pow_two_thirds of three axes, one after the other.
  template <class T>
  [[gnu::always_inline]] static void pow_two_thirds3(const T (&x)[3], T (&y)[3]) noexcept {
    for (int j = 0; j < 3; ++j) y[j] = pow_two_thirds(x[j]);
  }
};

/// sign(0) = 0 (docs/conventions.md).
template <class T>
[[nodiscard]] inline T sign(T v) noexcept {
  if constexpr (kScalar<T>) {
    return static_cast<T>((v > T(0)) - (v < T(0)));
  } else {
    return LaneOps<T>::select(v > T(0), T(1), T(0)) - LaneOps<T>::select(v < T(0), T(1), T(0));
  }
}

/// sig(v)^a = |v|^a sign(v) (eq. 3); sig(v)^0 = sign(v); a = ½ uses the exact square root,
/// a = 2/3 in double Math::pow_two_thirds (decision 158), any other a Math::pow.
template <class Math = BuiltinMath, class T>
[[nodiscard, gnu::always_inline]] inline T sig(T v, T a) noexcept {
  if (a == T(0)) return sign(v);
  if (a == T(0.5)) return math::sqrt(math::abs(v)) * sign(v);
  if constexpr (kTwoThirdsForm<T>) {
    if (a == T(2) / T(3)) return Math::pow_two_thirds(v) * sign(v);
  }
  return Math::pow(math::abs(v), a) * sign(v);
}

/// sig(v)^(1/2), the super-twisting term.
template <class T>
[[nodiscard]] inline T sig_half(T v) noexcept {
  return math::sqrt(math::abs(v)) * embedded::sign(v);
}

/// sat(v) = clamp(v, −1, 1), the boundary layer of docs/controller.md#smc.
template <class T>
[[nodiscard]] inline T sat(T v) noexcept {
  return embedded::pick(v > T(1), T(1), embedded::pick(v < T(-1), T(-1), v));
}

/// Surface acceleration A = β1 sig(e)^α1 + β2 sig(ė)^α2 + β3 e (eq. 9), α2 = 2α1/(1+α1).
template <class Math = BuiltinMath, class T>
[[nodiscard]] inline T surface_accel(T e, T de, T alpha1, T alpha2, T b1, T b2, T b3) noexcept {
  return b1 * sig<Math>(e, alpha1) + b2 * sig<Math>(de, alpha2) + b3 * e;
}

/// α2 = 2α1/(1+α1) (eq. 9).
template <class T>
[[nodiscard]] inline T alpha2_of(T alpha1) noexcept {
  return T(2) * alpha1 / (T(1) + alpha1);
}

/// λ2 = χ + ε²/4 + λ1 ε/4 (eq. 13 / 22); λ1 may be a lane type, χ and ε its scalar.
template <class T, class P = T>
[[nodiscard]] inline T lambda2_of(T lambda1, P chi, P eps) noexcept {
  return chi + eps * eps / P(4) + lambda1 * eps / P(4);
}

}  // namespace quadtwist::embedded
