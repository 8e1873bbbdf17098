#include "quadtwist/reference/reference.hpp"

namespace quadtwist {

ReferenceSample evaluate_reference(const ReferenceParams& r, double t) noexcept {
  ReferenceSample s;
  switch (r.type) {
    case ReferenceType::kHelix: {
      const double c = std::cos(r.omega * t), sn = std::sin(r.omega * t);
      const double w = r.omega;
      s.pos =
          Vec3(r.center[0] + r.radius * c, r.center[1] + r.radius * sn, r.z0 + r.climb_rate * t);
      s.vel = Vec3(-r.radius * w * sn, r.radius * w * c, r.climb_rate);
      s.acc = Vec3(-r.radius * w * w * c, -r.radius * w * w * sn, 0.0);
      break;
    }
    case ReferenceType::kLemniscate: {
      const double w = r.omega, a = r.amplitude;
      const double s1 = std::sin(w * t), c1 = std::cos(w * t);
      const double s2 = std::sin(2.0 * w * t), c2 = std::cos(2.0 * w * t);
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
    s.psi = r.yaw.offset + a * std::sin(w * t);
    s.dpsi = a * w * std::cos(w * t);
    s.ddpsi = -a * w * w * std::sin(w * t);
  }
  return s;
}

}  // namespace quadtwist
