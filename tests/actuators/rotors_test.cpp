// Rotors (docs/realistic-world.md#rotors-and-motors): the effectiveness matrix of both layouts and
// its inverse, PX4's sequential desaturation (airmode off) on hand-worked cases, the clip
// allocation, the first-order motor lag and the saturation flag.
#include "quadtwist/actuators/rotors.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace quadtwist {
namespace {

constexpr double kArm = 0.165, kC = 0.02;
const double kA = kArm / std::sqrt(2.0);  // X layout lever arm
const double kR = 1.0 / (4.0 * kA);       // roll/pitch entry of B⁻¹ (X layout)

void expect_vec_near(const Vec4& got, const Vec4& want, double tol, const char* what) {
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(got[i], want[i], tol) << what << " [" << i << "]";
}

// ---------------------------------------------------------------------------------------
// Mixer
// ---------------------------------------------------------------------------------------

TEST(Mixer, XLayoutSpotValues) {
  const Mixer b(RotorLayout::kX, kArm, kC);
  const Vec4 f(1.0, 2.0, 4.0, 8.0);
  // u1 = Σf, u2 = a(f1 − f2 − f3 + f4), u3 = a(−f1 − f2 + f3 + f4), u4 = c(f1 − f2 + f3 − f4).
  expect_vec_near(b.wrench(f), Vec4(15.0, 3.0 * kA, 9.0 * kA, -5.0 * kC), 1e-14, "X wrench");
  EXPECT_NEAR(kA, 0.11667261889578034, 1e-15);
  // Inverse: f1 = (u1 + u2/a − u3/a + u4/c)/4, f2 = (u1 − u2/a − u3/a − u4/c)/4,
  //          f3 = (u1 − u2/a + u3/a + u4/c)/4, f4 = (u1 + u2/a + u3/a − u4/c)/4.
  const Vec4 u(10.0, 0.2, -0.1, 0.05);
  const Vec4 want((u[0] + u[1] / kA - u[2] / kA + u[3] / kC) / 4,
                  (u[0] - u[1] / kA - u[2] / kA - u[3] / kC) / 4,
                  (u[0] - u[1] / kA + u[2] / kA + u[3] / kC) / 4,
                  (u[0] + u[1] / kA + u[2] / kA - u[3] / kC) / 4);
  expect_vec_near(b.thrusts(u), want, 1e-14, "X inverse");
  // The columns of B⁻¹.
  expect_vec_near(b.v_thrust(), Vec4(0.25, 0.25, 0.25, 0.25), 0, "v_T");
  expect_vec_near(b.v_roll(), Vec4(kR, -kR, -kR, kR), 1e-15, "v_R");
  expect_vec_near(b.v_pitch(), Vec4(-kR, -kR, kR, kR), 1e-15, "v_P");
  expect_vec_near(b.v_yaw(), Vec4(12.5, -12.5, 12.5, -12.5), 1e-13, "v_Y");
}

TEST(Mixer, PlusLayoutSpotValues) {
  const Mixer b(RotorLayout::kPlus, kArm, kC);
  const Vec4 f(1.0, 2.0, 4.0, 8.0);
  // 1 front, 2 left, 3 rear, 4 right: u2 = l(f2 − f4), u3 = l(f3 − f1), u4 = c(f1 − f2 + f3 − f4).
  expect_vec_near(b.wrench(f), Vec4(15.0, -6.0 * kArm, 3.0 * kArm, -5.0 * kC), 1e-14,
                  "plus wrench");
  const Vec4 u(10.0, 0.2, -0.1, 0.05);
  const double l = kArm;
  const Vec4 want((u[0] + u[3] / kC) / 4 - u[2] / (2 * l), (u[0] - u[3] / kC) / 4 + u[1] / (2 * l),
                  (u[0] + u[3] / kC) / 4 + u[2] / (2 * l), (u[0] - u[3] / kC) / 4 - u[1] / (2 * l));
  expect_vec_near(b.thrusts(u), want, 1e-14, "plus inverse");
}

TEST(Mixer, RoundTripIsIdentityForBothLayouts) {
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> d(-3.0, 3.0);
  for (RotorLayout layout : {RotorLayout::kX, RotorLayout::kPlus}) {
    for (double arm : {0.1, 0.165, 0.25}) {
      for (double c : {0.01, 0.02, 0.05}) {
        const Mixer b(layout, arm, c);
        // B·B⁻¹ = I column by column, and B⁻¹·B = I.
        for (int j = 0; j < 4; ++j) {
          expect_vec_near(b.wrench(b.thrusts(Vec4::Unit(j))), Vec4::Unit(j), 1e-14, "B B^-1");
          expect_vec_near(b.thrusts(b.wrench(Vec4::Unit(j))), Vec4::Unit(j), 1e-14, "B^-1 B");
        }
        for (int trial = 0; trial < 20; ++trial) {
          const Vec4 u(d(gen) + 10.0, 0.1 * d(gen), 0.1 * d(gen), 0.01 * d(gen));
          expect_vec_near(b.wrench(b.thrusts(u)), u, 1e-13, "random wrench");
          const Vec4 f(d(gen), d(gen), d(gen), d(gen));
          expect_vec_near(b.thrusts(b.wrench(f)), f, 1e-13, "random thrusts");
        }
        // The torque columns carry no thrust: Σ v_R = Σ v_P = Σ v_Y = 0.
        EXPECT_NEAR(b.v_roll().sum(), 0.0, 1e-12);
        EXPECT_NEAR(b.v_pitch().sum(), 0.0, 1e-12);
        EXPECT_NEAR(b.v_yaw().sum(), 0.0, 1e-12);
        expect_vec_near(b.thrusts(Vec4(1, 0, 0, 0)), b.v_thrust(), 0, "column T");
        expect_vec_near(b.thrusts(Vec4(0, 1, 0, 0)), b.v_roll(), 0, "column R");
        expect_vec_near(b.thrusts(Vec4(0, 0, 1, 0)), b.v_pitch(), 0, "column P");
        expect_vec_near(b.thrusts(Vec4(0, 0, 0, 1)), b.v_yaw(), 0, "column Y");
      }
    }
  }
}

TEST(ActuatorParams, ThrustLimitsFromRotorSpeeds) {
  ActuatorParams p;
  EXPECT_EQ(p.thrust_min(), 0.0);
  EXPECT_NEAR(p.thrust_max(), 5.0, 1e-12);  // 5e-6 · 1000²
  p.speed_min = 200;
  EXPECT_NEAR(p.thrust_min(), 0.2, 1e-15);
}

// ---------------------------------------------------------------------------------------
// Desaturation gain
// ---------------------------------------------------------------------------------------

TEST(Desaturation, GainOnHandWorkedVectors) {
  const Vec4 v(1.0, -1.0, 0.5, 0.1);  // |v4| < 0.2·max|v|: rotor 4 is ignored
  // Within limits: 0.
  EXPECT_EQ(desaturation_gain(Vec4(1, 2, 3, 4), v, 0.0, 5.0), 0.0);
  // Rotor 1 above the top: k = (5 − 6)/1 = −1.
  EXPECT_DOUBLE_EQ(desaturation_gain(Vec4(6, 2, 3, 4), v, 0.0, 5.0), -1.0);
  // Rotor 2 below the bottom: k = (0 − (−2))/(−1) = −2; rotor 3 above: (5 − 5.5)/0.5 = −1.
  // min(0, −2, −1) + max(0, −2, −1) = −2.
  EXPECT_DOUBLE_EQ(desaturation_gain(Vec4(1, -2, 5.5, 4), v, 0.0, 5.0), -2.0);
  // Opposite signs: rotor 1 below (k = +0.5), rotor 3 above (k = −1): −1 + 0.5.
  EXPECT_DOUBLE_EQ(desaturation_gain(Vec4(-0.5, 2, 5.5, 4), v, 0.0, 5.0), -0.5);
  // A saturated rotor with a weak entry does not count.
  EXPECT_EQ(desaturation_gain(Vec4(1, 2, 3, 40), v, 0.0, 5.0), 0.0);
}

TEST(Desaturation, DesaturateAndReduceOnly) {
  const Vec4 vt(0.25, 0.25, 0.25, 0.25);
  // Above the top: k = (5 − 6)/0.25 = −4, f += k v → 5 each.
  Vec4 f(6, 6, 6, 6);
  desaturate(f, vt, 0.0, 5.0, true);
  expect_vec_near(f, Vec4(5, 5, 5, 5), 1e-14, "reduced");
  // Below the bottom: k > 0 and reduce_only → unchanged.
  Vec4 g(-1, 1, 1, 1);
  desaturate(g, vt, 0.0, 5.0, true);
  EXPECT_EQ(g, Vec4(-1, 1, 1, 1));
  // Without reduce_only it is raised.
  desaturate(g, vt, 0.0, 5.0, false);
  expect_vec_near(g, Vec4(0, 2, 2, 2), 1e-14, "raised");
  // The half step: two rotors saturated on opposite sides. v = (1, −1, 0.2·…): first
  // k = min(…) + max(…), then half of the remaining gain.
  Vec4 h(6.0, 1.0, 2.0, 2.0);
  const Vec4 v(1.0, 1.0, 0.0, 0.0);
  // rotor 1 above (k = −1), rotor 2 within: k = −1 → (5, 0, 2, 2); then rotor 2 at 0 is
  // within [0, 5] → no half step.
  desaturate(h, v, 0.0, 5.0, false);
  expect_vec_near(h, Vec4(5, 0, 2, 2), 1e-14, "two-sided");
}

// ---------------------------------------------------------------------------------------
// PX4 allocation, hand-worked (X layout, arm 0.165, c = 0.02, f ∈ [0, 5] unless said)
// ---------------------------------------------------------------------------------------

TEST(AllocatePx4, WithinLimitsIsTheExactInverse) {
  const Mixer b(RotorLayout::kX, kArm, kC);
  for (const Vec4& u : {Vec4(10, 0.05, -0.03, 0.01), Vec4(9.81, 0, 0, 0), Vec4(2, 0, 0, 0.01)}) {
    EXPECT_EQ(allocate_px4(b, u, 0.0, 5.0), b.thrusts(u));
    EXPECT_EQ(allocate_clip(b, u, 0.0, 5.0), b.thrusts(u));
  }
}

TEST(AllocatePx4, TooMuchYawKeepsThrustRollAndPitch) {
  // u = (10, 0.1, 0.05, 0.5): B⁻¹ without yaw is f_rp = 2.5 + 0.1 v_R + 0.05 v_P, with
  // f_rp2 = 2.5 − 0.15 r = 2.17859. The yaw column ±12.5 drives rotor 2 lowest:
  // f_rp2 − 12.5·0.5 < 0, so the yaw desaturation scales the yaw until rotor 2 reaches 0:
  // u4 = f_rp2/12.5 = 0.08·f_rp2 = 0.174287; thrust, roll and pitch are delivered exactly.
  const Mixer b(RotorLayout::kX, kArm, kC);
  const Vec4 u(10.0, 0.1, 0.05, 0.5);
  const Vec4 f = allocate_px4(b, u, 0.0, 5.0);
  const Vec4 w = b.wrench(f);
  const double u4 = 0.08 * (2.5 - 0.15 * kR);
  EXPECT_NEAR(u4, 0.174287026138671, 1e-12);
  expect_vec_near(w, Vec4(10.0, 0.1, 0.05, u4), 1e-12, "px4 wrench");
  const Vec4 frp = b.thrusts(Vec4(10.0, 0.1, 0.05, 0.0));
  expect_vec_near(f, frp + u4 * b.v_yaw(), 1e-12, "px4 thrusts");
  EXPECT_NEAR(f[1], 0.0, 1e-12);
  for (int i = 0; i < 4; ++i) {
    EXPECT_GE(f[i], 0.0);
    EXPECT_LE(f[i], 5.0);
  }
  // Clip instead loses roll and pitch: clip(8.86, −4.07, 8.64, −3.43) = (5, 0, 5, 0).
  const Vec4 fc = allocate_clip(b, u, 0.0, 5.0);
  expect_vec_near(fc, Vec4(5, 0, 5, 0), 1e-12, "clip thrusts");
  expect_vec_near(b.wrench(fc), Vec4(10.0, 0.0, 0.0, 0.2), 1e-12, "clip wrench");
}

TEST(AllocatePx4, YawUsesTheFifteenPercentHeadroomThenThrustIsReduced) {
  // u = (19, 0, 0, 0.3): f = 4.75 ± 3.75 = (8.5, 1, 8.5, 1). Yaw desaturation against
  // f_max + 0.15·5 = 5.75: k = (5.75 − 8.5)/12.5 = −0.22 → (5.75, 3.75, 5.75, 3.75); then
  // thrust reduce-only: k = (5 − 5.75)/0.25 = −3 → (5, 3, 5, 3): u1 = 16, u4 = 0.08.
  const Mixer b(RotorLayout::kX, kArm, kC);
  const Vec4 f = allocate_px4(b, Vec4(19.0, 0.0, 0.0, 0.3), 0.0, 5.0);
  expect_vec_near(f, Vec4(5, 3, 5, 3), 1e-12, "thrusts");
  expect_vec_near(b.wrench(f), Vec4(16.0, 0.0, 0.0, 0.08), 1e-12, "wrench");
}

TEST(AllocatePx4, ThrustAboveTheTopIsOnlyReduced) {
  const Mixer b(RotorLayout::kX, kArm, kC);
  // Pure thrust 25 N > 20 N: 6.25 → 5 each.
  expect_vec_near(allocate_px4(b, Vec4(25, 0, 0, 0), 0.0, 5.0), Vec4(5, 5, 5, 5), 1e-12,
                  "pure thrust");
  // With roll 0.2: f = 6.25 ± 0.2 r; thrust desaturation k = (5 − 6.25 − 0.2 r)/0.25 brings
  // rotors 1, 4 to 5 and 2, 3 to 5 − 0.4 r; the roll is kept, the thrust is 20 − 0.8 r.
  const Vec4 f = allocate_px4(b, Vec4(25, 0.2, 0, 0), 0.0, 5.0);
  expect_vec_near(f, Vec4(5, 5 - 0.4 * kR, 5 - 0.4 * kR, 5), 1e-12, "with roll");
  expect_vec_near(b.wrench(f), Vec4(20 - 0.8 * kR, 0.2, 0.0, 0.0), 1e-12, "with roll wrench");
  // Just above the top because of the roll demand (u1 = 19 < 20): thrust reduced to
  // 4·5 − 4·0.3 r... rotors 1, 4 at 5, rotors 2, 3 at 5 − 0.6 r, roll kept.
  const Vec4 g = allocate_px4(b, Vec4(19, 0.3, 0, 0), 0.0, 5.0);
  expect_vec_near(g, Vec4(5, 5 - 0.6 * kR, 5 - 0.6 * kR, 5), 1e-12, "roll pushes top");
  const Vec4 wg = b.wrench(g);
  EXPECT_NEAR(wg[1], 0.3, 1e-12);
  EXPECT_LT(wg[0], 19.0);
}

TEST(AllocatePx4, ThrustBelowTheBottomIsNeverRaised) {
  // f_min = 0.2 (speed_min 200 rad/s). u = (1, 0.1, 0, 0): f = 0.25 ± 0.1 r =
  // (0.4643, 0.0357, 0.0357, 0.4643). Raising the thrust would fix rotors 2, 3 but the
  // thrust desaturation is reduce-only (airmode off), so the roll desaturation scales the
  // roll instead, until rotors 2, 3 sit at f_min: f = (0.3, 0.2, 0.2, 0.3). The thrust stays
  // 1 N (not increased); the roll that fits is 0.2 a (docs/realistic-world.md#rotors-and-motors:
  // thrust may only be reduced).
  const Mixer b(RotorLayout::kX, kArm, kC);
  const Vec4 f = allocate_px4(b, Vec4(1.0, 0.1, 0.0, 0.0), 0.2, 5.0);
  expect_vec_near(f, Vec4(0.3, 0.2, 0.2, 0.3), 1e-12, "thrusts");
  const Vec4 w = b.wrench(f);
  EXPECT_NEAR(w[0], 1.0, 1e-12) << "thrust raised";
  EXPECT_NEAR(w[1], 0.2 * kA, 1e-12);
  EXPECT_GT(w[1], 0.0);  // the roll keeps its sign
  // A small roll that fits: kept exactly, thrust unchanged.
  const Vec4 f2 = allocate_px4(b, Vec4(1.0, 0.01, 0.0, 0.0), 0.2, 5.0);
  expect_vec_near(b.wrench(f2), Vec4(1.0, 0.01, 0.0, 0.0), 1e-12, "small roll");
  // Below 4 f_min no allocation can deliver the thrust: the final clip sets every rotor to
  // f_min (the only place the thrust goes up).
  const Vec4 f3 = allocate_px4(b, Vec4(0.4, 0.01, 0.0, 0.0), 0.2, 5.0);
  expect_vec_near(f3, Vec4(0.2, 0.2, 0.2, 0.2), 1e-12, "all at f_min");
}

TEST(AllocatePx4, RollAndPitchTakePriorityOverYawOnAGrid) {
  // Over a grid of demands whose thrust and roll/pitch fit and whose yaw desaturation stays
  // below f_max (u1 ≤ 6 N: two rotors' f_rp sum to at most 5 N), PX4 delivers thrust, roll and
  // pitch exactly and gives up yaw only (of the same sign, not larger).
  const Mixer b(RotorLayout::kX, kArm, kC);
  int yaw_cut = 0;
  for (double u1 : {4.0, 6.0}) {
    for (double u2 : {-0.15, 0.0, 0.15}) {
      for (double u3 : {-0.1, 0.05}) {
        for (double u4 : {-0.6, -0.1, 0.1, 0.6}) {
          const Vec4 u(u1, u2, u3, u4);
          const Vec4 frp = b.thrusts(Vec4(u1, u2, u3, 0));
          ASSERT_GE(frp.minCoeff(), 0.0);
          const Vec4 w = b.wrench(allocate_px4(b, u, 0.0, 5.0));
          EXPECT_NEAR(w[0], u1, 1e-12) << u.transpose();
          EXPECT_NEAR(w[1], u2, 1e-12) << u.transpose();
          EXPECT_NEAR(w[2], u3, 1e-12) << u.transpose();
          EXPECT_GE(w[3] * u4, -1e-15) << u.transpose();
          EXPECT_LE(std::abs(w[3]), std::abs(u4) + 1e-12) << u.transpose();
          yaw_cut += std::abs(w[3]) < std::abs(u4) - 1e-9;
        }
      }
    }
  }
  EXPECT_GE(yaw_cut, 24);  // at least every |u4| = 0.6 case
}

TEST(AllocatePx4, YawHeadroomCanCostRollThroughTheFinalThrustStep) {
  // The corner where the priority is not absolute (docs/realistic-world.md#rotors-and-motors as
  // written, and PX4): u = (10, −0.15, −0.1, −0.6). The yaw desaturation lifts rotor 1 to 0 and
  // leaves rotor 2 at 5.43 (inside the 15 % headroom); the reduce-only thrust step then pushes
  // rotors 1 and 3 below 0, its half step lifts them back part way and the final clip costs roll:
  // the result is f = (0, 5, 0, 4.1429), U = (9.1429, −0.1, −0.1, −0.18286). (Values traced by hand
  // and with an independent implementation of the documented algorithm
  // (docs/realistic-world.md#rotors-and-motors).)
  const Mixer b(RotorLayout::kX, kArm, kC);
  const Vec4 f = allocate_px4(b, Vec4(10.0, -0.15, -0.1, -0.6), 0.0, 5.0);
  expect_vec_near(f, Vec4(0.0, 5.0, 0.0, 4.142900871289032), 1e-12, "thrusts");
  expect_vec_near(b.wrench(f), Vec4(9.142900871289033, -0.1, -0.1, -0.18285801742578062), 1e-12,
                  "wrench");
}

TEST(AllocateClip, ClipsEachRotor) {
  const Mixer b(RotorLayout::kPlus, kArm, kC);
  const Vec4 u(25.0, 0.5, -0.3, 0.2);
  const Vec4 raw = b.thrusts(u);
  const Vec4 f = allocate_clip(b, u, 0.5, 5.0);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(f[i], std::clamp(raw[i], 0.5, 5.0)) << i;
}

// ---------------------------------------------------------------------------------------
// Rotors: allocation + motor lag
// ---------------------------------------------------------------------------------------

TEST(Rotors, FirstSampleStartsAtTheCommandedSpeeds) {
  ActuatorParams p;
  p.model = ActuatorModel::kRotors;
  Rotors r(p);
  const Vec4 u(9.81, 0.01, -0.02, 0.003);
  const Allocation& a = r.command(u);
  EXPECT_FALSE(a.saturated);
  expect_vec_near(a.thrust, r.mixer().thrusts(u), 1e-15, "allocated");
  expect_vec_near(a.wrench, u, 1e-13, "allocated wrench");
  // No spin-up transient: the actual thrusts are the allocated ones already.
  expect_vec_near(r.thrust(), a.thrust, 1e-13, "actual thrust at t0");
  expect_vec_near(r.wrench(), u, 1e-13, "actual wrench at t0");
  // One substep with the same command changes nothing (to rounding).
  const Vec4 w = r.advance(0.001);
  expect_vec_near(w, u, 1e-13, "after a substep");
  EXPECT_EQ(w, r.wrench());
}

TEST(Rotors, MotorLagIsTheExactFirstOrderStepResponse) {
  ActuatorParams p;
  p.model = ActuatorModel::kRotors;
  p.time_constant = 0.05;
  Rotors r(p);
  const double keta = p.thrust_coefficient;
  const Vec4 u0(9.81, 0.0, 0.0, 0.0);
  (void)r.command(u0);
  Vec4 w0;
  for (int i = 0; i < 4; ++i) w0[i] = std::sqrt(r.thrust()[i] / keta);
  const Vec4 u1(14.0, 0.05, -0.02, 0.01);
  const Allocation a = r.command(u1);
  Vec4 wc;
  for (int i = 0; i < 4; ++i) wc[i] = std::sqrt(a.thrust[i] / keta);
  // Commanding does not move the rotors: the thrust changes only on advance().
  expect_vec_near(r.thrust(), Vec4::Constant(9.81 / 4), 1e-12, "after command");
  double t = 0.0;
  // 300 substeps of 1 ms, then 100 of 0.5 ms (the decay factor is recomputed).
  for (int n = 0; n < 400; ++n) {
    const double h = n < 300 ? 0.001 : 0.0005;
    const Vec4 ua = r.advance(h);
    t += h;
    Vec4 f;
    for (int i = 0; i < 4; ++i) {
      const double om = wc[i] + (w0[i] - wc[i]) * std::exp(-t / p.time_constant);
      f[i] = keta * om * om;
    }
    for (int i = 0; i < 4; ++i) ASSERT_NEAR(r.thrust()[i], f[i], 1e-11) << "n " << n;
    const Vec4 uw = r.mixer().wrench(f);
    for (int i = 0; i < 4; ++i) ASSERT_NEAR(ua[i], uw[i], 1e-11) << "n " << n;
  }
  // After 7 τ... (0.35 s): e^(−7) of the step is left.
  EXPECT_NEAR(r.wrench()[0], 14.0, 5.0 * std::exp(-7.0));
}

TEST(Rotors, ZeroTimeConstantFollowsImmediately) {
  ActuatorParams p;
  p.model = ActuatorModel::kRotors;
  p.time_constant = 0.0;
  Rotors r(p);
  (void)r.command(Vec4(9.81, 0, 0, 0));
  const Vec4 u(12.0, 0.03, 0.02, -0.01);
  (void)r.command(u);
  const Vec4 w = r.advance(0.001);
  expect_vec_near(w, u, 1e-13, "tau = 0");
  expect_vec_near(r.thrust(), r.mixer().thrusts(u), 1e-13, "tau = 0 thrusts");
}

TEST(Rotors, SaturationFlagAndAllocationMethod) {
  ActuatorParams p;
  p.model = ActuatorModel::kRotors;
  Rotors px4(p);
  EXPECT_FALSE(px4.command(Vec4(10, 0.05, 0, 0.01)).saturated);
  EXPECT_TRUE(px4.command(Vec4(25, 0, 0, 0)).saturated);    // above the top
  EXPECT_TRUE(px4.command(Vec4(10, 0, 0, 0.5)).saturated);  // yaw drives rotors below 0
  EXPECT_FALSE(px4.command(Vec4(19.9, 0, 0, 0)).saturated);
  const Allocation& a = px4.command(Vec4(10.0, 0.1, 0.05, 0.5));
  expect_vec_near(a.thrust, allocate_px4(px4.mixer(), Vec4(10.0, 0.1, 0.05, 0.5), 0.0, 5.0), 0,
                  "px4");
  expect_vec_near(a.wrench, px4.mixer().wrench(a.thrust), 0, "U_alloc = B f");
  p.allocation = AllocationMethod::kClip;
  Rotors clip(p);
  const Allocation& c = clip.command(Vec4(10.0, 0.1, 0.05, 0.5));
  EXPECT_TRUE(c.saturated);
  expect_vec_near(c.thrust, allocate_clip(clip.mixer(), Vec4(10.0, 0.1, 0.05, 0.5), 0.0, 5.0), 0,
                  "clip");
  // speed_min > 0: a thrust below 4 f_min is a saturation.
  p.speed_min = 200;
  Rotors low(p);
  EXPECT_TRUE(low.command(Vec4(0.5, 0, 0, 0)).saturated);
  EXPECT_FALSE(low.command(Vec4(1.0, 0, 0, 0)).saturated);
}

TEST(Rotors, PlusLayoutDeliversTheCommandWithinLimits) {
  ActuatorParams p;
  p.model = ActuatorModel::kRotors;
  p.layout = RotorLayout::kPlus;
  p.time_constant = 0.0;
  Rotors r(p);
  const Vec4 u(9.0, 0.04, -0.03, 0.005);
  (void)r.command(u);
  expect_vec_near(r.advance(0.001), u, 1e-13, "plus");
}

}  // namespace
}  // namespace quadtwist
