// quadtwist — the embeddable law's attitude command (docs/controller.md#attitude-command):
// eq. (2) with its floor, clamp, tilt limit and event counts, and the second-order command
// filter of φ_d, θ_d. Header-only, no heap, no exceptions, no C++ standard library
// (docs/embedded.md).
#pragma once

#include "quadtwist/embedded/params.hpp"
#include "quadtwist/embedded/scalar.hpp"

namespace quadtwist::embedded {

// ---- eq. (2): position command → attitude command (docs/controller.md#attitude-command)
// -------------------------

/// How often eq. (2) had to be guarded (docs/controller.md#attitude-command,
/// docs/metrics.md#outputs-of-a-run): one count per sample and event. C is int64_t, or a lane
/// type of counts (CountOf, docs/embedded.md#lanes).
template <class C>
struct EventCountsOf {
  C thrust_floor = C(0);    ///< u_z floored
  C asin_clamp = C(0);      ///< |asin argument| > 1 clamped
  C max_tilt_phi = C(0);    ///< |φ_d| limited by max_tilt
  C max_tilt_theta = C(0);  ///< |θ_d| limited by max_tilt
};
using EventCounts = EventCountsOf<int64_t>;

template <class T>
struct AttitudeCommand {
  T force[3] = {};  ///< (u_x, u_y, u_z) after the floor [N]
  T u1 = T(0);      ///< total thrust [N]
  T phi = T(0);     ///< raw φ_d [rad]
  T theta = T(0);   ///< raw θ_d [rad]
};

/// Eq. (2) with the floor, the asin clamp and the optional tilt limit
/// (docs/controller.md#attitude-command):
///   u_z ← max(u_z, thrust_floor),  u1 = ‖u_p‖,
///   φ_d = asin(clamp((u_x sin ψ_d − u_y cos ψ_d)/u1, −1, 1)),
///   θ_d = atan((u_x cos ψ_d + u_y sin ψ_d)/u_z),  |φ_d|, |θ_d| ≤ max_tilt if max_tilt > 0.
/// Counts every guard that fired into `ev`. u_p and the floor may be of a lane type T, the
/// rest is its scalar P (docs/embedded.md#lanes). Math: the policy of asin, atan, sin and cos
/// (scalar.hpp, docs/embedded.md#math).
template <class Math = BuiltinMath, class T, class P, class C>
[[nodiscard]] inline AttitudeCommand<T> attitude_command_sc(const T (&u_p)[3], P sp, P cp,
                                                            T thrust_floor, P max_tilt,
                                                            EventCountsOf<C>& ev) noexcept;
template <class Math = BuiltinMath, class T>
[[nodiscard]] inline AttitudeCommand<T> attitude_command(const T (&u_p)[3], T psi_d, T thrust_floor,
                                                         T max_tilt, EventCounts& ev) noexcept {
  return attitude_command_sc<Math>(u_p, Math::sin(psi_d), Math::cos(psi_d), thrust_floor, max_tilt,
                                   ev);
}

/// attitude_command with sin ψ_d, cos ψ_d given (the cascade keeps them while ψ_d stays).
template <class Math, class T, class P, class C>
[[nodiscard]] inline AttitudeCommand<T> attitude_command_sc(const T (&u_p)[3], P sp, P cp,
                                                            T thrust_floor, P max_tilt,
                                                            EventCountsOf<C>& ev) noexcept {
  AttitudeCommand<T> c;
  c.force[0] = u_p[0];
  c.force[1] = u_p[1];
  c.force[2] = u_p[2];
  // docs/controller.md#attitude-command [decision]: floor u_z before eq. (2).
  const Mask<T> floored = c.force[2] < thrust_floor;
  assign_if(floored, c.force[2], thrust_floor);
  count_if(floored, ev.thrust_floor);
  const T ux = c.force[0], uy = c.force[1], uz = c.force[2];
  c.u1 = math::sqrt((ux * ux + uy * uy) + uz * uz);
  T arg = (ux * sp - uy * cp) / c.u1;
  const Mask<T> above = arg > T(1), below = arg < T(-1);
  count_if(above || below, ev.asin_clamp);
  assign_if(above, arg, T(1));
  assign_if(below, arg, T(-1));
  c.phi = Math::asin(arg);
  c.theta = Math::atan((ux * cp + uy * sp) / uz);
  if (max_tilt > P(0) && math::isfinite(max_tilt)) {
    const T limit = max_tilt;
    const Mask<T> phi_over = math::abs(c.phi) > limit;
    assign_if(phi_over, c.phi, math::copysign(limit, c.phi));
    count_if(phi_over, ev.max_tilt_phi);
    const Mask<T> theta_over = math::abs(c.theta) > limit;
    assign_if(theta_over, c.theta, math::copysign(limit, c.theta));
    count_if(theta_over, ev.max_tilt_theta);
  }
  return c;
}

// ---- command filter (docs/controller.md#attitude-command)
// --------------------------------------------------------

/// Two second-order filters (φ, θ channels), state (p, q): Θ_d = p, Θ̇_d = q,
/// Θ̈_d = ωn²(r − p) − 2ζωn q, p(0) = r(0), q(0) = 0; forward Euler
/// (docs/model.md#discrete-time-execution step 7). T may be a lane type of the scalar P
/// (docs/embedded.md#lanes); every lane starts at the same sample.
template <class T, class P = T>
class CommandFilter {
 public:
  explicit CommandFilter(const CommandFilterParams<P>& p = {}) noexcept : p_(p) {}
  void reset() noexcept { initialized_ = false; }
  /// Sets the input r at the current sample; on the first call p = r, q = 0.
  void set_input(T r0, T r1) noexcept {
    const T r[2] = {r0, r1};
    if (!initialized_) {
      pos_[0] = r0;
      pos_[1] = r1;
      vel_[0] = vel_[1] = T(0);
      initialized_ = true;
    }
    const P wn2 = p_.omega_n * p_.omega_n;
    const P damp = P(2) * p_.zeta * p_.omega_n;
    for (int c = 0; c < 2; ++c) acc_[c] = wn2 * (r[c] - pos_[c]) - damp * vel_[c];
  }
  [[nodiscard]] const T (&value() const noexcept)[2] { return pos_; }  ///< Θ_d
  [[nodiscard]] const T (&rate() const noexcept)[2] { return vel_; }   ///< Θ̇_d
  [[nodiscard]] const T (&accel() const noexcept)[2] { return acc_; }  ///< Θ̈_d
  /// (p, q) += Ts (q, q̇).
  void advance(P ts) noexcept {
    for (int c = 0; c < 2; ++c) {
      pos_[c] += ts * vel_[c];
      vel_[c] += ts * acc_[c];
    }
  }

 private:
  CommandFilterParams<P> p_;
  T pos_[2] = {}, vel_[2] = {}, acc_[2] = {};
  bool initialized_ = false;
};

}  // namespace quadtwist::embedded
