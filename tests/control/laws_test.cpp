#include "quadtwist/control/laws.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace quadtwist {
namespace {

// With β1 = β2 = β3 = 0 the surface integral stays 0, so s = ė and v = u_sw/M: a scalar
// double integrator ë = v + d driven by SlidingLaw::axis(0, e, ė) is exactly ṡ = u + d.
ControllerParams zero_surface(ControllerType type) {
  ControllerParams p;
  p.type = type;
  p.beta1.setZero();
  p.beta2.setZero();
  p.beta3.setZero();
  return p;
}

// Closed loop ṡ = v + d with d(t) = a sin(w t), v held over each sample and d integrated
// exactly: s_{k+1} = s_k + Ts v_k + (a/w)(cos(w t_k) − cos(w t_{k+1})).
struct StaStats {
  double max_s = 0.0;      ///< max |s_k| for t_k ≥ t_from
  double max_sdot = 0.0;   ///< max |v_k + d(t_k)| for t_k ≥ t_from
  double max_z_err = 0.0;  ///< max |z_k + d(t_k)| for t_k ≥ t_from
  double settle = -1.0;    ///< first t after which |s| ≤ band to the end
};

StaStats run_sta(double lambda1, double lambda2, double a, double w, double s0, double ts,
                 double t_end, double t_from, double band) {
  ControllerParams p = zero_surface(ControllerType::kStsmc);
  p.lambda1.setConstant(lambda1);
  p.lambda2.setConstant(lambda2);
  SlidingLaw law(p);
  StaStats st;
  double s = s0;
  const auto n = static_cast<long>(std::llround(t_end / ts));
  for (long k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * ts, t1 = static_cast<double>(k + 1) * ts;
    const double d = a * std::sin(w * t);
    const double z = law.z()[0];
    const double v = law.axis(0, 0.0, s);
    if (std::abs(s) > band) {
      st.settle = -1.0;
    } else if (st.settle < 0.0) {
      st.settle = t;
    }
    if (t >= t_from) {
      st.max_s = std::max(st.max_s, std::abs(s));
      st.max_sdot = std::max(st.max_sdot, std::abs(v + d));
      st.max_z_err = std::max(st.max_z_err, std::abs(z + d));
    }
    law.advance(ts);
    const double dint = w != 0.0 ? (a / w) * (std::cos(w * t) - std::cos(w * t1)) : 0.0;
    s = s + ts * v + dint;
  }
  return st;
}

TEST(SlidingLaw, ZeroSurfaceGivesSEqualsEdot) {
  ControllerParams p = zero_surface(ControllerType::kStsmc);
  p.lambda1.setConstant(2.0);
  p.lambda2.setConstant(3.0);
  SlidingLaw law(p);
  const double v = law.axis(0, 5.0, 0.25);
  EXPECT_EQ(law.s()[0], 0.25);
  EXPECT_DOUBLE_EQ(v, -2.0 * 0.5);  // z(0) = 0
  law.advance(0.01);
  EXPECT_EQ(law.surface_integral()[0], 0.0);
  EXPECT_DOUBLE_EQ(law.z()[0], -0.01 * 3.0);
  const double v1 = law.axis(0, -5.0, -0.04);
  EXPECT_EQ(law.s()[0], -0.04);
  EXPECT_DOUBLE_EQ(v1, 2.0 * 0.2 - 0.03);
}

// Surface of eq. (8)–(9): A = β1 sig(e)^α1 + β2 sig(ė)^α2 + β3 e, α2 = 2α1/(1+α1);
// s = ė + I with I += Ts·A.
TEST(SlidingLaw, SurfaceAccelAndIntegral) {
  const double a1 = 0.6, a2 = 2.0 * a1 / (1.0 + a1);
  const double b1 = 1.5, b2 = 2.5, b3 = 0.7;
  for (double e : {-2.0, -0.3, 0.0, 0.4, 3.0}) {
    for (double de : {-1.5, 0.0, 0.2, 2.0}) {
      const double expected = b1 * std::copysign(std::pow(std::abs(e), a1), e) * (e != 0.0) +
                              b2 * std::copysign(std::pow(std::abs(de), a2), de) * (de != 0.0) +
                              b3 * e;
      EXPECT_NEAR(surface_accel(e, de, a1, b1, b2, b3), expected, 1e-14) << e << " " << de;
    }
  }
  ControllerParams p;
  p.type = ControllerType::kSmc;
  p.k.setZero();
  p.alpha1 = a1;
  p.beta1.setConstant(b1);
  p.beta2.setConstant(b2);
  p.beta3.setConstant(b3);
  SlidingLaw law(p);
  const double ts = 0.002;
  double integral = 0.0;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 50; ++k) {
    const double e = u(rng), de = u(rng);
    const double v = law.axis(2, e, de);
    const double a = surface_accel(e, de, a1, b1, b2, b3);
    EXPECT_NEAR(law.s()[2], de + integral, 1e-13);
    EXPECT_NEAR(v, -a, 1e-13);  // k = 0: v = −A
    law.advance(ts);
    integral += ts * a;
    EXPECT_NEAR(law.surface_integral()[2], integral, 1e-13);
  }
}

