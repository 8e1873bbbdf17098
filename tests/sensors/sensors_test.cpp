// Sensors (docs/realistic-world.md#sensors): sample-and-hold and delay by the index formula
// j = n_s·⌊max(k − n_d, 0)/n_s⌋, the channel → state mapping, white-noise and turn-on-bias
// statistics, and the bias being drawn once per run.
#include "quadtwist/sensors/sensors.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "quadtwist/random/streams.hpp"

namespace quadtwist {
namespace {

SensorChannel channel(double std, double bias, double rate, double delay) {
  SensorChannel c;
  c.std = std;
  c.bias = bias;
  c.rate = rate;
  c.delay = delay;
  return c;
}

std::int64_t index_formula(std::int64_t k, std::int64_t ns, std::int64_t nd) {
  const std::int64_t kd = std::max<std::int64_t>(k - nd, 0);
  return ns * (kd / ns);  // ⌊·⌋ of a non-negative quotient
}

TEST(SensorIndex, MeasuredSampleFormula) {
  for (std::int64_t ns : {1, 2, 5, 10}) {
    for (std::int64_t nd : {0, 1, 3, 7, 50}) {
      for (std::int64_t k = 0; k < 300; ++k) {
        ASSERT_EQ(measured_sample(k, ns, nd), index_formula(k, ns, nd))
            << "k " << k << " ns " << ns << " nd " << nd;
      }
    }
  }
  // Spot values: n_s = 5, n_d = 5 (200 Hz, 5 ms at Ts = 1 ms).
  EXPECT_EQ(measured_sample(0, 5, 5), 0);
  EXPECT_EQ(measured_sample(9, 5, 5), 0);
  EXPECT_EQ(measured_sample(10, 5, 5), 5);
  EXPECT_EQ(measured_sample(14, 5, 5), 5);
  EXPECT_EQ(measured_sample(15, 5, 5), 10);
}

TEST(SensorIndex, HoldAndDelaySamples) {
  const double ts = 0.001;
  EXPECT_EQ(hold_samples(channel(0, 0, 200, 0), ts), 5);
  EXPECT_EQ(hold_samples(channel(0, 0, 1000, 0), ts), 1);
  EXPECT_EQ(hold_samples(channel(0, 0, 100, 0), ts), 10);
  EXPECT_EQ(delay_samples(channel(0, 0, 200, 0.005), ts), 5);
  EXPECT_EQ(delay_samples(channel(0, 0, 200, 0.0), ts), 0);
  EXPECT_EQ(delay_samples(channel(0, 0, 200, 0.007), ts), 7);
  // 1/(rate·Ts) and delay/Ts that are integers only up to rounding.
  EXPECT_EQ(hold_samples(channel(0, 0, 300, 0), 1.0 / 900.0), 3);
  EXPECT_EQ(delay_samples(channel(0, 0, 200, 0.003), 0.0001), 30);
}

// State x_k = k + 1000·i on axis i, std = bias = 0: Y_k[i] = j + 1000·i, j from the formula.
// Each channel has its own rate and delay, so the mapping channel → axes is checked too.
TEST(Sensors, HoldAndDelayFollowTheIndexFormulaPerChannel) {
  const double ts = 0.001;
  SensorParams p;
  p.model = SensorModel::kNoisy;
  p.position = channel(0, 0, 200, 0.005);   // n_s 5, n_d 5
  p.attitude = channel(0, 0, 1000, 0.007);  // n_s 1, n_d 7
  p.velocity = channel(0, 0, 250, 0.003);   // n_s 4, n_d 3
  p.rates = channel(0, 0, 20, 0.05);        // n_s 50, n_d 50 (deep history)
  struct Expect {
    int first;
    std::int64_t ns, nd;
  };
  const Expect ch[] = {{0, 5, 5}, {3, 1, 7}, {6, 4, 3}, {9, 50, 50}};
  Sensors s(p, ts, 1);
  Vec12 y;
  for (std::int64_t k = 0; k < 1000; ++k) {
    Vec12 x;
    for (int i = 0; i < 12; ++i) x[i] = static_cast<double>(k) + 1000.0 * i;
    s.measure(k, x, y);
    for (const Expect& e : ch) {
      const std::int64_t j = index_formula(k, e.ns, e.nd);
      for (int a = 0; a < 3; ++a) {
        const int i = e.first + a;
        ASSERT_EQ(y[i], static_cast<double>(j) + 1000.0 * i) << "k " << k << " axis " << i;
      }
    }
  }
}

TEST(Sensors, DefaultChannelsMatchTheSpec) {
  const SensorParams p;
  EXPECT_EQ(p.model, SensorModel::kIdeal);
  EXPECT_EQ(p.position.std, 0.001);
  EXPECT_EQ(p.position.rate, 200.0);
  EXPECT_EQ(p.position.delay, 0.005);
  EXPECT_EQ(p.velocity.std, 0.01);
  EXPECT_EQ(p.attitude.std, 0.0035);
  EXPECT_EQ(p.rates.std, 0.0022);
  EXPECT_EQ(p.rates.bias, 0.001);
  EXPECT_EQ(p.rates.rate, 1000.0);
  EXPECT_EQ(p.rates.delay, 0.0);
  for (const SensorChannel* c : {&p.position, &p.velocity, &p.attitude}) EXPECT_EQ(c->bias, 0.0);
}

// With the documented defaults (docs/realistic-world.md#sensors) (position/velocity/attitude 200
// Hz, 5 ms; rates 1 kHz, no delay), a ramp state shows each channel's hold and delay.
TEST(Sensors, DefaultRatesAndDelaysOnARamp) {
  SensorParams p;
  p.model = SensorModel::kNoisy;
  for (SensorChannel* c : {&p.position, &p.velocity, &p.attitude, &p.rates}) {
    c->std = 0;
    c->bias = 0;
  }
  Sensors s(p, 0.001, 3);
  Vec12 y;
  for (std::int64_t k = 0; k < 100; ++k) {
    const Vec12 x = Vec12::Constant(static_cast<double>(k));
    s.measure(k, x, y);
    const double slow = static_cast<double>(index_formula(k, 5, 5));
    for (int i = 0; i < 9; ++i) ASSERT_EQ(y[i], slow) << k << " " << i;
    for (int i = 9; i < 12; ++i) ASSERT_EQ(y[i], static_cast<double>(k)) << k << " " << i;
  }
}

// The noise of a measurement taken at sample j is σ·(n0, n1, n2) of the channel's noise
// stream at counter j (streams 4–7); held with the measurement.
TEST(Sensors, NoiseIsTheChannelStreamAtTheMeasurementSample) {
  const double ts = 0.001;
  const std::uint64_t seed = 99;
  SensorParams p;
  p.model = SensorModel::kNoisy;
  p.position = channel(0.1, 0, 200, 0.002);  // n_s 5, n_d 2
  p.velocity = channel(0.2, 0, 1000, 0);
  p.attitude = channel(0.3, 0, 500, 0.001);  // n_s 2, n_d 1
  p.rates = channel(0.4, 0, 1000, 0.003);
  struct Ch {
    int first;
    random::Stream stream;
    double std;
    std::int64_t ns, nd;
  };
  const Ch chans[] = {{0, random::Stream::kNoisePosition, 0.1, 5, 2},
                      {6, random::Stream::kNoiseVelocity, 0.2, 1, 0},
                      {3, random::Stream::kNoiseAttitude, 0.3, 2, 1},
                      {9, random::Stream::kNoiseRates, 0.4, 1, 3}};
  Sensors s(p, ts, seed);
  Vec12 y;
  for (std::int64_t k = 0; k < 200; ++k) {
    const Vec12 x = Vec12::Constant(0.5 * static_cast<double>(k));
    s.measure(k, x, y);
    for (const Ch& c : chans) {
      const std::int64_t j = index_formula(k, c.ns, c.nd);
      const auto n = random::normals4(seed, static_cast<std::uint64_t>(j), c.stream);
      for (int a = 0; a < 3; ++a) {
        ASSERT_NEAR(y[c.first + a],
                    0.5 * static_cast<double>(j) + c.std * n[static_cast<std::size_t>(a)], 1e-14)
            << "k " << k << " axis " << c.first + a;
      }
    }
  }
}

// Noise statistics: 10^5 samples per axis at 1 kHz, no delay, bias 0: mean 0 and standard
// deviation σ within 5 standard errors; the 12 axes are uncorrelated.
TEST(Sensors, NoiseStandardDeviationAndIndependence) {
  SensorParams p;
  p.model = SensorModel::kNoisy;
  const double stds[4] = {0.001, 0.0035, 0.01, 0.0022};  // position, attitude, velocity, rates
  p.position = channel(stds[0], 0, 1000, 0);
  p.attitude = channel(stds[1], 0, 1000, 0);
  p.velocity = channel(stds[2], 0, 1000, 0);
  p.rates = channel(stds[3], 0, 1000, 0);
  const int n = 100000;
  Sensors s(p, 0.001, 2026);
  Vec12 y, sum = Vec12::Zero(), sq = Vec12::Zero();
  Eigen::Matrix<double, 12, 12> cross = Eigen::Matrix<double, 12, 12>::Zero();
  for (std::int64_t k = 0; k < n; ++k) {
    const Vec12 x = Vec12::Constant(1.0);
    s.measure(k, x, y);
    Vec12 e = y - x;
    for (int i = 0; i < 12; ++i) e[i] /= stds[i / 3];  // unit variance
    sum += e;
    sq += e.cwiseProduct(e);
    cross += e * e.transpose();
  }
  for (int i = 0; i < 12; ++i) {
    EXPECT_NEAR(sum[i] / n, 0.0, 5.0 / std::sqrt(n)) << "axis " << i;
    EXPECT_NEAR(sq[i] / n, 1.0, 5.0 * std::sqrt(2.0 / n)) << "axis " << i;
    for (int j = i + 1; j < 12; ++j) {
      EXPECT_NEAR(cross(i, j) / n, 0.0, 5.0 / std::sqrt(n)) << "axes " << i << ", " << j;
    }
  }
}

// Bias: b ~ N(0, bias²) once per run. Over 4000 seeds, its standard deviation is `bias`
// (5 standard errors); within one run it is constant.
TEST(Sensors, BiasStatisticsOverSeeds) {
  SensorParams p;
  p.model = SensorModel::kNoisy;
  const double bias[4] = {0.02, 0.05, 0.1, 0.001};  // position, attitude, velocity, rates
  p.position = channel(0, bias[0], 200, 0.005);
  p.attitude = channel(0, bias[1], 200, 0.005);
  p.velocity = channel(0, bias[2], 200, 0.005);
  p.rates = channel(0, bias[3], 1000, 0);
  const int seeds = 4000;
  Vec12 sum = Vec12::Zero(), sq = Vec12::Zero();
  for (int s = 0; s < seeds; ++s) {
    Sensors sens(p, 0.001, static_cast<std::uint64_t>(s) * 7919 + 1);
    Vec12 y;
    const Vec12 x = Vec12::Zero();
    sens.measure(0, x, y);
    for (int i = 0; i < 12; ++i) {
      const double b = y[i] / bias[i / 3];
      sum[i] += b;
      sq[i] += b * b;
    }
  }
  for (int i = 0; i < 12; ++i) {
    EXPECT_NEAR(sum[i] / seeds, 0.0, 5.0 / std::sqrt(seeds)) << "axis " << i;
    EXPECT_NEAR(sq[i] / seeds, 1.0, 5.0 * std::sqrt(2.0 / seeds)) << "axis " << i;
  }
}

TEST(Sensors, BiasIsTheBiasStreamAtCounterZeroAndConstantOverTheRun) {
  const std::uint64_t seed = 31337;
  SensorParams p;
  p.model = SensorModel::kNoisy;
  p.position = channel(0, 0.02, 200, 0.005);
  p.attitude = channel(0, 0.05, 200, 0.005);
  p.velocity = channel(0, 0.1, 250, 0.004);
  p.rates = channel(0, 0.001, 1000, 0);
  Sensors s(p, 0.001, seed);
  struct Ch {
    int first;
    random::Stream stream;
    double bias;
  };
  const Ch chans[] = {{0, random::Stream::kBiasPosition, 0.02},
                      {3, random::Stream::kBiasAttitude, 0.05},
                      {6, random::Stream::kBiasVelocity, 0.1},
                      {9, random::Stream::kBiasRates, 0.001}};
  Vec12 y;
  for (std::int64_t k = 0; k < 5000; ++k) {
    const Vec12 x = Vec12::Constant(-3.0);  // constant state: Y − x is the bias alone
    s.measure(k, x, y);
    for (const Ch& c : chans) {
      const auto n = random::normals4(seed, 0, c.stream);
      for (int a = 0; a < 3; ++a) {
        ASSERT_EQ(y[c.first + a] - x[c.first + a],
                  (-3.0 + c.bias * n[static_cast<std::size_t>(a)]) - (-3.0))
            << "k " << k << " axis " << c.first + a;
      }
    }
  }
}

TEST(Sensors, NoisyMeanConvergesToTheBias) {
  // Noise on top of a bias: the run average of Y − X converges to b, not to 0.
  SensorParams p;
  p.model = SensorModel::kNoisy;
  p.rates = channel(0.01, 0.05, 1000, 0);
  const std::uint64_t seed = 8;
  Sensors s(p, 0.001, seed);
  const auto nb = random::normals4(seed, 0, random::Stream::kBiasRates);
  Vec12 y;
  Vec3 sum = Vec3::Zero();
  const int n = 40000;
  for (std::int64_t k = 0; k < n; ++k) {
    const Vec12 x = Vec12::Zero();
    s.measure(k, x, y);
    sum += y.tail<3>();
  }
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(sum[a] / n, 0.05 * nb[static_cast<std::size_t>(a)], 5.0 * 0.01 / std::sqrt(n));
  }
}

TEST(Sensors, TurningTheBiasOnDoesNotChangeTheNoiseNumbers) {
  // Separate streams (docs/realistic-world.md#random-numbers): with a bias, Y − X − b is the same
  // noise as without it.
  SensorParams a;
  a.model = SensorModel::kNoisy;
  a.rates.bias = 0.0;  // the default rates channel has a bias
  SensorParams b = a;
  for (SensorChannel* c : {&b.position, &b.velocity, &b.attitude, &b.rates}) c->bias = 0.05;
  const std::uint64_t seed = 77;
  Sensors sa(a, 0.001, seed), sb(b, 0.001, seed);
  Vec12 ya, yb, bias;
  const Vec12 zero = Vec12::Zero();
  SensorParams only_bias = b;
  for (SensorChannel* c :
       {&only_bias.position, &only_bias.velocity, &only_bias.attitude, &only_bias.rates}) {
    c->std = 0;
  }
  Sensors s0(only_bias, 0.001, seed);
  s0.measure(0, zero, bias);
  for (std::int64_t k = 0; k < 500; ++k) {
    const Vec12 x = Vec12::Constant(0.1 * static_cast<double>(k));
    sa.measure(k, x, ya);
    sb.measure(k, x, yb);
    for (int i = 0; i < 12; ++i) {
      ASSERT_NEAR(yb[i] - bias[i], ya[i], 1e-12) << "k " << k << " axis " << i;
    }
  }
}

TEST(Sensors, SameSeedSameNumbersDifferentSeedDifferentNumbers) {
  SensorParams p;
  p.model = SensorModel::kNoisy;
  Sensors a(p, 0.001, 5), b(p, 0.001, 5), c(p, 0.001, 6);
  Vec12 ya, yb, yc;
  bool differ = false;
  for (std::int64_t k = 0; k < 100; ++k) {
    const Vec12 x = Vec12::Constant(std::sin(0.01 * static_cast<double>(k)));
    a.measure(k, x, ya);
    b.measure(k, x, yb);
    c.measure(k, x, yc);
    ASSERT_EQ(ya, yb);
    differ = differ || ya != yc;
  }
  EXPECT_TRUE(differ);
}

}  // namespace
}  // namespace quadtwist
