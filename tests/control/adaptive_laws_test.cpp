// The laws that adapt the super-twisting integral gain L (docs/controller.md#dual-layer,
// #barrier) and the anti-windup freeze (docs/controller.md#anti-windup): hand-computed
// steps, the dual-layer equilibrium L → c/α + margin, the barrier keeping |s| below its
// width, and which states a saturated sample holds for every controller type.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "quadtwist/control/laws.hpp"
#include "quadtwist/embedded/law.hpp"

namespace quadtwist {
namespace {

namespace em = quadtwist::embedded;

// β = 0: the surface integral stays 0, so s = ė and v = u_sw/M (as in laws_test.cpp).
ControllerParams zero_surface(Adaptation a) {
  ControllerParams p;
  p.type = ControllerType::kAstsmc;
  p.adaptation = a;
  p.beta1.setZero();
  p.beta2.setZero();
  p.beta3.setZero();
  return p;
}

double sgn(double v) { return static_cast<double>((v > 0.0) - (v < 0.0)); }

// Two samples of the dual-layer law worked by hand (axis x): L0 = 1, ū0 = 0, r0 = 0,
// a0 = 2, α = 0.5, margin = 0.1, τ = 0.01, r0 (rate) = 10, γ = 1000, Ts = 1e-3.
//   k = 0, s = +0.2: λ1 = 2, λ2 = 1, v = −2√0.2.
//     z = −1e-3; δ = 1 − 0 − 0.1 = 0.9; ū = 0.1·(1 − 0) = 0.1; L = 1 − 1e-3·10 = 0.99;
//     r = 1e-3·1000·0.9 = 0.9.
//   k = 1, s = −0.3: λ2 = 0.99, λ1 = 2√0.99, v = −2√0.99·(−√0.3) − 1e-3.
//     z = −1e-3 + 0.99e-3 = −1e-5; δ = 0.99 − 0.1/0.5 − 0.1 = 0.69;
//     ū = 0.1 + 0.1·(−0.99 − 0.1) = −0.009; L = 0.99 − 1e-3·(10 + 0.9) = 0.9791;
//     r = 0.9 + 0.69 = 1.59.
TEST(DualLayer, TwoStepsByHand) {
  ControllerParams p = zero_surface(Adaptation::kDualLayer);
  DualLayerParams& d = p.dual_layer;
  d.a0.setConstant(2.0);
  d.l_init.setConstant(1.0);
  d.alpha = 0.5;
  d.margin.setConstant(0.1);
  d.tau = 0.01;
  d.r0.setConstant(10.0);
  d.gamma.setConstant(1000.0);
  d.l_min.setConstant(0.5);
  d.l_max.setConstant(1.2);
  d.r_max.setConstant(50.0);
  SlidingLaw law(p);
  const double ts = 1e-3;
  EXPECT_NEAR(law.axis(0, 0.0, 0.2), -2.0 * std::sqrt(0.2), 1e-15);
  EXPECT_EQ(law.lambda1()[0], 2.0);
  EXPECT_EQ(law.lambda2()[0], 1.0);
  law.advance(ts);
  EXPECT_NEAR(law.z()[0], -1e-3, 1e-18);
  EXPECT_NEAR(law.dual_layer_state(0).ubar, 0.1, 1e-15);
  EXPECT_NEAR(law.dual_layer_state(0).l, 0.99, 1e-15);
  EXPECT_NEAR(law.dual_layer_state(0).r, 0.9, 1e-15);
  EXPECT_NEAR(law.lambda2_now()[0], 0.99, 1e-15);
  EXPECT_NEAR(law.lambda1_now()[0], 2.0 * std::sqrt(0.99), 1e-15);
  EXPECT_NEAR(law.axis(0, 0.0, -0.3), 2.0 * std::sqrt(0.99) * std::sqrt(0.3) - 1e-3, 1e-14);
  EXPECT_NEAR(law.lambda2()[0], 0.99, 1e-15);
  law.advance(ts);
  EXPECT_NEAR(law.z()[0], -1e-5, 1e-17);
  EXPECT_NEAR(law.dual_layer_state(0).ubar, -0.009, 1e-15);
  EXPECT_NEAR(law.dual_layer_state(0).l, 0.9791, 1e-15);
  EXPECT_NEAR(law.dual_layer_state(0).r, 1.59, 1e-14);
}

// Many samples against the recurrence written out here, both signs of s, both clamps of L
// and the bound of r hit; s = 0 (sign 0) leaves z and moves ū toward 0.
TEST(DualLayer, RecurrenceWithClampsOnEveryAxis) {
  ControllerParams p = zero_surface(Adaptation::kDualLayer);
  DualLayerParams& d = p.dual_layer;
  d.l_init << 1, 2, 0.5, 20, 30, 10;
  d.l_min << 0.5, 0.5, 0.5, 5, 5, 5;
  d.l_max << 1.2, 3, 2, 40, 40, 40;
  d.r_max << 2, 3, 4, 50, 60, 70;
  d.alpha = 0.8;
  d.tau = 0.02;
  d.gamma.setConstant(200.0);
  SlidingLaw law(p);
  const double ts = 1e-3;
  struct Ref {
    double l, ubar = 0.0, r = 0.0, z = 0.0;
  };
  std::vector<Ref> ref;
  for (int i = 0; i < 6; ++i) ref.push_back({d.l_init[i]});
  bool hit_min[6] = {}, hit_max[6] = {}, hit_rmax[6] = {};
  for (int k = 0; k < 3000; ++k) {
    for (int i = 0; i < 6; ++i) {
      // Alternating s first (ū ≈ 0: L falls to l_min), then one sign (|ū| → L: L rises).
      const double s = k % 97 == 0 ? 0.0 : (k < 1500 ? (k % 2 ? 0.3 : -0.2) : 0.1 * (i + 1));
      Ref& e = ref[static_cast<std::size_t>(i)];
      const double v = law.axis(i, 0.0, s);
      ASSERT_EQ(law.lambda2()[i], e.l) << k << " " << i;
      ASSERT_EQ(v, -(d.a0[i] * std::sqrt(e.l)) * (std::sqrt(std::abs(s)) * sgn(s)) + e.z);
      const double delta = e.l - std::abs(e.ubar) / d.alpha - d.margin[i];
      e.z += -ts * e.l * sgn(s);
      const double ubar = e.ubar + (ts / d.tau) * (e.l * sgn(s) - e.ubar);
      const double l = std::clamp(e.l - ts * (d.r0[i] + e.r) * sgn(delta), d.l_min[i], d.l_max[i]);
      e.r = std::min(e.r + ts * d.gamma[i] * std::abs(delta), d.r_max[i]);
      e.ubar = ubar;
      e.l = l;
      hit_min[i] = hit_min[i] || l == d.l_min[i];
      hit_max[i] = hit_max[i] || l == d.l_max[i];
      hit_rmax[i] = hit_rmax[i] || e.r == d.r_max[i];
    }
    law.advance(ts);
    for (int i = 0; i < 6; ++i) {
      const Ref& e = ref[static_cast<std::size_t>(i)];
      ASSERT_EQ(law.dual_layer_state(i).l, e.l) << k << " " << i;
      ASSERT_EQ(law.dual_layer_state(i).ubar, e.ubar) << k << " " << i;
      ASSERT_EQ(law.dual_layer_state(i).r, e.r) << k << " " << i;
      ASSERT_EQ(law.z()[i], e.z) << k << " " << i;
    }
  }
  for (int i = 0; i < 6; ++i) {
    EXPECT_TRUE(hit_min[i]) << "l_min, axis " << i;
    EXPECT_TRUE(hit_max[i]) << "l_max, axis " << i;
    EXPECT_TRUE(hit_rmax[i]) << "r_max, axis " << i;
  }
}

// Under a constant perturbation rate c (ṡ = v + d, d = c t) the super-twisting z tracks −d,
// so L sign(s) averages c, ū → c, and the gain settles where δ = L − |ū|/α − margin
// changes sign: L → c/α + margin. L then steps by ±Ts(r0 + r) ≤ Ts(r0 + r_max) per sample
// around it, and ū keeps a ripple of about L·Ts/τ; with Ts = 1 ms, τ = 0.1 s both are
// below 1 % of the equilibrium here, so the mean over the last 10 s must be within 1 % and
// every sample within 3 %.
TEST(DualLayer, GainSettlesAtRateOverAlphaPlusMargin) {
  for (double c : {0.5, -1.5}) {
    ControllerParams p = zero_surface(Adaptation::kDualLayer);
    SlidingLaw law(p);
    const DualLayerParams& d = p.dual_layer;
    const double ts = 1e-3, target = std::abs(c) / d.alpha + d.margin[0];
    double s = 0.0, sum = 0.0, worst = 0.0;
    int n = 0;
    for (int k = 0; k < 30000; ++k) {
      const double t0 = k * ts, t1 = (k + 1) * ts;
      const double v = law.axis(0, 0.0, s);
      law.advance(ts);
      s += ts * v + c * (t1 * t1 - t0 * t0) / 2.0;  // d = c t integrated exactly
      if (t0 >= 20.0) {
        const double l = law.lambda2_now()[0];
        sum += l;
        worst = std::max(worst, std::abs(l - target));
        ++n;
      }
    }
    EXPECT_NEAR(sum / n, target, 0.01 * target) << "c = " << c;
    EXPECT_LT(worst, 0.03 * target) << "c = " << c;
    EXPECT_NEAR(law.dual_layer_state(0).ubar, c, 0.05 * std::abs(c)) << "c = " << c;
  }
}

// Barrier gains by hand (axis x: F = 1, w = 0.1, l_max = 20, k_reach = 10, L0 = 1, a0 = 2):
//   reaching, s = 0.5: L_k = 1; step: L = 1 + 1e-3·10·0.5 = 1.005, still reaching (0.5 > w/2).
//   s = −0.05 (= w/2): L_k = 1.005; step: L = 1.005 + 1e-3·10·0.05 = 1.0055, entered.
//   entered, s = 0.05: L_k = 1·0.1/0.05 = 2; s = −0.099: 0.1/0.001 = 100 → l_max = 20;
//   s = 0.1 (≥ w): l_max; s = 0: F = 1.
TEST(Barrier, GainsByHand) {
  ControllerParams p = zero_surface(Adaptation::kBarrier);
  SlidingLaw law(p);
  const double ts = 1e-3;
  (void)law.axis(0, 0.0, 0.5);
  EXPECT_EQ(law.lambda2()[0], 1.0);
  EXPECT_EQ(law.lambda1()[0], 2.0);
  law.advance(ts);
  EXPECT_NEAR(law.barrier_state(0).l, 1.005, 1e-15);
  EXPECT_FALSE(law.barrier_state(0).entered);
  EXPECT_NEAR(law.z()[0], -1e-3, 1e-18);
  EXPECT_NEAR(law.lambda2_now()[0], 1.005, 1e-15);  // reaching: the state L_N
  (void)law.axis(0, 0.0, -0.05);
  EXPECT_NEAR(law.lambda2()[0], 1.005, 1e-15);
  law.advance(ts);
  EXPECT_NEAR(law.barrier_state(0).l, 1.0055, 1e-15);
  EXPECT_TRUE(law.barrier_state(0).entered);
  const double l_entered = law.barrier_state(0).l;
  // Entered: the final gain is that of the last sample, not a new one.
  EXPECT_NEAR(law.lambda2_now()[0], 1.005, 1e-15);
  const double cases[][2] = {{0.05, 2.0}, {-0.099, 20.0}, {0.1, 20.0}, {-3.0, 20.0}, {0.0, 1.0}};
  for (const auto& c : cases) {
    (void)law.axis(0, 0.0, c[0]);
    EXPECT_NEAR(law.lambda2()[0], c[1], 1e-12) << c[0];
    EXPECT_NEAR(law.lambda1()[0], 2.0 * std::sqrt(c[1]), 1e-12) << c[0];
    law.advance(ts);
    EXPECT_EQ(law.barrier_state(0).l, l_entered);  // no more reaching growth
    EXPECT_NEAR(law.lambda2_now()[0], c[1], 1e-12);
  }
  // The reaching growth stops at l_max.
  ControllerParams q = zero_surface(Adaptation::kBarrier);
  q.barrier.k_reach.setConstant(1e5);
  SlidingLaw fast(q);
  for (int k = 0; k < 10; ++k) {
    (void)fast.axis(0, 0.0, 1.0);
    fast.advance(ts);
  }
  EXPECT_EQ(fast.barrier_state(0).l, 20.0);
}

// Once the barrier phase has begun, |s| stays below the width w whatever the perturbation's
// amplitude (d = a sin(ω t), |ḋ| up to 40 here, far above the floor F = 1), since L grows
// without bound as |s| → w (up to l_max, which is set high enough here).
TEST(Barrier, SlidingVariableStaysBelowTheWidthAfterEntry) {
  for (double a : {0.5, 4.0, 20.0}) {
    ControllerParams p = zero_surface(Adaptation::kBarrier);
    p.barrier.l_max.setConstant(1e6);
    SlidingLaw law(p);
    const double ts = 1e-4, w_d = 2.0, width = p.barrier.width[0];
    double s = 1.0, max_after = 0.0;
    bool entered = false;
    for (int k = 0; k < 100000; ++k) {
      const double t0 = k * ts, t1 = (k + 1) * ts;
      const double v = law.axis(0, 0.0, s);
      law.advance(ts);
      entered = entered || law.barrier_state(0).entered;
      s += ts * v + (a / w_d) * (std::cos(w_d * t0) - std::cos(w_d * t1));
      if (entered) max_after = std::max(max_after, std::abs(s));
    }
    EXPECT_TRUE(entered) << a;
    EXPECT_LT(max_after, width) << "a = " << a;
  }
}

// ---- anti-windup freeze ----------------------------------------------------------------

struct Snapshot {
  double integral[6], z[6], l1[6], l2[6], dl[6], ubar[6], r[6], bl[6];
  bool entered[6];
  double filter_p[2];
};

Snapshot snap(const em::Cascade<double>& c) {
  Snapshot s{};
  for (int i = 0; i < 6; ++i) {
    s.integral[i] = c.law().integral()[i];
    s.z[i] = c.law().z()[i];
    s.l1[i] = c.law().lambda1_now(i);
    s.l2[i] = c.law().lambda2_now(i);
    s.dl[i] = c.law().dual_layer_state(i).l;
    s.ubar[i] = c.law().dual_layer_state(i).ubar;
    s.r[i] = c.law().dual_layer_state(i).r;
    s.bl[i] = c.law().barrier_state(i).l;
    s.entered[i] = c.law().barrier_state(i).entered;
  }
  s.filter_p[0] = c.filter().rate()[0];  // q moves by Ts·q̇ (p by Ts·q, 0 after one sample)
  s.filter_p[1] = c.filter().rate()[1];
  return s;
}

struct Law {
  ControllerType type;
  Adaptation adaptation;
};
constexpr Law kLaws[] = {{ControllerType::kAstsmc, Adaptation::kPaper},
                         {ControllerType::kAstsmc, Adaptation::kShtessel},
                         {ControllerType::kAstsmc, Adaptation::kDualLayer},
                         {ControllerType::kAstsmc, Adaptation::kBarrier},
                         {ControllerType::kStsmc, Adaptation::kPaper},
                         {ControllerType::kSmc, Adaptation::kPaper},
                         {ControllerType::kPid, Adaptation::kPaper}};

/// One sample from state `x` with `anti_windup` and the caller's `saturated`; returns
/// (before, after) and whether the law saw an eq. (2) guard.
std::pair<Snapshot, Snapshot> one_sample(const Law& l, AntiWindup aw, const double (&x)[12],
                                         bool saturated, bool& guarded) {
  ControllerParams p;
  p.type = l.type;
  p.adaptation = l.adaptation;
  p.mu.setConstant(0.05);
  p.anti_windup = aw;
  p.lambda1_init.setConstant(1.0);
  p.barrier.width.setConstant(1e-9);  // no axis enters the barrier phase here
  em::Cascade<double> c(to_embedded(p));
  em::Reference<double> r;
  r.pos[0] = 0.3;
  r.pos[2] = 1.0;
  r.psi = 0.2;
  em::Output<double> out;
  // A first sample away from any guard, so that the filter and the integrals are nonzero.
  const double calm[12] = {0.1, -0.1, 1.05, 0.01, -0.02, 0.21, 0.1, 0.1, 0.05, 0.1, 0.1, 0.1};
  c.compute(calm, r, out);
  EXPECT_FALSE(c.guarded());
  c.advance(1e-3, false);
  c.compute(x, r, out);
  guarded = c.guarded();
  const Snapshot before = snap(c);
  c.advance(1e-3, saturated);
  return {before, snap(c)};
}

/// Whether every integrator and gain state of `l` stayed (true) or all of those the law has
/// moved (false); I and the command filter always advance.
void expect_held(const Law& l, const Snapshot& b, const Snapshot& a, bool held, const char* what) {
  SCOPED_TRACE(::testing::Message() << what << " type " << static_cast<int>(l.type)
                                    << " adaptation " << static_cast<int>(l.adaptation));
  const bool pid = l.type == ControllerType::kPid;
  EXPECT_NE(b.filter_p[0], a.filter_p[0]);
  for (int i = 0; i < 6; ++i) {
    if (pid) {
      EXPECT_EQ(b.integral[i] == a.integral[i], held) << "∫e " << i;
      continue;
    }
    EXPECT_NE(b.integral[i], a.integral[i]) << "I " << i;  // the surface integral advances
    if (l.type == ControllerType::kSmc) continue;          // smc has nothing else
    EXPECT_EQ(b.z[i] == a.z[i], held) << "z " << i;
    if (l.type != ControllerType::kAstsmc) continue;
    switch (l.adaptation) {
      case Adaptation::kPaper:
      case Adaptation::kShtessel:
        EXPECT_EQ(b.l1[i] == a.l1[i], held) << "λ1 " << i;
        break;
      case Adaptation::kDualLayer:
        EXPECT_EQ(b.dl[i] == a.dl[i], held) << "L " << i;
        EXPECT_EQ(b.ubar[i] == a.ubar[i], held) << "ū " << i;
        EXPECT_EQ(b.r[i] == a.r[i], held) << "r " << i;
        break;
      case Adaptation::kBarrier:
        // These samples have |s| > w/2 on every axis, so the phase stays reaching.
        EXPECT_FALSE(a.entered[i]);
        EXPECT_EQ(b.bl[i] == a.bl[i], held) << "L " << i;
        break;
    }
  }
}

// The thrust floor engages (the vehicle 5 m above the setpoint): with freeze nothing but I
// and the filter moves; without it everything does. The same from the caller's flag on a
// sample without any guard; and with freeze but no saturation the states move.
TEST(AntiWindup, FreezeHoldsIntegralsAndGainsOnSaturatedSamples) {
  const double high[12] = {0.5, -0.4, 6.0, 0.05, -0.05, 0.3, 0.3, -0.2, 0.4, 0.2, -0.3, 0.1};
  const double calm[12] = {0.5, -0.4, 1.4, 0.05, -0.05, 0.3, 0.3, -0.2, 0.4, 0.2, -0.3, 0.1};
  for (const Law& l : kLaws) {
    bool g = false;
    auto [b1, a1] = one_sample(l, AntiWindup::kFreeze, high, false, g);
    EXPECT_TRUE(g);
    expect_held(l, b1, a1, true, "floor, freeze");
    auto [b2, a2] = one_sample(l, AntiWindup::kNone, high, false, g);
    expect_held(l, b2, a2, false, "floor, none");
    auto [b3, a3] = one_sample(l, AntiWindup::kFreeze, calm, true, g);
    EXPECT_FALSE(g);
    expect_held(l, b3, a3, true, "allocator, freeze");
    auto [b4, a4] = one_sample(l, AntiWindup::kFreeze, calm, false, g);
    expect_held(l, b4, a4, false, "unsaturated, freeze");
    auto [b5, a5] = one_sample(l, AntiWindup::kNone, calm, true, g);
    expect_held(l, b5, a5, false, "allocator, none");
  }
}

// The barrier's phase test still runs on a frozen sample: |s| ≤ w/2 enters the barrier
// phase even though the reaching growth is held.
TEST(AntiWindup, BarrierPhaseTestRunsWhileFrozen) {
  ControllerParams p = zero_surface(Adaptation::kBarrier);
  SlidingLaw law(p);
  (void)law.axis(0, 0.0, 0.01);
  (void)law.axis(1, 0.0, 0.5);
  law.advance(1e-3, true);
  EXPECT_TRUE(law.barrier_state(0).entered);
  EXPECT_FALSE(law.barrier_state(1).entered);
  EXPECT_EQ(law.barrier_state(1).l, 1.0);
  EXPECT_EQ(law.z()[1], 0.0);
}

}  // namespace
}  // namespace quadtwist