// docs/testing.md#test-oracles (Levant): discrete super-twisting on ṡ = u + d, |ḋ| ≤ L, k1 = 1.5√L,
// k2 = 1.1L: once on the sliding mode max|s| ∝ Ts² and max|ṡ| ∝ Ts.
TEST(SlidingLaw, DiscreteSuperTwistingAccuracyScalesWithTs) {
  const double a = 1.0, w = 2.0, lip = a * w;
  const double k1 = 1.5 * std::sqrt(lip), k2 = 1.1 * lip;
  const double ts[3] = {1e-3, 5e-4, 2.5e-4};
  StaStats st[3];
  for (int j = 0; j < 3; ++j) st[j] = run_sta(k1, k2, a, w, 1.0, ts[j], 20.0, 10.0, 1e-3);
  for (int j = 0; j < 3; ++j) {
    ASSERT_GE(st[j].settle, 0.0);
    EXPECT_LT(st[j].settle, 10.0);  // on the sliding mode before the measuring window
    EXPECT_LT(st[j].max_s, 10.0 * ts[j] * ts[j] * (1.0 + lip));
  }
  for (int j = 0; j < 2; ++j) {
    const double rs = st[j].max_s / st[j + 1].max_s;
    const double rd = st[j].max_sdot / st[j + 1].max_sdot;
    EXPECT_GT(rs, 3.2) << "Ts " << ts[j];  // ≈ 4: max|s| ∝ Ts²
    EXPECT_LT(rs, 4.8) << "Ts " << ts[j];
    EXPECT_GT(rd, 1.6) << "Ts " << ts[j];  // ≈ 2: max|ṡ| ∝ Ts
    EXPECT_LT(rd, 2.4) << "Ts " << ts[j];
  }
}

// Finite-time convergence with bounded ḋ, and z estimates −d on the sliding mode.
TEST(SlidingLaw, StsmcConvergesInFiniteTimeAndZCancelsDisturbance) {
  const double a = 0.8, w = 1.5, lip = a * w;
  const double ts = 1e-3;
  const StaStats st =
      run_sta(1.5 * std::sqrt(lip) * 1.5, 1.1 * lip * 1.5, a, w, 3.0, ts, 15.0, 8.0, 1e-4);
  ASSERT_GE(st.settle, 0.0);
  EXPECT_LT(st.settle, 8.0);
  EXPECT_LT(st.max_s, 1e-4);
  EXPECT_LT(st.max_z_err, 0.05);  // |z + d| = O(Ts)
  // Without the disturbance the residual is far smaller still (pure discretisation chatter).
  const StaStats st0 = run_sta(2.0, 1.5, 0.0, 0.0, 3.0, ts, 15.0, 8.0, 1e-4);
  EXPECT_LT(st0.max_s, 1e-5);
}

