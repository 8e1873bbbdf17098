#include "quadtwist/reference/reference.hpp"

namespace quadtwist {

ReferenceSample evaluate_reference(const ReferenceParams& r, double t) noexcept {
  ReferenceSample s;
  switch (r.type) {
    case ReferenceType::kHelix: {
      double sn, c;  // math/math.hpp: the same bits on every machine
      math::sincos(r.omega * t, sn, c);
      const double w = r.omega;
      s.pos =
          Vec3(r.center[0] + r.radius * c, r.center[1] + r.radius * sn, r.z0 + r.climb_rate * t);
      s.vel = Vec3(-r.radius * w * sn, r.radius * w * c, r.climb_rate);
      s.acc = Vec3(-r.radius * w * w * c, -r.radius * w * w * sn, 0.0);
      break;
    }
    case ReferenceType::kLemniscate: {
      const double w = r.omega, a = r.amplitude;
      double s1, c1, s2, c2;
      math::sincos(w * t, s1, c1);
      math::sincos(2.0 * w * t, s2, c2);
      s.pos = Vec3(r.center[0] + a * s1, r.center[1] + 0.5 * a * s2, r.z0);
      s.vel = Vec3(a * w * c1, a * w * c2, 0.0);
      s.acc = Vec3(-a * w * w * s1, -2.0 * a * w * w * s2, 0.0);
      break;
    }
    case ReferenceType::kSetpoint:
      s.pos = r.position;
      break;
  }
  if (r.yaw.type == YawType::kConstant) {
    s.psi = r.yaw.value;
  } else {
    const double w = r.yaw.omega, a = r.yaw.amplitude;
    double sn, c;
    math::sincos(w * t, sn, c);
    s.psi = r.yaw.offset + a * sn;
    s.dpsi = a * w * c;
    s.ddpsi = -a * w * w * sn;
  }
  return s;
}

}  // namespace quadtwist
