#include "quadtwist/metrics/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace quadtwist {
namespace {

constexpr double kTs = 0.1;

Vec6 on_axis(int i, double v) {
  Vec6 e = Vec6::Zero();
  e[i] = v;
  return e;
}

// e_x(k) = k for k = 0..4 at t_k = 0.1 k; steady_after = 0.25 (k = 3, 4).
TEST(Metrics, RmseIaeItaeAndSteadyWindow) {
  MetricsAccumulator acc(kTs, 0.25, 0.5);
  for (int k = 0; k < 5; ++k) {
    Vec6 e = on_axis(0, k);
    e[4] = -2.0 * k;  // an angle axis, negative errors
    acc.add(k * kTs, e, Vec4::Zero(), Vec6::Zero(), Vec6::Zero());
  }
  const RunMetrics m = acc.finish(Vec6::Zero(), Vec6::Zero());
  EXPECT_EQ(m.samples, 5);
  EXPECT_EQ(m.steady_samples, 2);
  EXPECT_NEAR(m.simulated_time, 0.5, 1e-15);
  const AxisMetrics& x = m.axes[0];
  EXPECT_NEAR(x.rmse, std::sqrt((0.0 + 1 + 4 + 9 + 16) / 5.0), 1e-14);
  EXPECT_NEAR(x.iae, (0.0 + 1 + 2 + 3 + 4) * kTs, 1e-14);  // left Riemann Σ|e|Ts
  EXPECT_NEAR(x.itae, (0.0 + 0.1 * 1 + 0.2 * 2 + 0.3 * 3 + 0.4 * 4) * kTs, 1e-14);
  EXPECT_NEAR(x.rmse_steady, std::sqrt((9.0 + 16.0) / 2.0), 1e-14);
  EXPECT_EQ(x.max_abs_steady, 4.0);
  const AxisMetrics& th = m.axes[4];
  EXPECT_NEAR(th.rmse, 2.0 * std::sqrt(6.0), 1e-14);
  EXPECT_NEAR(th.iae, 2.0, 1e-14);
  EXPECT_EQ(th.max_abs_steady, 8.0);
  const AxisMetrics& y = m.axes[1];
  EXPECT_EQ(y.rmse, 0.0);
  EXPECT_EQ(y.iae, 0.0);
  ASSERT_TRUE(y.settling_time.has_value());
  EXPECT_EQ(*y.settling_time, 0.0);
}

// Settling: first t after which the error stays in the band (|e| ≤ band) to the end; a sample
// that leaves the band resets it; never settled → none.
TEST(Metrics, SettlingTimeResetsWhenErrorLeavesBand) {
  const double band = 0.5;
  MetricsAccumulator acc(kTs, 100.0, band);
  const std::vector<double> ex = {1.0, 0.1, 0.1, 0.8, 0.1, 0.5, -0.2};    // settles at k = 4
  const std::vector<double> ey = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.6};     // leaves at the end
  const std::vector<double> ez = {-2.0, -0.4, 0.3, 0.0, -0.5, 0.1, 0.2};  // settles at k = 1
  for (std::size_t k = 0; k < ex.size(); ++k) {
    Vec6 e = Vec6::Zero();
    e[0] = ex[k];
    e[1] = ey[k];
    e[2] = ez[k];
    e[5] = k < 2 ? 1.0 : 0.01;  // angle axis, same band in rad: settles at k = 2
    acc.add(static_cast<double>(k) * kTs, e, Vec4::Zero(), Vec6::Zero(), Vec6::Zero());
  }
  const RunMetrics m = acc.finish(Vec6::Zero(), Vec6::Zero());
  ASSERT_TRUE(m.axes[0].settling_time.has_value());
  EXPECT_NEAR(*m.axes[0].settling_time, 0.4, 1e-15);
  EXPECT_FALSE(m.axes[1].settling_time.has_value());
  ASSERT_TRUE(m.axes[2].settling_time.has_value());
  EXPECT_NEAR(*m.axes[2].settling_time, 0.1, 1e-15);
  ASSERT_TRUE(m.axes[5].settling_time.has_value());
  EXPECT_NEAR(*m.axes[5].settling_time, 0.2, 1e-15);
  // ‖e_p‖ at the last sample is √(0.04 + 0.36 + 0.04) > 0.5: the norm never settles.
  EXPECT_FALSE(m.settling_time.has_value());
}