// docs/testing.md#test-oracles: if (s, z, t) solves the unperturbed STA so does (c s, √c z, √c t):
// the convergence time from c·s0 (z0 = 0) is √c times that from s0.
TEST(SlidingLaw, SuperTwistingHomogeneity) {
  const double ts = 1e-5, s0 = 0.5, rel_band = 1e-5;
  const double base = run_sta(1.5, 1.1, 0.0, 0.0, s0, ts, 12.0, 1e9, rel_band * s0).settle;
  ASSERT_GT(base, 0.1);
  for (double c : {4.0, 9.0}) {
    const double tc =
        run_sta(1.5, 1.1, 0.0, 0.0, c * s0, ts, 12.0 * std::sqrt(c), 1e9, rel_band * c * s0).settle;
    ASSERT_GT(tc, 0.0);
    EXPECT_NEAR(tc / base, std::sqrt(c), 0.005 * std::sqrt(c)) << "c = " << c;
  }
}

// docs/testing.md#test-oracles (Bhat–Bernstein): with β3 = 0 and s ≡ 0 the error obeys ë = −β1
// sig(e)^α1 − β2 sig(ė)^α2; the settling time from (c e0, c^((1+α1)/2) ė0) is c^((1−α1)/2) times
// that from (e0, ė0). Integrated finely with RK4 on surface_accel.
double bhat_bernstein_settle(double e0, double de0, double alpha1, double scale_e, double scale_v) {
  const double b1 = 1.0, b2 = 2.0, h = 2e-5;
  const auto f = [&](double e, double de) { return -surface_accel(e, de, alpha1, b1, b2, 0.0); };
  double e = e0, de = de0, settle = -1.0;
  const double band_e = 1e-6 * scale_e, band_v = 1e-6 * scale_v;
  const long n = std::lround(25.0 * std::max(1.0, std::pow(scale_e, 0.5)) / h);
  for (long k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * h;
    if (std::abs(e) > band_e || std::abs(de) > band_v) {
      settle = -1.0;
    } else if (settle < 0.0) {
      settle = t;
    }
    const double k1e = de, k1v = f(e, de);
    const double k2e = de + 0.5 * h * k1v, k2v = f(e + 0.5 * h * k1e, de + 0.5 * h * k1v);
    const double k3e = de + 0.5 * h * k2v, k3v = f(e + 0.5 * h * k2e, de + 0.5 * h * k2v);
    const double k4e = de + h * k3v, k4v = f(e + h * k3e, de + h * k3v);
    e += h / 6.0 * (k1e + 2.0 * k2e + 2.0 * k3e + k4e);
    de += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
  }
  return settle;
}

TEST(SlidingLaw, BhatBernsteinSurfaceHomogeneity) {
  const double alpha1 = 0.5, e0 = 1.0, de0 = -0.5;
  const double base = bhat_bernstein_settle(e0, de0, alpha1, 1.0, 1.0);
  ASSERT_GT(base, 0.5);
  for (double c : {4.0, 0.25}) {
    const double cv = std::pow(c, (1.0 + alpha1) / 2.0);
    const double tc = bhat_bernstein_settle(c * e0, cv * de0, alpha1, c, cv);
    ASSERT_GT(tc, 0.0);
    const double expected = std::pow(c, (1.0 - alpha1) / 2.0);
    EXPECT_NEAR(tc / base, expected, 0.005 * expected) << "c = " << c;
  }
}

// astsmc, paper adaptation: λ1 grows at exactly ω1 √(γ1/2) per second while |s| > μ.
TEST(SlidingLaw, PaperAdaptationGrowsAtConstantRate) {
  ControllerParams p = zero_surface(ControllerType::kAstsmc);
  p.omega1 << 5, 4, 3, 10, 8, 6;
  p.gamma1 << 2, 3, 0.5, 2, 8, 1;
  p.mu.setConstant(0.1);
  p.lambda1_init << 0.0, 0.7, 1.0, 0.0, 2.0, 0.5;
  SlidingLaw law(p);
  const double ts = 1e-3;
  const int n = 1000;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> mag(0.1000001, 3.0);
  for (int k = 0; k < n; ++k) {
    for (int i = 0; i < 6; ++i) {
      const double sgn = (k + i) % 2 == 0 ? 1.0 : -1.0;
      (void)law.axis(i, 0.0, sgn * mag(rng));
    }
    law.advance(ts);
  }
  for (int i = 0; i < 6; ++i) {
    const double rate = p.omega1[i] * std::sqrt(p.gamma1[i] / 2.0);
    EXPECT_NEAR(law.lambda1()[i], p.lambda1_init[i] + n * ts * rate, 1e-12) << "axis " << i;
  }
}

