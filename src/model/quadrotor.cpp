#include "quadtwist/model/quadrotor.hpp"

namespace quadtwist {

Vec3 thrust_projection(double u1, double phi, double theta, double psi) noexcept {
  const double cf = std::cos(phi), sf = std::sin(phi);
  const double ct = std::cos(theta), st = std::sin(theta);
  const double cp = std::cos(psi), sp = std::sin(psi);
  // docs/model.md#equations-of-motion [decision]: the projection that eq. (2) inverts.
  return Vec3(u1 * (cf * st * cp + sf * sp), u1 * (cf * st * sp - sf * cp), u1 * cf * ct);
}

Vec12 state_derivative(const VehicleParams& p, Coupling coupling, const Vec12& x,
                       const PlantInput& u, const Vec6& d, const Vec3& w) noexcept {
  Vec12 dx;
  const Vec3 f =
      coupling == Coupling::kAttitude ? thrust_projection(u.u1, x[3], x[4], x[5]) : u.force;
  const double m = p.mass;
  const double ix = p.inertia[0], iy = p.inertia[1], iz = p.inertia[2];
  const double dphi = x[9], dtheta = x[10], dpsi = x[11];
  // Kinematics: Ṗ = V, Θ̇ = Ω (the paper identifies Euler rates with Ω, eq. 5).
  dx.segment<6>(0) = x.segment<6>(6);
  // Translation, eq. (1) rows 1–3, drag on the air-relative velocity v − w
  // (docs/realistic-world.md#wind).
  dx[6] = -p.drag * (x[6] - w[0]) / m + f[0] / m + d[0];
  dx[7] = -p.drag * (x[7] - w[1]) / m + f[1] / m + d[1];
  dx[8] = -p.drag * (x[8] - w[2]) / m + f[2] / m - p.gravity + d[2];
  // Rotation, eq. (1) rows 4–6 with k_r = rot_drag.
  dx[9] = (u.torque[0] + dtheta * dpsi * (iy - iz) - p.rot_drag * dphi) / ix + d[3];
  dx[10] = (u.torque[1] + dphi * dpsi * (iz - ix) - p.rot_drag * dtheta) / iy + d[4];
  dx[11] = (u.torque[2] + dphi * dtheta * (ix - iy) - p.rot_drag * dpsi) / iz + d[5];
  return dx;
}

}  // namespace quadtwist