// The position settling time uses the norm ‖e_p‖, not the axes: each axis in band, norm not.
TEST(Metrics, PositionSettlingUsesNorm) {
  MetricsAccumulator acc(kTs, 100.0, 0.5);
  for (int k = 0; k < 10; ++k) {
    Vec6 e = Vec6::Zero();
    if (k < 6) {
      e.head<3>() = Vec3(0.4, 0.4, 0.0);  // norm 0.566 > 0.5
    } else {
      e.head<3>() = Vec3(0.3, 0.3, 0.3);                 // norm 0.520 > 0.5 until k = 8
      if (k >= 8) e.head<3>() = Vec3(0.28, 0.28, 0.28);  // norm 0.485
    }
    e[3] = 3.0;  // angles do not enter ‖e_p‖
    acc.add(k * kTs, e, Vec4::Zero(), Vec6::Zero(), Vec6::Zero());
  }
  const RunMetrics m = acc.finish(Vec6::Zero(), Vec6::Zero());
  ASSERT_TRUE(m.axes[0].settling_time.has_value());
  EXPECT_EQ(*m.axes[0].settling_time, 0.0);
  ASSERT_TRUE(m.settling_time.has_value());
  EXPECT_NEAR(*m.settling_time, 0.8, 1e-15);
  EXPECT_FALSE(m.axes[3].settling_time.has_value());
}

// Chattering Σ|u_{k+1} − u_k| / (n Ts), energy Σ u² Ts, per input.
TEST(Metrics, ChatteringAndEnergy) {
  MetricsAccumulator acc(kTs, 0.0, 0.05);
  const std::vector<Vec4> u = {Vec4(0.0, 1.0, 5.0, -1.0), Vec4(1.0, -1.0, 5.0, -1.0),
                               Vec4(-1.0, 1.0, 5.0, -1.0), Vec4(2.0, -1.0, 5.0, 3.0)};
  for (std::size_t k = 0; k < u.size(); ++k) {
    acc.add(static_cast<double>(k) * kTs, Vec6::Zero(), u[k], Vec6::Zero(), Vec6::Zero());
  }
  const RunMetrics m = acc.finish(Vec6::Zero(), Vec6::Zero());
  const double tsim = 4 * kTs;
  EXPECT_NEAR(m.chattering[0], (1.0 + 2.0 + 3.0) / tsim, 1e-12);
  EXPECT_NEAR(m.chattering[1], (2.0 + 2.0 + 2.0) / tsim, 1e-12);
  EXPECT_EQ(m.chattering[2], 0.0);  // constant input: no chattering, whatever its size
  EXPECT_NEAR(m.chattering[3], 4.0 / tsim, 1e-12);
  EXPECT_NEAR(m.energy[0], (0.0 + 1.0 + 1.0 + 4.0) * kTs, 1e-14);
  EXPECT_NEAR(m.energy[1], 4.0 * kTs, 1e-14);
  EXPECT_NEAR(m.energy[2], 100.0 * kTs, 1e-12);
  EXPECT_NEAR(m.energy[3], 12.0 * kTs, 1e-14);
}

// Final λ (after the last update) and maximum λ (over the samples and the final value).
TEST(Metrics, FinalAndMaximumGains) {
  MetricsAccumulator acc(kTs, 0.0, 0.05);
  const std::vector<double> l1 = {1.0, 3.0, 2.0};
  for (std::size_t k = 0; k < l1.size(); ++k) {
    Vec6 a = Vec6::Constant(l1[k]);
    a[5] = -1.0 - static_cast<double>(k);  // a decreasing (negative) series
    acc.add(static_cast<double>(k) * kTs, Vec6::Zero(), Vec4::Zero(), a, 2.0 * a);
  }
  Vec6 fin = Vec6::Constant(2.5);
  fin[1] = 7.0;  // larger than every sample: the maximum includes the final value
  fin[5] = -4.0;
  const RunMetrics m = acc.finish(fin, 2.0 * fin);
  EXPECT_EQ(m.lambda1_final, fin);
  EXPECT_EQ(m.lambda2_final, 2.0 * fin);
  EXPECT_EQ(m.lambda1_max[0], 3.0);
  EXPECT_EQ(m.lambda1_max[1], 7.0);
  EXPECT_EQ(m.lambda1_max[5], -1.0);
  EXPECT_EQ(m.lambda2_max[0], 6.0);
  EXPECT_EQ(m.lambda2_max[5], -2.0);
}

TEST(Metrics, SteadyWindowBoundaryIsInclusive) {
  MetricsAccumulator acc(0.5, 1.0, 0.05);
  for (int k = 0; k < 4; ++k) {  // t = 0, 0.5, 1.0, 1.5
    acc.add(0.5 * k, on_axis(2, k + 1.0), Vec4::Zero(), Vec6::Zero(), Vec6::Zero());
  }
  const RunMetrics m = acc.finish(Vec6::Zero(), Vec6::Zero());
  EXPECT_EQ(m.steady_samples, 2);
  EXPECT_NEAR(m.axes[2].rmse_steady, std::sqrt((9.0 + 16.0) / 2.0), 1e-14);
  EXPECT_EQ(m.axes[2].max_abs_steady, 4.0);
}

}  // namespace
}  // namespace quadtwist