// Dead band: |s| ≤ μ freezes λ1 (|s| = μ included).
TEST(SlidingLaw, PaperAdaptationFrozenInDeadBand) {
  ControllerParams p = zero_surface(ControllerType::kAstsmc);
  p.mu.setConstant(0.05);
  p.lambda1_init.setConstant(1.25);
  SlidingLaw law(p);
  for (int k = 0; k < 100; ++k) {
    for (int i = 0; i < 6; ++i) {
      const double s = i == 0 ? 0.05 : (i == 1 ? -0.05 : 0.049 * std::sin(0.1 * k + i));
      (void)law.axis(i, 0.0, s);
    }
    law.advance(1e-3);
  }
  for (int i = 0; i < 6; ++i) EXPECT_EQ(law.lambda1()[i], 1.25) << i;
  // The paper's μ = 0: only s exactly 0 freezes; any nonzero s grows λ1.
  ControllerParams q = zero_surface(ControllerType::kAstsmc);
  SlidingLaw law0(q);
  (void)law0.axis(0, 0.0, 0.0);
  (void)law0.axis(1, 0.0, 1e-300);
  law0.advance(0.01);
  EXPECT_EQ(law0.lambda1()[0], 0.0);
  EXPECT_NEAR(law0.lambda1()[1], 0.01 * 5.0, 1e-15);  // ω1 = 5 on y
}

// λ2 = χ + ε²/4 + λ1 ε/4 at every sample (eq. 13/22); with the paper's values λ2(0) = 7.25.
TEST(SlidingLaw, Lambda2FollowsLambda1EverySample) {
  EXPECT_DOUBLE_EQ(lambda2_of(0.0, 1.0, 5.0), 7.25);
  EXPECT_DOUBLE_EQ(lambda2_of(2.0, 1.5, 6.0), 1.5 + 9.0 + 3.0);
  ControllerParams p = zero_surface(ControllerType::kAstsmc);
  p.chi << 1, 2, 0.5, 1, 3, 1;
  p.epsilon << 5, 4.5, 6, 5, 8, 10;
  SlidingLaw law(p);
  for (int i = 0; i < 6; ++i) {
    EXPECT_DOUBLE_EQ(law.lambda2()[i], p.chi[i] + p.epsilon[i] * p.epsilon[i] / 4.0);
  }
  for (int k = 0; k < 300; ++k) {
    for (int i = 0; i < 6; ++i) (void)law.axis(i, 0.0, 0.3 * std::cos(0.05 * k + i));
    for (int i = 0; i < 6; ++i) {
      const double l1 = law.lambda1()[i];
      EXPECT_NEAR(law.lambda2()[i],
                  p.chi[i] + p.epsilon[i] * p.epsilon[i] / 4.0 + l1 * p.epsilon[i] / 4.0, 1e-12);
    }
    law.advance(1e-3);
    for (int i = 0; i < 6; ++i) {
      EXPECT_NEAR(law.lambda2_now()[i], lambda2_of(law.lambda1()[i], p.chi[i], p.epsilon[i]),
                  1e-12);
    }
  }
  EXPECT_GT(law.lambda1()[0], 1.4);  // it did adapt (0.3 s at rate 5)
}

// Integral form: z_{k+1} = z_k − Ts λ2(λ1_k) sign(s_k), and u_sw = −λ1 sig(s)^½ + z.
TEST(SlidingLaw, IntegralFormUsesLambda2AtEachSample) {
  ControllerParams p = zero_surface(ControllerType::kAstsmc);
  SlidingLaw law(p);
  const double ts = 1e-3;
  const double rate = 5.0;  // ω1 √(γ1/2) on x with the paper's values
  double z = 0.0, l1 = 0.0;
  for (int k = 0; k < 200; ++k) {
    const double s = 0.04 * (k % 3 == 0 ? -1.0 : 1.0);
    const double v = law.axis(0, 0.0, s);
    EXPECT_NEAR(v, -l1 * std::sqrt(0.04) * sign(s) + z, 1e-12) << k;
    law.advance(ts);
    z += -ts * lambda2_of(l1, 1.0, 5.0) * sign(s);
    l1 += ts * rate;
  }
  EXPECT_NEAR(law.z()[0], z, 1e-12);
  EXPECT_NEAR(law.lambda1()[0], l1, 1e-12);
}

