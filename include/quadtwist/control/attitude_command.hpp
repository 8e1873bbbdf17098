// quadtwist — from the position command to the attitude command (eq. 2; SPEC §4.2), and
// the second-order command filter that differentiates φ_d, θ_d.
//
//   u_z ← max(u_z, thrust_floor)                        [decision, SPEC §4.2]
//   u1  = ‖u_p‖                                          (eq. 2, with the floored u_z)
//   φ_d = asin( clamp((u_x sin ψ_d − u_y cos ψ_d)/u1, −1, 1) )
//   θ_d = atan( (u_x cos ψ_d + u_y sin ψ_d) / u_z )
//   optional |φ_d|, |θ_d| ≤ max_tilt
// Command filter per channel, state (p, q):  Θ_d = p, Θ̇_d = q,
//   Θ̈_d = ωn² (r − p) − 2 ζ ωn q,   p(0) = r(0), q(0) = 0.
#pragma once

#include <cstdint>

#include "quadtwist/types.hpp"

namespace quadtwist {

/// How often eq. (2) had to be guarded (SPEC §4.2 / §7): one count per sample and event.
struct EventCounts {
  std::int64_t thrust_floor = 0;    ///< u_z floored
  std::int64_t asin_clamp = 0;      ///< |asin argument| > 1 clamped
  std::int64_t max_tilt_phi = 0;    ///< |φ_d| limited by max_tilt
  std::int64_t max_tilt_theta = 0;  ///< |θ_d| limited by max_tilt
};

struct AttitudeCommand {
  Vec3 force = Vec3::Zero();  ///< (u_x, u_y, u_z) after the floor [N]
  double u1 = 0.0;            ///< total thrust [N]
  double phi = 0.0;           ///< raw φ_d [rad]
  double theta = 0.0;         ///< raw θ_d [rad]
};

/// Eq. (2) with the floor, the asin clamp and the optional tilt limit (`max_tilt` ≤ 0 or
/// infinite = none). Counts events into `ev`.
[[nodiscard]] AttitudeCommand attitude_command(const Vec3& u_p, double psi_d, double thrust_floor,
                                               double max_tilt, EventCounts& ev) noexcept;

struct CommandFilterParams {
  double omega_n = 50.0;  ///< ωn [rad/s]
  double zeta = 1.0;      ///< ζ [-]
};

/// Two independent second-order filters (φ and θ channels), advanced by forward Euler
/// (SPEC §5 step 7).
class CommandFilter {
 public:
  explicit CommandFilter(const CommandFilterParams& p = {}) noexcept : p_(p) {}
  void reset() noexcept { initialized_ = false; }
  /// Sets the input r at the current sample; on the first call p = r, q = 0.
  void set_input(const Vec2& r) noexcept {
    if (!initialized_) {
      pos_ = r;
      vel_.setZero();
      initialized_ = true;
    }
    acc_ = p_.omega_n * p_.omega_n * (r - pos_) - 2.0 * p_.zeta * p_.omega_n * vel_;
  }
  [[nodiscard]] const Vec2& value() const noexcept { return pos_; }
  [[nodiscard]] const Vec2& rate() const noexcept { return vel_; }
  [[nodiscard]] const Vec2& accel() const noexcept { return acc_; }
  /// (p, q) += Ts (q, q̇).
  void advance(double ts) noexcept {
    pos_ += ts * vel_;
    vel_ += ts * acc_;
  }

 private:
  CommandFilterParams p_;
  Vec2 pos_ = Vec2::Zero(), vel_ = Vec2::Zero(), acc_ = Vec2::Zero();
  bool initialized_ = false;
};

}  // namespace quadtwist
