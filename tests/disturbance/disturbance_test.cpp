#include "quadtwist/disturbance/disturbance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace quadtwist {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

DisturbanceTerm sine(const Vec6& a, const Vec6& w, const Vec6& p, const Vec6& b) {
  DisturbanceTerm t;
  t.type = DisturbanceType::kSine;
  t.amplitude = a;
  t.omega = w;
  t.phase = p;
  t.offset = b;
  return t;
}

TEST(Disturbance, EmptyModelIsZero) {
  const DisturbanceModel m;
  EXPECT_EQ(m.at(0.0), Vec6::Zero());
  EXPECT_EQ(m.at(12.3), Vec6::Zero());
  EXPECT_EQ(m.derivative_bound(), Vec6::Zero());
}

// d = a sin(w t + p) + b per axis.
TEST(Disturbance, SineTerm) {
  const Vec6 a = (Vec6() << 0.5, -1.0, 2.0, 0.0, 0.3, 1.5).finished();
  const Vec6 w = (Vec6() << 0.5, 2.0, 1.0, 3.0, 10.0, 0.0).finished();
  const Vec6 p = (Vec6() << 0.0, 0.4, -1.0, 0.0, 0.2, 0.7).finished();
  const Vec6 b = (Vec6() << 0.0, 0.1, 0.0, -0.25, 1.0, 0.0).finished();
  const DisturbanceModel m({sine(a, w, p, b)});
  for (double t : {0.0, 0.37, 1.0, 5.5, 19.99}) {
    Vec6 d;
    m(t, d);
    for (int i = 0; i < 6; ++i) {
      EXPECT_NEAR(d[i], a[i] * std::sin(w[i] * t + p[i]) + b[i], 1e-15) << t << " " << i;
    }
    EXPECT_EQ(m.at(t), d);
  }
  // The paper's disturbance at t = π: 0.5 sin(π/2) on x, y, z and 0.5 sin(π) on angles.
  const DisturbanceModel paper(
      {sine(Vec6::Constant(0.5), (Vec6() << 0.5, 0.5, 0.5, 1, 1, 1).finished(), Vec6::Zero(),
            Vec6::Zero())});
  const Vec6 d = paper.at(std::numbers::pi);
  EXPECT_NEAR(d[0], 0.5, 1e-15);
  EXPECT_NEAR(d[3], 0.0, 1e-15);
}

// Step: offset for t_on ≤ t < t_off; t_off absent = never off.
TEST(Disturbance, StepTermWindow) {
  DisturbanceTerm s;
  s.type = DisturbanceType::kStep;
  s.offset << 1.0, -2.0, 3.0, 0.5, 0.0, -0.5;
  s.t_on << 1.0, 0.0, 2.0, 1.0, 0.0, 3.0;
  s.t_off << 2.0, kInf, 2.5, 1.0, kInf, kInf;  // axis φ: empty window
  const DisturbanceModel m({s});
  const auto d = [&](double t) { return m.at(t); };
  EXPECT_EQ(d(0.999)[0], 0.0);
  EXPECT_EQ(d(1.0)[0], 1.0);  // t_on included
  EXPECT_EQ(d(1.999)[0], 1.0);
  EXPECT_EQ(d(2.0)[0], 0.0);  // t_off excluded
  EXPECT_EQ(d(0.0)[1], -2.0);
  EXPECT_EQ(d(1e9)[1], -2.0);  // never off
  EXPECT_EQ(d(1.99)[2], 0.0);
  EXPECT_EQ(d(2.25)[2], 3.0);
  EXPECT_EQ(d(2.5)[2], 0.0);
  EXPECT_EQ(d(1.0)[3], 0.0);  // t_on = t_off: never on
  EXPECT_EQ(d(2.999)[5], 0.0);
  EXPECT_EQ(d(3.0)[5], -0.5);
  // A default-constructed step is on from t = 0 forever.
  DisturbanceTerm always;
  always.type = DisturbanceType::kStep;
  always.offset.setConstant(0.7);
  EXPECT_EQ(DisturbanceModel({always}).at(123.0), Vec6::Constant(0.7));
}

TEST(Disturbance, TermsAdd) {
  const DisturbanceTerm s1 =
      sine(Vec6::Constant(0.5), Vec6::Constant(1.0), Vec6::Zero(), Vec6::Constant(0.1));
  const DisturbanceTerm s2 =
      sine(Vec6::Constant(-0.2), Vec6::Constant(3.0), Vec6::Constant(0.5), Vec6::Zero());
  DisturbanceTerm st;
  st.type = DisturbanceType::kStep;
  st.offset.setConstant(2.0);
  st.t_on.setConstant(1.0);
  const DisturbanceModel sum({s1, s2, st, st});
  const DisturbanceModel m1({s1}), m2({s2}), m3({st});
  for (double t : {0.0, 0.5, 1.0, 2.0, 7.7}) {
    const Vec6 expected = m1.at(t) + m2.at(t) + 2.0 * m3.at(t);
    EXPECT_LT((sum.at(t) - expected).norm(), 1e-14) << t;
    EXPECT_NEAR(sum.at(t)[0],
                0.5 * std::sin(t) + 0.1 - 0.2 * std::sin(3 * t + 0.5) + (t >= 1.0 ? 4.0 : 0.0),
                1e-14);
  }
  EXPECT_EQ(sum.terms().size(), 4u);
}

// |ḋ| bound: Σ |a·w| over sines; +∞ where a step acts.
TEST(Disturbance, DerivativeBound) {
  const DisturbanceTerm s1 = sine((Vec6() << 0.5, -1.0, 2.0, 0.0, 0.3, 1.0).finished(),
                                  (Vec6() << 0.5, 2.0, -1.0, 3.0, 10.0, 2.0).finished(),
                                  Vec6::Zero(), Vec6::Constant(5.0));
  const DisturbanceTerm s2 =
      sine(Vec6::Constant(0.1), Vec6::Constant(4.0), Vec6::Zero(), Vec6::Zero());
  DisturbanceTerm st;
  st.type = DisturbanceType::kStep;
  st.offset << 0.0, 0.0, 0.0, 0.0, 0.0, 1.0;
  const Vec6 b = DisturbanceModel({s1, s2, st}).derivative_bound();
  EXPECT_DOUBLE_EQ(b[0], 0.25 + 0.4);
  EXPECT_DOUBLE_EQ(b[1], 2.0 + 0.4);
  EXPECT_DOUBLE_EQ(b[2], 2.0 + 0.4);
  EXPECT_DOUBLE_EQ(b[3], 0.0 + 0.4);
  EXPECT_DOUBLE_EQ(b[4], 3.0 + 0.4);
  EXPECT_EQ(b[5], kInf);
  // Order does not matter: a sine after the step keeps +∞.
  const Vec6 b2 = DisturbanceModel({st, s1}).derivative_bound();
  EXPECT_EQ(b2[5], kInf);
  EXPECT_DOUBLE_EQ(b2[0], 0.25);
  // Bound check against the actual derivative (central differences) of the sines.
  const DisturbanceModel m({s1, s2});
  const Vec6 bm = m.derivative_bound();
  for (double t = 0.0; t < 10.0; t += 0.01) {
    const Vec6 dd = (m.at(t + 1e-6) - m.at(t - 1e-6)) / 2e-6;
    for (int i = 0; i < 6; ++i) EXPECT_LE(std::abs(dd[i]), bm[i] + 1e-6);
  }
}

}  // namespace
}  // namespace quadtwist
