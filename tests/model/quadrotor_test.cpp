#include "quadtwist/model/quadrotor.hpp"

#include <gtest/gtest.h>

namespace quadtwist {
namespace {

TEST(Quadrotor, FreeFallMatchesGravity) {
  VehicleParams p;
  p.drag = 0.0;
  Vec12 x = Vec12::Zero();
  const PlantInput u;  // no thrust
  const auto no_dist = [](double, Vec6& d) { d.setZero(); };
  const double h = 0.01;
  for (int k = 0; k < 100; ++k) x = rk4_step(p, Coupling::kAttitude, x, u, k * h, h, no_dist);
  // z(t) = -g t²/2 exactly (RK4 is exact on polynomials of degree ≤ 4).
  EXPECT_NEAR(x[2], -0.5 * p.gravity * 1.0, 1e-12);
  EXPECT_NEAR(x[8], -p.gravity * 1.0, 1e-12);
}

}  // namespace
}  // namespace quadtwist
