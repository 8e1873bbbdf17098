#include "quadtwist/reference/reference.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace quadtwist {
namespace {

constexpr double kPi = std::numbers::pi;

// Analytic velocity/acceleration against central finite differences of the position
// (and of the analytic velocity), for position and yaw.
void expect_consistent_derivatives(const ReferenceParams& r) {
  const double h = 1e-5;
  for (double t = 0.05; t < 20.0; t += 0.731) {
    const ReferenceSample s = evaluate_reference(r, t);
    const ReferenceSample sp = evaluate_reference(r, t + h), sm = evaluate_reference(r, t - h);
    const Vec3 vel_fd = (sp.pos - sm.pos) / (2.0 * h);
    const Vec3 acc_fd = (sp.vel - sm.vel) / (2.0 * h);
    EXPECT_LT((s.vel - vel_fd).norm(), 1e-7) << "t = " << t;
    EXPECT_LT((s.acc - acc_fd).norm(), 1e-7) << "t = " << t;
    const double h2 = 1e-4;
    const ReferenceSample sp2 = evaluate_reference(r, t + h2), sm2 = evaluate_reference(r, t - h2);
    const Vec3 acc_fd2 = (sp2.pos - 2.0 * s.pos + sm2.pos) / (h2 * h2);
    EXPECT_LT((s.acc - acc_fd2).norm(), 1e-4) << "t = " << t;
    EXPECT_NEAR(s.dpsi, (sp.psi - sm.psi) / (2.0 * h), 1e-7) << "t = " << t;
    EXPECT_NEAR(s.ddpsi, (sp.dpsi - sm.dpsi) / (2.0 * h), 1e-7) << "t = " << t;
  }
}

TEST(Reference, HelixPositionAndDerivatives) {
  ReferenceParams r;
  r.type = ReferenceType::kHelix;
  r.center = Vec2(0.5, -1.0);
  r.radius = 2.0;
  r.omega = 0.7;
  r.z0 = 1.5;
  r.climb_rate = 0.3;
  // Quarter turns: (c_x + r, c_y), (c_x, c_y + r), …; z climbs linearly.
  const double quarter = kPi / (2.0 * r.omega);
  const ReferenceSample s0 = evaluate_reference(r, 0.0), s1 = evaluate_reference(r, quarter);
  EXPECT_LT((s0.pos - Vec3(2.5, -1.0, 1.5)).norm(), 1e-15);
  EXPECT_LT((s1.pos - Vec3(0.5, 1.0, 1.5 + 0.3 * quarter)).norm(), 1e-14);
  EXPECT_LT((s0.vel - Vec3(0.0, 1.4, 0.3)).norm(), 1e-15);  // counter-clockwise
  // Circular motion: |v_xy| = r w, a_xy = −w² (P_xy − c), a_z = 0.
  for (double t : {0.3, 2.0, 9.1}) {
    const ReferenceSample s = evaluate_reference(r, t);
    EXPECT_NEAR(s.vel.head<2>().norm(), 1.4, 1e-14);
    const Vec2 rel = s.pos.head<2>() - r.center;
    EXPECT_NEAR(rel.norm(), 2.0, 1e-14);
    EXPECT_LT((s.acc.head<2>() + 0.49 * rel).norm(), 1e-14);
    EXPECT_EQ(s.acc[2], 0.0);
  }
  expect_consistent_derivatives(r);
  r.climb_rate = 0.0;  // a circle
  EXPECT_EQ(evaluate_reference(r, 3.0).pos[2], 1.5);
  EXPECT_EQ(evaluate_reference(r, 3.0).vel[2], 0.0);
}

TEST(Reference, LemniscatePositionAndDerivatives) {
  ReferenceParams r;
  r.type = ReferenceType::kLemniscate;
  r.center = Vec2(1.0, 2.0);
  r.amplitude = 1.5;
  r.omega = 0.4;
  r.z0 = 2.5;
  const double t = 1.7;
  const ReferenceSample s = evaluate_reference(r, t);
  EXPECT_NEAR(s.pos[0], 1.0 + 1.5 * std::sin(0.4 * t), 1e-15);
  EXPECT_NEAR(s.pos[1], 2.0 + 0.75 * std::sin(0.8 * t), 1e-15);
  EXPECT_EQ(s.pos[2], 2.5);
  EXPECT_EQ(s.vel[2], 0.0);
  EXPECT_EQ(s.acc[2], 0.0);
  // Figure eight: it crosses its centre twice per period 2π/w.
  EXPECT_LT((evaluate_reference(r, 0.0).pos - Vec3(1.0, 2.0, 2.5)).norm(), 1e-15);
  EXPECT_LT((evaluate_reference(r, kPi / 0.4).pos - Vec3(1.0, 2.0, 2.5)).norm(), 1e-14);
  expect_consistent_derivatives(r);
}

TEST(Reference, YawSineAndConstant) {
  ReferenceParams r;
  r.type = ReferenceType::kSetpoint;
  r.yaw.type = YawType::kSine;
  r.yaw.offset = 0.2;
  r.yaw.amplitude = 0.6;
  r.yaw.omega = 1.3;
  r.yaw.value = 99.0;  // the constant's key: unused by a sine
  const ReferenceSample s = evaluate_reference(r, 0.9);
  EXPECT_NEAR(s.psi, 0.2 + 0.6 * std::sin(1.3 * 0.9), 1e-15);
  expect_consistent_derivatives(r);
  r.yaw.type = YawType::kConstant;
  r.yaw.value = -0.8;
  for (double t : {0.0, 1.0, 17.0}) {
    const ReferenceSample c = evaluate_reference(r, t);
    EXPECT_EQ(c.psi, -0.8);
    EXPECT_EQ(c.dpsi, 0.0);
    EXPECT_EQ(c.ddpsi, 0.0);
  }
}

TEST(Reference, SetpointIsConstant) {
  ReferenceParams r;
  r.type = ReferenceType::kSetpoint;
  r.position = Vec3(3.0, -1.0, 4.0);
  r.radius = 5.0;  // helix keys: unused
  for (double t : {0.0, 0.5, 10.0, 1e4}) {
    const ReferenceSample s = evaluate_reference(r, t);
    EXPECT_EQ(s.pos, Vec3(3.0, -1.0, 4.0));
    EXPECT_EQ(s.vel, Vec3::Zero());
    EXPECT_EQ(s.acc, Vec3::Zero());
  }
}

// The defaults are the paper preset's helix: (1, 0, 1) at t = 0, ψ_d = 0.5.
TEST(Reference, DefaultsArePaperHelix) {
  const ReferenceSample s = evaluate_reference(ReferenceParams{}, 0.0);
  EXPECT_LT((s.pos - Vec3(1.0, 0.0, 1.0)).norm(), 1e-15);
  EXPECT_LT((s.vel - Vec3(0.0, 0.5, 0.1)).norm(), 1e-15);
  EXPECT_EQ(s.psi, 0.5);
}

}  // namespace
}  // namespace quadtwist
