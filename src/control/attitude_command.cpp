#include "quadtwist/control/attitude_command.hpp"

namespace quadtwist {

AttitudeCommand attitude_command(const Vec3& u_p, double psi_d, double thrust_floor,
                                 double max_tilt, EventCounts& ev) noexcept {
  AttitudeCommand c;
  c.force = u_p;
  if (c.force[2] < thrust_floor) {  // SPEC §4.2 [decision]: floor u_z before eq. (2)
    c.force[2] = thrust_floor;
    ++ev.thrust_floor;
  }
  const double ux = c.force[0], uy = c.force[1], uz = c.force[2];
  c.u1 = c.force.norm();
  const double sp = std::sin(psi_d), cp = std::cos(psi_d);
  double arg = (ux * sp - uy * cp) / c.u1;
  if (arg > 1.0 || arg < -1.0) {
    arg = arg > 1.0 ? 1.0 : -1.0;
    ++ev.asin_clamp;
  }
  c.phi = std::asin(arg);
  c.theta = std::atan((ux * cp + uy * sp) / uz);
  if (max_tilt > 0.0 && std::isfinite(max_tilt)) {
    if (std::abs(c.phi) > max_tilt) {
      c.phi = std::copysign(max_tilt, c.phi);
      ++ev.max_tilt_phi;
    }
    if (std::abs(c.theta) > max_tilt) {
      c.theta = std::copysign(max_tilt, c.theta);
      ++ev.max_tilt_theta;
    }
  }
  return c;
}

}  // namespace quadtwist
