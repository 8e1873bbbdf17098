// quadtwist — reference trajectories with analytic derivatives
// (docs/scenario-reference.md#trajectories; the paper's Assumption 1: twice differentiable).
//   helix:      x_d = c_x + r cos(w t),  y_d = c_y + r sin(w t),  z_d = z0 + v_z t
//   lemniscate: x_d = c_x + a sin(w t),  y_d = c_y + (a/2) sin(2 w t),  z_d = z0
//   setpoint:   P_d = position (constant)
//   yaw:        ψ_d = ψ0 (constant)  or  ψ_d = ψ0 + A sin(w t) (sine)
#pragma once

#include "quadtwist/types.hpp"

namespace quadtwist {

enum class ReferenceType { kHelix, kLemniscate, kSetpoint };
enum class YawType { kConstant, kSine };

struct YawParams {
  YawType type = YawType::kConstant;
  double value = 0.5;      ///< constant ψ0 [rad]
  double offset = 0.5;     ///< sine ψ0 [rad]
  double amplitude = 0.0;  ///< sine A [rad]
  double omega = 0.0;      ///< sine w [rad/s]
};

struct ReferenceParams {
  ReferenceType type = ReferenceType::kHelix;
  Vec2 center{0.0, 0.0};         ///< helix, lemniscate (c_x, c_y) [m]
  double radius = 1.0;           ///< helix r [m]
  double omega = 0.5;            ///< helix, lemniscate w [rad/s]
  double z0 = 1.0;               ///< helix, lemniscate [m]
  double climb_rate = 0.1;       ///< helix v_z [m/s]
  double amplitude = 1.0;        ///< lemniscate a [m]
  Vec3 position{0.0, 0.0, 1.0};  ///< setpoint [m]
  YawParams yaw;
};

/// P_d, Ṗ_d, P̈_d and ψ_d, ψ̇_d, ψ̈_d at one instant.
struct ReferenceSample {
  Vec3 pos = Vec3::Zero();
  Vec3 vel = Vec3::Zero();
  Vec3 acc = Vec3::Zero();
  double psi = 0.0, dpsi = 0.0, ddpsi = 0.0;
};

[[nodiscard]] ReferenceSample evaluate_reference(const ReferenceParams& r, double t) noexcept;

}  // namespace quadtwist
