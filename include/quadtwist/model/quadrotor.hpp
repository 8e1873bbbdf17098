// quadtwist — the paper's Newton–Euler quadrotor model (eq. 1; docs/model.md#equations-of-motion)
// and its RK4 integration (docs/model.md#discrete-time-execution).
//
//   ẍ = −k_f ẋ/m + u_x/m + d_x             φ̈ = [u2 + θ̇ψ̇(I_y − I_z) − k_r φ̇]/I_x + d_φ
//   ÿ = −k_f ẏ/m + u_y/m + d_y             θ̈ = [u3 + φ̇ψ̇(I_z − I_x) − k_r θ̇]/I_y + d_θ
//   z̈ = −k_f ż/m + u_z/m − g + d_z         ψ̈ = [u4 + φ̇θ̇(I_x − I_y) − k_r ψ̇]/I_z + d_ψ
//
// With `coupling: attitude` (default, docs/model.md#equations-of-motion [decision]) the thrust
// components come from the total thrust u1 and the *actual* attitude:
//   u_x = u1(cφ sθ cψ + sφ sψ),  u_y = u1(cφ sθ sψ − sφ cψ),  u_z = u1 cφ cθ.
// With `coupling: none` (eq. 1 read literally) the translational equations take the
// position controller's (u_x, u_y, u_z) directly, and attitude does not act on translation.
//
// Wind w (world frame, docs/realistic-world.md#wind) enters through the drag on the air-relative
// velocity:
//   m v̇ = −k_f (v − w) + u_xyz + m d      (w = 0: eq. 1 exactly, bit for bit)
#pragma once

#include "quadtwist/types.hpp"

namespace quadtwist {

/// Physical parameters of the vehicle (docs/model.md#equations-of-motion). Units: kg, N·s/m,
/// N·m·s/rad, kg·m², m/s².
struct VehicleParams {
  double mass = 1.0;                           ///< m [kg]
  double drag = 0.02;                          ///< k_f, translational drag [N·s/m]
  double rot_drag = 0.02;                      ///< k_r, rotational drag [N·m·s/rad]
  Vec3 inertia{0.005445, 0.005445, 0.010890};  ///< (I_x, I_y, I_z) [kg·m²]
  double gravity = 9.81;                       ///< g [m/s²]
};

enum class Coupling { kAttitude, kNone };

/// Input held over one sample (zero-order hold, docs/model.md#discrete-time-execution).
struct PlantInput {
  double u1 = 0.0;             ///< total thrust [N]
  Vec3 torque = Vec3::Zero();  ///< (u2, u3, u4) [N·m]
  Vec3 force =
      Vec3::Zero();  ///< the position controller's (u_x, u_y, u_z) [N], used by coupling: none
};

/// Thrust projection of docs/model.md#equations-of-motion: world-frame force of total thrust u1 at
/// attitude (φ, θ, ψ).
[[nodiscard]] Vec3 thrust_projection(double u1, double phi, double theta, double psi) noexcept;

/// Time derivative Ẋ of eq. (1). `d` holds the additive accelerations (docs/model.md#disturbances),
/// `wind` the air velocity [m/s] (docs/realistic-world.md#wind).
[[nodiscard]] Vec12 state_derivative(const VehicleParams& p, Coupling coupling, const Vec12& x,
                                     const PlantInput& u, const Vec6& d,
                                     const Vec3& wind = Vec3::Zero()) noexcept;

/// One classical RK4 step of size h from time t. `dist(t, d)` fills the disturbance at the
/// stage time (docs/model.md#discrete-time-execution: deterministic terms are evaluated at the RK4
/// stage times). The wind `w` is held over the step (docs/model.md#discrete-time-execution:
/// stochastic terms are held over a sample).
template <class Disturbance>
[[nodiscard]] Vec12 rk4_step(const VehicleParams& p, Coupling coupling, const Vec12& x,
                             const PlantInput& u, double t, double h, const Disturbance& dist,
                             const Vec3& w = Vec3::Zero()) noexcept {
  Vec6 d0, dh, d1;
  dist(t, d0);
  dist(t + 0.5 * h, dh);
  dist(t + h, d1);
  const Vec12 k1 = state_derivative(p, coupling, x, u, d0, w);
  const Vec12 k2 = state_derivative(p, coupling, x + (0.5 * h) * k1, u, dh, w);
  const Vec12 k3 = state_derivative(p, coupling, x + (0.5 * h) * k2, u, dh, w);
  const Vec12 k4 = state_derivative(p, coupling, x + h * k3, u, d1, w);
  return x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

}  // namespace quadtwist
