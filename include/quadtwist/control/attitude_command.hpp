// quadtwist — from the position command to the attitude command (eq. 2;
// docs/controller.md#attitude-command), and the second-order command filter that differentiates
// φ_d, θ_d.
//
//   u_z ← max(u_z, thrust_floor)                        [decision,
//   docs/controller.md#attitude-command] u1  = ‖u_p‖                                          (eq.
//   2, with the floored u_z) φ_d = asin( clamp((u_x sin ψ_d − u_y cos ψ_d)/u1, −1, 1) ) θ_d = atan(
//   (u_x cos ψ_d + u_y sin ψ_d) / u_z ) optional |φ_d|, |θ_d| ≤ max_tilt
// Command filter per channel, state (p, q):  Θ_d = p, Θ̇_d = q,
//   Θ̈_d = ωn² (r − p) − 2 ζ ωn q,   p(0) = r(0), q(0) = 0.
//
// The law itself is the embeddable one (embedded/law.hpp, docs/embedded.md); this header adapts it
// to the simulator's Eigen types.
#pragma once

#include "quadtwist/embedded/law.hpp"
#include "quadtwist/types.hpp"

namespace quadtwist {

/// How often eq. (2) had to be guarded (docs/controller.md#attitude-command,
/// docs/metrics.md#outputs-of-a-run): one count per sample and event.
using EventCounts = embedded::EventCounts;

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

/// ωn [rad/s] and ζ [-] of the command filter.
using CommandFilterParams = embedded::CommandFilterParams<double>;

/// Two independent second-order filters (φ and θ channels), advanced by forward Euler
/// (docs/model.md#discrete-time-execution step 7).
class CommandFilter {
 public:
  explicit CommandFilter(const CommandFilterParams& p = {}) noexcept : f_(p) {}
  void reset() noexcept { f_.reset(); }
  /// Sets the input r at the current sample; on the first call p = r, q = 0.
  void set_input(const Vec2& r) noexcept { f_.set_input(r[0], r[1]); }
  [[nodiscard]] Vec2 value() const noexcept { return {f_.value()[0], f_.value()[1]}; }
  [[nodiscard]] Vec2 rate() const noexcept { return {f_.rate()[0], f_.rate()[1]}; }
  [[nodiscard]] Vec2 accel() const noexcept { return {f_.accel()[0], f_.accel()[1]}; }
  /// (p, q) += Ts (q, q̇).
  void advance(double ts) noexcept { f_.advance(ts); }

 private:
  embedded::CommandFilter<double> f_;
};

}  // namespace quadtwist
