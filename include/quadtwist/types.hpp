// quadtwist — common scalar and fixed-size vector types, axis order and the sign/sig
// functions of the paper (eq. 3). docs/conventions.md.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <string_view>

#include "quadtwist/math/math.hpp"

namespace quadtwist {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Vec4 = Eigen::Vector4d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
/// State X = (x, y, z, φ, θ, ψ, ẋ, ẏ, ż, φ̇, θ̇, ψ̇) — docs/conventions.md. Units m, rad, m/s, rad/s.
using Vec12 = Eigen::Matrix<double, 12, 1>;

/// Axis order of every per-axis 6-vector: (x, y, z, φ, θ, ψ) — docs/conventions.md.
enum Axis : int { kX = 0, kY = 1, kZ = 2, kPhi = 3, kTheta = 4, kPsi = 5 };
inline constexpr std::array<std::string_view, 6> kAxisNames = {"x",   "y",     "z",
                                                               "phi", "theta", "psi"};
inline constexpr int kNumAxes = 6;

/// sign(0) = 0 (docs/conventions.md).
[[nodiscard]] inline double sign(double v) noexcept {
  return static_cast<double>((v > 0.0) - (v < 0.0));
}

/// sig(v)^a = |v|^a sign(v) (eq. 3); sig(v)^0 = sign(v); a = 2/3 (α2 at α1 = ½) is cbrt(v·v)
/// (math/math.hpp, docs/decisions.md decision 158).
[[nodiscard]] inline double sig(double v, double a) noexcept {
  if (a == 0.0) return sign(v);
  if (a == 0.5) return std::sqrt(std::abs(v)) * sign(v);  // the default α1: sqrt is exact
  if (a == 2.0 / 3.0) return math::pow_two_thirds(v) * sign(v);
  return math::pow(std::abs(v), a) * sign(v);
}

/// sig(v)^(1/2), the super-twisting term, with an exact square root.
[[nodiscard]] inline double sig_half(double v) noexcept { return std::sqrt(std::abs(v)) * sign(v); }

/// Saturation sat(v) = clamp(v, -1, 1), for the boundary-layer SMC (docs/controller.md#smc).
[[nodiscard]] inline double sat(double v) noexcept { return v > 1.0 ? 1.0 : (v < -1.0 ? -1.0 : v); }

}  // namespace quadtwist
