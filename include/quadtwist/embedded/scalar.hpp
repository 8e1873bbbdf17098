// quadtwist — the embeddable law's scalar helpers (docs/embedded.md): the compiler's math
// builtins overloaded on the scalar type, sign, sig (eq. 3), sat, the surface acceleration
// (eq. 9) and λ2 of eq. (13). Header-only, no C++ standard library (it builds with
// arm-none-eabi-g++ and newlib).
#pragma once

#include <stdint.h>  // NOLINT(modernize-deprecated-headers): no C++ library on the target

namespace quadtwist::embedded {

inline constexpr int kNumAxes = 6;     ///< (x, y, z, φ, θ, ψ) — docs/conventions.md
inline constexpr int kStateSize = 12;  ///< X = (x, y, z, φ, θ, ψ, ẋ, ẏ, ż, φ̇, θ̇, ψ̇)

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
inline float copysign(float m, float s) noexcept { return __builtin_copysignf(m, s); }
inline double copysign(double m, double s) noexcept { return __builtin_copysign(m, s); }
template <class T>
inline bool isfinite(T v) noexcept {
  return __builtin_isfinite(v);
}
}  // namespace math

/// sign(0) = 0 (docs/conventions.md).
template <class T>
[[nodiscard]] inline T sign(T v) noexcept {
  return static_cast<T>((v > T(0)) - (v < T(0)));
}

/// sig(v)^a = |v|^a sign(v) (eq. 3); sig(v)^0 = sign(v); a = ½ uses the exact square root.
template <class T>
[[nodiscard, gnu::always_inline]] inline T sig(T v, T a) noexcept {
  if (a == T(0)) return sign(v);
  if (a == T(0.5)) return math::sqrt(math::abs(v)) * sign(v);
  return math::pow(math::abs(v), a) * sign(v);
}

/// sig(v)^(1/2), the super-twisting term.
template <class T>
[[nodiscard]] inline T sig_half(T v) noexcept {
  return math::sqrt(math::abs(v)) * sign(v);
}

/// sat(v) = clamp(v, −1, 1), the boundary layer of docs/controller.md#smc.
template <class T>
[[nodiscard]] inline T sat(T v) noexcept {
  return v > T(1) ? T(1) : (v < T(-1) ? T(-1) : v);
}

/// Surface acceleration A = β1 sig(e)^α1 + β2 sig(ė)^α2 + β3 e (eq. 9), α2 = 2α1/(1+α1).
template <class T>
[[nodiscard]] inline T surface_accel(T e, T de, T alpha1, T alpha2, T b1, T b2, T b3) noexcept {
  return b1 * sig(e, alpha1) + b2 * sig(de, alpha2) + b3 * e;
}

/// α2 = 2α1/(1+α1) (eq. 9).
template <class T>
[[nodiscard]] inline T alpha2_of(T alpha1) noexcept {
  return T(2) * alpha1 / (T(1) + alpha1);
}

/// λ2 = χ + ε²/4 + λ1 ε/4 (eq. 13 / 22).
template <class T>
[[nodiscard]] inline T lambda2_of(T lambda1, T chi, T eps) noexcept {
  return chi + eps * eps / T(4) + lambda1 * eps / T(4);
}

}  // namespace quadtwist::embedded
