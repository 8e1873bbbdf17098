#include "quadtwist/control/attitude_command.hpp"

namespace quadtwist {

// Eq. (2) of the embeddable law (docs/controller.md#attitude-command, docs/embedded.md), on Eigen
// vectors.
AttitudeCommand attitude_command(const Vec3& u_p, double psi_d, double thrust_floor,
                                 double max_tilt, EventCounts& ev) noexcept {
  const double up[3] = {u_p[0], u_p[1], u_p[2]};
  const embedded::AttitudeCommand<double> e =
      embedded::attitude_command<math::LawMath>(up, psi_d, thrust_floor, max_tilt, ev);
  AttitudeCommand c;
  c.force = Vec3(e.force[0], e.force[1], e.force[2]);
  c.u1 = e.u1;
  c.phi = e.phi;
  c.theta = e.theta;
  return c;
}

}  // namespace quadtwist