// Literal form: u_sw = −λ1 sig(s)^½ − λ2 w, ẇ = sign(s). With constant λ1 (hence λ2) it equals
// the integral form; while λ1 adapts, λ2(t) ∫sign(s) ≠ ∫λ2 sign(s) (docs/errata.md).
TEST(SlidingLaw, LiteralAndIntegralFormsAgreeOnlyWithConstantGains) {
  const auto make = [](SwitchingForm form, double mu) {
    ControllerParams p = zero_surface(ControllerType::kAstsmc);
    p.switching_form = form;
    p.mu.setConstant(mu);
    p.lambda1_init.setConstant(3.0);
    return SlidingLaw(p);
  };
  // Frozen gains (|s| ≤ μ always): identical outputs.
  SlidingLaw lit = make(SwitchingForm::kLiteral, 1.0), itg = make(SwitchingForm::kIntegral, 1.0);
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(-0.9, 0.9);
  for (int k = 0; k < 500; ++k) {
    const double s = u(rng);
    EXPECT_NEAR(lit.axis(0, 0.0, s), itg.axis(0, 0.0, s), 1e-12) << k;
    lit.advance(1e-3);
    itg.advance(1e-3);
  }
  EXPECT_EQ(lit.lambda1()[0], 3.0);
  // Adapting gains (μ = 0) and s > 0 for n samples:
  //   integral z_n = −Ts Σ_k λ2(λ1_k),   literal −λ2(λ1_n) · n Ts.
  SlidingLaw lit2 = make(SwitchingForm::kLiteral, 0.0), itg2 = make(SwitchingForm::kIntegral, 0.0);
  const int n = 400;
  const double ts = 1e-3, rate = 5.0;
  double z_expected = 0.0;
  for (int k = 0; k < n; ++k) {
    (void)lit2.axis(0, 0.0, 1.0);
    (void)itg2.axis(0, 0.0, 1.0);
    z_expected -= ts * lambda2_of(3.0 + k * ts * rate, 1.0, 5.0);
    lit2.advance(ts);
    itg2.advance(ts);
  }
  const double l1n = 3.0 + n * ts * rate;
  const double s = 0.25;
  const double v_lit = lit2.axis(0, 0.0, s), v_itg = itg2.axis(0, 0.0, s);
  EXPECT_NEAR(v_itg, -l1n * 0.5 + z_expected, 1e-9);
  EXPECT_NEAR(v_lit, -l1n * 0.5 - lambda2_of(l1n, 1.0, 5.0) * n * ts, 1e-9);
  EXPECT_NEAR(lit2.z()[0], n * ts, 1e-12);  // w = ∫sign(s)
  // The difference is λ2(t)·∫sign − ∫λ2 sign = (ε/4)·rate·Ts² Σ (n − k) ≈ (ε/4)·rate·T²/2.
  EXPECT_GT(std::abs(v_lit - v_itg), 0.4);
}

// Shtessel, Taleb, Plestan (2012): λ̇1 = ω1 √(γ1/2) sign(|s| − μ) while λ1 > λ1_min, else η.
TEST(SlidingLaw, ShtesselAdaptationDecreasesInsideBand) {
  ControllerParams p = zero_surface(ControllerType::kAstsmc);
  p.adaptation = Adaptation::kShtessel;
  p.mu.setConstant(0.05);
  p.lambda1_init.setConstant(2.0);
  SlidingLaw law(p);
  const double ts = 1e-3;
  const int n = 100;
  for (int k = 0; k < n; ++k) {
    (void)law.axis(0, 0.0, 0.01);  // |s| < μ: decreases
    (void)law.axis(1, 0.0, -0.2);  // |s| > μ: increases
    (void)law.axis(2, 0.0, 0.05);  // |s| = μ: sign(0) = 0, unchanged
    (void)law.axis(3, 0.0, -0.0);  // s = 0 < μ: decreases
    (void)law.axis(4, 0.0, 0.049);
    (void)law.axis(5, 0.0, 0.051);
    law.advance(ts);
  }
  const double r_pos = 5.0, r_att = 10.0;  // ω1 √(γ1/2) with γ1 = 2
  EXPECT_NEAR(law.lambda1()[0], 2.0 - n * ts * r_pos, 1e-12);
  EXPECT_NEAR(law.lambda1()[1], 2.0 + n * ts * r_pos, 1e-12);
  EXPECT_EQ(law.lambda1()[2], 2.0);
  EXPECT_NEAR(law.lambda1()[3], 2.0 - n * ts * r_att, 1e-12);
  EXPECT_NEAR(law.lambda1()[4], 2.0 - n * ts * r_att, 1e-12);
  EXPECT_NEAR(law.lambda1()[5], 2.0 + n * ts * 5.0, 1e-12);
}

// Floor: at or below λ1_min the rate is η, whatever s is; above it the ω1 law resumes.
TEST(SlidingLaw, ShtesselAdaptationFloor) {
  ControllerParams p = zero_surface(ControllerType::kAstsmc);
  p.adaptation = Adaptation::kShtessel;
  p.mu.setConstant(0.05);
  p.lambda1_min.setConstant(0.01);
  p.eta.setConstant(0.1);
  p.omega1.setConstant(5.0);  // ω1 √(γ1/2) = 5 on every axis
  p.lambda1_init << 0.005, 0.005, 0.01, 0.0125, 0.0, 0.0;
  SlidingLaw law(p);
  const double ts = 1e-3;
  (void)law.axis(0, 0.0, 0.0);  // below the floor, inside the band: η
  (void)law.axis(1, 0.0, 1.0);  // below the floor, outside the band: η too
  (void)law.axis(2, 0.0, 0.0);  // exactly at the floor: η
  (void)law.axis(3, 0.0, 0.0);  // above the floor, inside the band: −ω1√(γ1/2)
  law.advance(ts);
  EXPECT_DOUBLE_EQ(law.lambda1()[0], 0.005 + 0.1 * ts);
  EXPECT_DOUBLE_EQ(law.lambda1()[1], 0.005 + 0.1 * ts);
  EXPECT_DOUBLE_EQ(law.lambda1()[2], 0.01 + 0.1 * ts);
  EXPECT_DOUBLE_EQ(law.lambda1()[3], 0.0125 - 5.0 * ts);
  // Long run inside the band: an independent recurrence of the rule, step by step; λ1 stays
  // within one step of the floor and never goes negative.
  double l1 = law.lambda1()[3];
  for (int k = 0; k < 2000; ++k) {
    (void)law.axis(3, 0.0, 0.001);
    law.advance(ts);
    l1 += ts * (l1 > 0.01 ? -5.0 : 0.1);
    ASSERT_NEAR(law.lambda1()[3], l1, 1e-12) << k;
    ASSERT_GT(law.lambda1()[3], 0.01 - 5.0 * ts - 1e-12);
    ASSERT_LT(law.lambda1()[3], 0.01 + 5.0 * ts + 1e-12);
  }
}

// stsmc: constant λ1, λ2 from its own keys, no adaptation.
TEST(SlidingLaw, StsmcUsesFixedGains) {
  ControllerParams p = zero_surface(ControllerType::kStsmc);
  p.lambda1 << 2, 2, 2, 10, 10, 10;
  p.lambda2 << 1, 1, 1, 20, 20, 20;
  p.lambda1_init.setConstant(99.0);  // astsmc key: unused
  SlidingLaw law(p);
  for (int k = 0; k < 100; ++k) {
    for (int i = 0; i < 6; ++i) (void)law.axis(i, 0.0, 1.0);
    law.advance(1e-3);
  }
  EXPECT_EQ(law.lambda1(), p.lambda1);
  EXPECT_EQ(law.lambda2(), p.lambda2);
  EXPECT_EQ(law.lambda2_now(), p.lambda2);
  EXPECT_NEAR(law.z()[0], -100 * 1e-3 * 1.0, 1e-12);
  EXPECT_NEAR(law.z()[3], -100 * 1e-3 * 20.0, 1e-12);
  EXPECT_TRUE(law.has_gains());
}

// smc: v = −A − k sat(s/Φ) with a boundary layer, −A − k sign(s) without.
TEST(SlidingLaw, SmcBoundaryLayerAndPureSign) {
  ControllerParams p;
  p.type = ControllerType::kSmc;
  p.k.setConstant(2.0);
  p.boundary_layer << 0.5, 0.5, 0.0, 0.5, 0.0, 0.0;
  SlidingLaw law(p);
  const double e = 0.3, de = 0.2;  // I = 0 at the first sample: s = ė
  const double a_pos = surface_accel(e, de, p.alpha1, p.beta1[0], p.beta2[0], p.beta3[0]);
  EXPECT_NEAR(law.axis(0, e, de), -a_pos - 2.0 * 0.2 / 0.5, 1e-14);  // inside: linear
  EXPECT_NEAR(law.axis(1, e, 0.9), -surface_accel(e, 0.9, p.alpha1, 1, 2, 1) - 2.0, 1e-14);
  EXPECT_NEAR(law.axis(1, e, -0.5), -surface_accel(e, -0.5, p.alpha1, 1, 2, 1) + 2.0, 1e-14);
  EXPECT_NEAR(law.axis(2, e, 1e-9), -surface_accel(e, 1e-9, p.alpha1, 1, 2, 1) - 2.0, 1e-14);
  EXPECT_NEAR(law.axis(2, e, -1e-9), -surface_accel(e, -1e-9, p.alpha1, 1, 2, 1) + 2.0, 1e-14);
  EXPECT_NEAR(law.axis(2, e, 0.0), -surface_accel(e, 0.0, p.alpha1, 1, 2, 1), 1e-14);
  EXPECT_NEAR(law.axis(3, 0.0, -0.1),
              -surface_accel(0.0, -0.1, p.alpha1, 10, 20, 100) + 2.0 * 0.1 / 0.5, 1e-12);
  EXPECT_FALSE(law.has_gains());
  EXPECT_TRUE(law.has_surface());
}

// pid: v = −Kp e − Kd ė − Ki ∫e, ∫e by forward Euler (the integral at sample k excludes e_k).
TEST(PidLaw, ProportionalDerivativeIntegral) {
  ControllerParams p;
  p.type = ControllerType::kPid;
  p.kp << 6, 5, 4, 100, 90, 80;
  p.ki << 2, 1, 3, 0, 1, 2;
  p.kd << 4, 3, 2, 20, 10, 5;
  PidLaw law(p);
  const double ts = 0.01;
  Vec6 integral = Vec6::Zero();
  for (int k = 0; k < 50; ++k) {
    for (int i = 0; i < 6; ++i) {
      const double e = std::sin(0.1 * k + i), de = std::cos(0.2 * k - i);
      const double v = law.axis(i, e, de);
      EXPECT_NEAR(v, -p.kp[i] * e - p.kd[i] * de - p.ki[i] * integral[i], 1e-12) << k << i;
      integral[i] += ts * e;
    }
    law.advance(ts);
    EXPECT_LT((law.error_integral() - integral).norm(), 1e-13);
  }
  EXPECT_FALSE(law.has_surface());
  EXPECT_FALSE(law.has_gains());
  law.reset();
  EXPECT_EQ(law.error_integral(), Vec6::Zero());
}

TEST(SlidingLaw, ResetRestoresInitialState) {
  ControllerParams p;
  p.lambda1_init.setConstant(0.5);
  SlidingLaw law(p);
  const double v0 = law.axis(0, 0.3, -0.2);
  for (int k = 0; k < 10; ++k) {
    (void)law.axis(0, 0.3, -0.2);
    law.advance(0.01);
  }
  EXPECT_NE(law.lambda1()[0], 0.5);
  law.reset();
  EXPECT_EQ(law.lambda1()[0], 0.5);
  EXPECT_EQ(law.z(), Vec6::Zero());
  EXPECT_EQ(law.surface_integral(), Vec6::Zero());
  EXPECT_EQ(law.axis(0, 0.3, -0.2), v0);
}

}  // namespace
}  // namespace quadtwist
