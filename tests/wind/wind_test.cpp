// Wind (docs/realistic-world.md#wind): the 1-cosine gust, the MIL-F-8785C Dryden scales, the exact
// discretization (Q_d), the statistics of the turbulence (variance, PSD, autocorrelation)
// against the spec's oracles, the heading rotation, the wind field's sum, and the drag on
// the air-relative velocity (m v̇ = −k_f (v − w) + u + m d).
#include "quadtwist/wind/wind.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdint>
#include <numbers>
#include <vector>

#include "quadtwist/model/quadrotor.hpp"
#include "quadtwist/random/streams.hpp"

namespace quadtwist {
namespace {

constexpr double kPi = std::numbers::pi;

// ---------------------------------------------------------------------------------------
// Gust shape
// ---------------------------------------------------------------------------------------

double gust_formula(double tau, double rise, double hold, double fall) {
  if (tau < 0) return 0.0;
  if (tau < rise) return (1 - std::cos(kPi * tau / rise)) / 2;
  if (tau < rise + hold) return 1.0;
  if (tau < rise + hold + fall) return (1 + std::cos(kPi * (tau - rise - hold) / fall)) / 2;
  return 0.0;
}

TEST(Gust, ShapeAtChosenTimes) {
  const double rise = 2, hold = 1, fall = 4;
  EXPECT_EQ(gust_shape(-5.0, rise, hold, fall), 0.0);    // before
  EXPECT_EQ(gust_shape(-1e-12, rise, hold, fall), 0.0);  // just before
  EXPECT_EQ(gust_shape(0.0, rise, hold, fall), 0.0);     // start of the rise
  EXPECT_NEAR(gust_shape(0.5, rise, hold, fall), (1 - std::cos(kPi / 4)) / 2, 1e-15);
  EXPECT_NEAR(gust_shape(1.0, rise, hold, fall), 0.5, 1e-15);  // half way up
  EXPECT_NEAR(gust_shape(1.5, rise, hold, fall), (1 - std::cos(3 * kPi / 4)) / 2, 1e-15);
  EXPECT_EQ(gust_shape(2.0, rise, hold, fall), 1.0);  // hold
  EXPECT_EQ(gust_shape(2.5, rise, hold, fall), 1.0);
  EXPECT_EQ(gust_shape(3.0, rise, hold, fall), 1.0);           // start of the fall
  EXPECT_NEAR(gust_shape(5.0, rise, hold, fall), 0.5, 1e-15);  // half way down
  EXPECT_NEAR(gust_shape(6.0, rise, hold, fall), (1 + std::cos(3 * kPi / 4)) / 2, 1e-15);
  EXPECT_EQ(gust_shape(7.0, rise, hold, fall), 0.0);    // end
  EXPECT_EQ(gust_shape(100.0, rise, hold, fall), 0.0);  // after
  for (double tau = -1.0; tau < 9.0; tau += 0.01) {
    EXPECT_NEAR(gust_shape(tau, rise, hold, fall), gust_formula(tau, rise, hold, fall), 1e-15)
        << tau;
  }
}

TEST(Gust, ContinuousAndBoundedWithAndWithoutHold) {
  for (double hold : {0.0, 0.7}) {
    const double rise = 0.3, fall = 1.1;
    const double edges[] = {0.0, rise, rise + hold, rise + hold + fall};
    for (double e : edges) {
      const double below = gust_shape(e - 1e-9, rise, hold, fall);
      const double above = gust_shape(e + 1e-9, rise, hold, fall);
      EXPECT_NEAR(below, above, 1e-8) << "hold " << hold << " edge " << e;
    }
    double prev = 0.0;
    for (double tau = 0.0; tau <= rise + hold + fall + 0.5; tau += 1e-3) {
      const double g = gust_shape(tau, rise, hold, fall);
      EXPECT_GE(g, 0.0);
      EXPECT_LE(g, 1.0);
      EXPECT_LE(std::abs(g - prev), kPi / 2 * 1e-3 / std::min(rise, fall) + 1e-12) << tau;
      prev = g;
    }
  }
}

// ---------------------------------------------------------------------------------------
// Dryden scales (MIL-F-8785C low altitude)
// ---------------------------------------------------------------------------------------

TEST(DrydenScales, AltitudeBelowTenFeetIsClampedModerateTurbulence) {
  // h = 3 m = 9.84 ft → 10 ft; q = 0.177 + 0.000823·10 = 0.18523.
  // L_w = 10 ft = 3.048 m; L_u = L_v = 10/q^1.2 ft = 23.0548006 m;
  // σ_w = 0.1·15.43 = 1.543; σ_u = σ_v = 1.543/q^0.4 = 3.0288753 m/s.
  TurbulenceParams p;
  p.model = TurbulenceModel::kDryden;
  p.w20 = 15.43;
  p.altitude = 3.0;
  const DrydenScales s = dryden_scales(p, Vec3::Zero());
  EXPECT_NEAR(s.length_w, 3.048, 1e-12);
  EXPECT_NEAR(s.length_u, 23.05480061160221, 1e-9);
  EXPECT_NEAR(s.length_v, 23.05480061160221, 1e-9);
  EXPECT_NEAR(s.sigma_w, 1.543, 1e-12);
  EXPECT_NEAR(s.sigma_u, 3.028875312190987, 1e-9);
  EXPECT_NEAR(s.sigma_v, 3.028875312190987, 1e-9);
  // No mean wind, no airspeed: V = 1 m/s, so τ = L in seconds; heading 0.
  EXPECT_EQ(s.airspeed, 1.0);
  EXPECT_NEAR(s.tau_u, 23.05480061160221, 1e-9);
  EXPECT_NEAR(s.tau_w, 3.048, 1e-12);
  EXPECT_EQ(s.heading, 0.0);
  // 0 m and 3.048 m give the same clamped scales.
  p.altitude = 0.0;
  const DrydenScales s0 = dryden_scales(p, Vec3::Zero());
  EXPECT_NEAR(s0.length_u, s.length_u, 1e-12);
  EXPECT_NEAR(s0.sigma_u, s.sigma_u, 1e-12);
}

TEST(DrydenScales, AboveTenFeetAirspeedAndHeadingFromTheMeanWind) {
  // h = 50 m = 164.042 ft; q = 0.177 + 0.000823 h = 0.3120066; L_u = 202.289589 m;
  // σ_w = 0.772, σ_u = 0.772/q^0.4 = 1.2301323.
  TurbulenceParams p;
  p.model = TurbulenceModel::kDryden;
  p.w20 = 7.72;
  p.altitude = 50.0;
  const Vec3 mean(3.0, 4.0, 1.0);  // ‖mean‖ = √26
  const DrydenScales s = dryden_scales(p, mean);
  EXPECT_NEAR(s.length_w, 50.0, 1e-12);
  EXPECT_NEAR(s.length_u, 202.28958863483254, 1e-8);
  EXPECT_NEAR(s.sigma_w, 0.772, 1e-14);
  EXPECT_NEAR(s.sigma_u, 1.2301322638519534, 1e-9);
  EXPECT_NEAR(s.airspeed, std::sqrt(26.0), 1e-14);
  EXPECT_NEAR(s.tau_u, s.length_u / std::sqrt(26.0), 1e-10);
  EXPECT_NEAR(s.tau_w, 50.0 / std::sqrt(26.0), 1e-12);
  EXPECT_NEAR(s.heading, std::atan2(4.0, 3.0), 1e-15);
  // A slow mean wind: V = max(‖mean‖, 1) = 1.
  EXPECT_EQ(dryden_scales(p, Vec3(0.3, 0.0, 0.0)).airspeed, 1.0);
  // Explicit airspeed and heading win.
  p.airspeed = 12.5;
  p.heading = -0.4;
  const DrydenScales e = dryden_scales(p, mean);
  EXPECT_EQ(e.airspeed, 12.5);
  EXPECT_EQ(e.heading, -0.4);
  EXPECT_NEAR(e.tau_v, e.length_v / 12.5, 1e-12);
  // A purely vertical mean wind has no heading.
  p.heading.reset();
  EXPECT_EQ(dryden_scales(p, Vec3(0, 0, 5)).heading, 0.0);
}

// ---------------------------------------------------------------------------------------
// Q_d = P∞ − Φ P∞ Φᵀ
// ---------------------------------------------------------------------------------------

struct Qd {
  long double q11, q12, q22;
};

// The direct formula in long double (cancels badly for small βTs, fine for large).
Qd qd_direct(long double beta, long double ts) {
  const long double e = std::exp(-beta * ts);
  const long double f11 = e * (1 + beta * ts), f12 = e * ts, f21 = -e * beta * beta * ts,
                    f22 = e * (1 - beta * ts);
  const long double p1 = 1 / (4 * beta * beta * beta), p2 = 1 / (4 * beta);
  return {p1 - (f11 * f11 * p1 + f12 * f12 * p2), -(f11 * f21 * p1 + f12 * f22 * p2),
          p2 - (f21 * f21 * p1 + f22 * f22 * p2)};
}

// Q_d = ∫_0^Ts e^(As) B Bᵀ e^(Aᵀs) ds with e^(As) B = e^(−βs) (s, 1 − βs): composite
// Simpson in long double, no cancellation for any βTs.
Qd qd_quadrature(long double beta, long double ts) {
  const int n = 20000;
  const long double h = ts / n;
  long double a = 0, b = 0, c = 0;
  for (int i = 0; i <= n; ++i) {
    const long double s = h * i;
    const long double w = (i == 0 || i == n) ? 1 : (i % 2 == 1 ? 4 : 2);
    const long double e2 = std::exp(-2 * beta * s);
    a += w * s * s * e2;
    b += w * s * (1 - beta * s) * e2;
    c += w * (1 - beta * s) * (1 - beta * s) * e2;
  }
  return {a * h / 3, b * h / 3, c * h / 3};
}

TEST(DrydenQd, MatchesTheDirectFormulaForLargeBetaTs) {
  for (double y : {0.3, 0.5, 1.0, 2.0, 5.0, 20.0}) {
    for (double beta : {0.1, 1.0, 3.28}) {
      const double ts = y / beta;
      const Vec3 q = dryden_qd(beta, ts);
      const Qd d = qd_direct(beta, ts);
      EXPECT_NEAR(q[0], static_cast<double>(d.q11), 1e-14 * static_cast<double>(d.q11))
          << "y " << y << " beta " << beta;
      EXPECT_NEAR(q[1], static_cast<double>(d.q12),
                  1e-13 * std::abs(static_cast<double>(d.q12)) + 1e-300)
          << "y " << y << " beta " << beta;
      EXPECT_NEAR(q[2], static_cast<double>(d.q22), 1e-14 * static_cast<double>(d.q22))
          << "y " << y << " beta " << beta;
    }
  }
  // βTs → ∞: Q_d → P∞ = diag(1/(4β³), 1/(4β)).
  const Vec3 q = dryden_qd(2.0, 50.0);
  EXPECT_NEAR(q[0], 1.0 / 32.0, 1e-16);
  EXPECT_NEAR(q[1], 0.0, 1e-40);
  EXPECT_NEAR(q[2], 1.0 / 8.0, 1e-16);
}

TEST(DrydenQd, MatchesTheIntegralForEveryBetaTsAcrossTheSeriesSwitch) {
  // y = βTs from tiny to large, including both sides of the switch at y = 0.25.
  for (double y : {1e-6, 1e-4, 3.28e-3, 0.01, 0.1, 0.2, 0.2499, 0.25, 0.2501, 0.3, 1.0, 4.0}) {
    const double beta = 3.2808;
    const double ts = y / beta;
    const Vec3 q = dryden_qd(beta, ts);
    const Qd r = qd_quadrature(beta, ts);
    EXPECT_NEAR(q[0], static_cast<double>(r.q11), 1e-12 * static_cast<double>(r.q11)) << y;
    EXPECT_NEAR(q[1], static_cast<double>(r.q12), 1e-12 * std::abs(static_cast<double>(r.q12)))
        << y;
    EXPECT_NEAR(q[2], static_cast<double>(r.q22), 1e-12 * static_cast<double>(r.q22)) << y;
    // Positive definite (its Cholesky factor exists).
    EXPECT_GT(q[0] * q[2] - q[1] * q[1], 0.0) << y;
  }
}

TEST(DrydenQd, SmallBetaTsSeriesLimit) {
  // Q11 = Ts³/3 (1 − 3y/2 + …), Q12 = Ts²/2 e^(−2y), Q22 = Ts (1 − 2y + 7y²/3 …).
  const double beta = 1.0 / 0.3048;
  for (double ts : {1e-3, 1e-4, 1e-5}) {
    const double y = beta * ts;
    const Vec3 q = dryden_qd(beta, ts);
    EXPECT_NEAR(q[0] / (ts * ts * ts / 3.0), 1.0 - 1.5 * y + 1.2 * y * y, 2 * y * y * y) << ts;
    EXPECT_NEAR(q[1] / (ts * ts / 2.0), std::exp(-2.0 * y), 1e-14) << ts;
    EXPECT_NEAR(q[2] / ts, 1.0 - 2.0 * y + 7.0 / 3.0 * y * y, 3 * y * y * y) << ts;
    // Leading order only: within O(y) of Ts³/3 and Ts.
    EXPECT_NEAR(q[0] / (ts * ts * ts / 3.0), 1.0, 2 * y);
    EXPECT_NEAR(q[2] / ts, 1.0, 3 * y);
  }
}

// ---------------------------------------------------------------------------------------
// Turbulence records and their statistics
// ---------------------------------------------------------------------------------------

TurbulenceParams moderate(double airspeed, double heading = 0.0) {
  TurbulenceParams p;
  p.model = TurbulenceModel::kDryden;
  p.w20 = 15.43;
  p.altitude = 3.0;
  p.airspeed = airspeed;
  p.heading = heading;
  return p;
}

// One record per seed: x, y, z columns (heading 0: u, v, w).
struct Record {
  double ts = 0;
  DrydenScales sc;
  std::vector<std::vector<Vec3>> runs;
};

Record make_record(const TurbulenceParams& p, double ts, std::int64_t n, int seeds,
                   std::uint64_t first_seed = 1) {
  Record r;
  r.ts = ts;
  for (int s = 0; s < seeds; ++s) {
    DrydenTurbulence turb(p, Vec3::Zero(), ts, first_seed + static_cast<std::uint64_t>(s));
    r.sc = turb.scales();
    std::vector<Vec3> run(static_cast<std::size_t>(n));
    for (std::int64_t k = 0; k < n; ++k) run[static_cast<std::size_t>(k)] = turb.sample(k);
    r.runs.push_back(std::move(run));
  }
  return r;
}

double rho_u(double t, double tau) { return std::exp(-std::abs(t) / tau); }
double rho_v(double t, double tau) {
  const double a = std::abs(t);
  return std::exp(-a / tau) * (1.0 - a / (2.0 * tau));
}

// Relative standard deviation of the mean square of N samples at spacing ts of a Gaussian
// process with autocorrelation ρ: √((2/N) Σ_l ρ(l ts)²). For ts ≪ τ it is √(2τ/T) (u) and
// √(5τ/(4T)) (v, w), docs/realistic-world.md#wind.
template <class Rho>
double mean_square_scatter(Rho rho, double tau, double ts, double n) {
  double sum = 1.0;
  for (int l = 1; l < 1000000; ++l) {
    const double r = rho(l * ts, tau);
    sum += 2.0 * r * r;
    if (l * ts > 60.0 * tau) break;
  }
  return std::sqrt(2.0 * sum / n);
}

void expect_variances(const Record& r, double nsig) {
  const DrydenScales& s = r.sc;
  double sx = 0, sy = 0, sz = 0, n = 0;
  for (const auto& run : r.runs) {
    for (const Vec3& w : run) {
      sx += w[0] * w[0];
      sy += w[1] * w[1];
      sz += w[2] * w[2];
      n += 1;
    }
  }
  const double per_run = static_cast<double>(r.runs.front().size());
  const double runs = static_cast<double>(r.runs.size());
  const double eu = mean_square_scatter(rho_u, s.tau_u, r.ts, per_run) / std::sqrt(runs);
  const double ev = mean_square_scatter(rho_v, s.tau_v, r.ts, per_run) / std::sqrt(runs);
  const double ew = mean_square_scatter(rho_v, s.tau_w, r.ts, per_run) / std::sqrt(runs);
  EXPECT_NEAR(sx / n / (s.sigma_u * s.sigma_u), 1.0, nsig * eu) << "u, Ts " << r.ts;
  EXPECT_NEAR(sy / n / (s.sigma_v * s.sigma_v), 1.0, nsig * ev) << "v, Ts " << r.ts;
  EXPECT_NEAR(sz / n / (s.sigma_w * s.sigma_w), 1.0, nsig * ew) << "w, Ts " << r.ts;
}

TEST(DrydenStatistics, VarianceIsSigmaSquaredAtTenMilliseconds) {
  // V = 10 m/s: τ_u = τ_v = 2.305 s, τ_w = 0.3048 s; 8 seeds × 2000 s.
  const Record r = make_record(moderate(10.0), 0.01, 200000, 8);
  expect_variances(r, 4.0);
}

TEST(DrydenStatistics, VarianceIsSigmaSquaredAtOneMillisecond) {
  // The series branch of Q_d (βTs ≈ 0.0066); V = 20 m/s, 4 seeds × 1000 s.
  const Record r = make_record(moderate(20.0), 0.001, 1000000, 4, 101);
  expect_variances(r, 4.0);
}

TEST(DrydenStatistics, VarianceIsSigmaSquaredForSteepDiscretization) {
  // Ts = 1 s: βTs = 0.43 (u, v) and 3.3 (w): the discretization is exact for any Ts/τ.
  const Record r = make_record(moderate(10.0), 1.0, 20000, 4, 1001);
  expect_variances(r, 4.0);
}

TEST(DrydenStatistics, InitialStateIsStationary) {
  // x_0 ~ N(0, σ_u²), ξ_0 ~ N(0, P∞): the first sample already has variance σ² (a start at
  // rest would give 0).
  const TurbulenceParams p = moderate(10.0);
  double sx = 0, sy = 0, sz = 0;
  const int n = 20000;
  DrydenScales sc;
  for (int s = 0; s < n; ++s) {
    DrydenTurbulence turb(p, Vec3::Zero(), 0.001, static_cast<std::uint64_t>(s) + 7);
    sc = turb.scales();
    const Vec3 w = turb.sample(0);
    sx += w[0] * w[0];
    sy += w[1] * w[1];
    sz += w[2] * w[2];
  }
  const double e = 4.0 * std::sqrt(2.0 / n);
  EXPECT_NEAR(sx / n / (sc.sigma_u * sc.sigma_u), 1.0, e);
  EXPECT_NEAR(sy / n / (sc.sigma_v * sc.sigma_v), 1.0, e);
  EXPECT_NEAR(sz / n / (sc.sigma_w * sc.sigma_w), 1.0, e);
}

// A radix-2 FFT (in place, n a power of two).
void fft(std::vector<std::complex<double>>& a) {
  const std::size_t n = a.size();
  for (std::size_t i = 1, j = 0; i < n; ++i) {
    std::size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(a[i], a[j]);
  }
  for (std::size_t len = 2; len <= n; len <<= 1) {
    const double ang = -2.0 * kPi / static_cast<double>(len);
    const std::complex<double> wl(std::cos(ang), std::sin(ang));
    for (std::size_t i = 0; i < n; i += len) {
      std::complex<double> w(1.0);
      for (std::size_t j = 0; j < len / 2; ++j) {
        const std::complex<double> u = a[i + j], v = a[i + j + len / 2] * w;
        a[i + j] = u + v;
        a[i + j + len / 2] = u - v;
        w *= wl;
      }
    }
  }
}

double g_u(double f, double sigma, double tau) {
  const double x = 2 * kPi * f * tau;
  return 4 * sigma * sigma * tau / (1 + x * x);
}
double g_v(double f, double sigma, double tau) {
  const double x = 2 * kPi * f * tau;
  return 2 * sigma * sigma * tau * (1 + 3 * x * x) / ((1 + x * x) * (1 + x * x));
}

// Welch: Hann-windowed, non-overlapping segments of 2^14 samples; the one-sided estimate
// 2 Ts |X_m|² / Σw². Each band is compared, averaged over its bins, with the oracle (plus
// its first aliases, since the record is sampled) within 4 standard errors estimated from
// the segment-to-segment scatter of the band average, plus 2% for the window's bias.
TEST(DrydenStatistics, WelchPsdMatchesTheOracleInBands) {
  const double ts = 0.01;
  const Record r = make_record(moderate(10.0), ts, 196608, 8, 5);  // 12 segments per seed
  const DrydenScales& sc = r.sc;
  constexpr std::size_t kL = 16384;
  std::vector<double> win(kL);
  double wsum = 0;
  for (std::size_t i = 0; i < kL; ++i) {
    win[i] = 0.5 - 0.5 * std::cos(2 * kPi * static_cast<double>(i) / kL);
    wsum += win[i] * win[i];
  }
  const double df = 1.0 / (kL * ts), fs = 1.0 / ts;
  struct Band {
    int comp;
    double lo, hi;
  };
  const Band bands[] = {{0, 0.05, 0.1}, {0, 0.2, 0.4}, {0, 1.0, 2.0}, {0, 5.0, 10.0},
                        {1, 0.05, 0.1}, {1, 0.2, 0.4}, {1, 1.0, 2.0}, {1, 5.0, 10.0},
                        {2, 0.1, 0.2},  {2, 0.5, 1.0}, {2, 2.0, 4.0}, {2, 8.0, 16.0}};
  const std::size_t nb = std::size(bands);
  std::vector<std::vector<double>> seg_avg(nb);
  std::vector<std::complex<double>> buf(kL);
  for (const auto& run : r.runs) {
    for (std::size_t s0 = 0; s0 + kL <= run.size(); s0 += kL) {
      for (int comp = 0; comp < 3; ++comp) {
        for (std::size_t i = 0; i < kL; ++i) buf[i] = win[i] * run[s0 + i][comp];
        fft(buf);
        for (std::size_t b = 0; b < nb; ++b) {
          if (bands[b].comp != comp) continue;
          double sum = 0;
          int cnt = 0;
          for (std::size_t m = 1; m < kL / 2; ++m) {
            const double f = static_cast<double>(m) * df;
            if (f < bands[b].lo || f >= bands[b].hi) continue;
            sum += 2.0 * ts * std::norm(buf[m]) / wsum;
            ++cnt;
          }
          seg_avg[b].push_back(sum / cnt);
        }
      }
    }
  }
  for (std::size_t b = 0; b < nb; ++b) {
    const Band& band = bands[b];
    double expect = 0;
    int cnt = 0;
    for (std::size_t m = 1; m < kL / 2; ++m) {
      const double f = static_cast<double>(m) * df;
      if (f < band.lo || f >= band.hi) continue;
      double g = 0;
      for (int a = -4; a <= 4; ++a) {
        const double fa = std::abs(f + a * fs);
        g += band.comp == 0   ? g_u(fa, sc.sigma_u, sc.tau_u)
             : band.comp == 1 ? g_v(fa, sc.sigma_v, sc.tau_v)
                              : g_v(fa, sc.sigma_w, sc.tau_w);
      }
      expect += g;
      ++cnt;
    }
    expect /= cnt;
    const auto& v = seg_avg[b];
    double mean = 0, m2 = 0;
    for (double x : v) mean += x;
    mean /= static_cast<double>(v.size());
    for (double x : v) m2 += (x - mean) * (x - mean);
    const double se =
        std::sqrt(m2 / static_cast<double>(v.size() - 1) / static_cast<double>(v.size()));
    EXPECT_NEAR(mean / expect, 1.0, 4.0 * se / expect + 0.02)
        << "component " << band.comp << " band [" << band.lo << ", " << band.hi << ") Hz";
  }
}

// Sample autocorrelation at lags 0..max_lag of one component, pooled over the runs.
std::vector<double> autocorrelation(const Record& r, int comp, int max_lag) {
  std::vector<double> acc(static_cast<std::size_t>(max_lag + 1), 0.0);
  std::vector<double> cnt(acc.size(), 0.0);
  for (const auto& run : r.runs) {
    const std::size_t n = run.size();
    for (int l = 0; l <= max_lag; ++l) {
      double s = 0;
      for (std::size_t i = 0; i + static_cast<std::size_t>(l) < n; ++i) {
        s += run[i][comp] * run[i + static_cast<std::size_t>(l)][comp];
      }
      acc[static_cast<std::size_t>(l)] += s;
      cnt[static_cast<std::size_t>(l)] += static_cast<double>(n - static_cast<std::size_t>(l));
    }
  }
  std::vector<double> rho(acc.size());
  const double r0 = acc[0] / cnt[0];
  for (std::size_t l = 0; l < acc.size(); ++l) rho[l] = acc[l] / cnt[l] / r0;
  return rho;
}

double first_zero_crossing(const std::vector<double>& rho, double ts) {
  for (std::size_t l = 1; l < rho.size(); ++l) {
    if (rho[l] <= 0.0) {
      const double t0 = static_cast<double>(l - 1) * ts;
      return t0 + ts * rho[l - 1] / (rho[l - 1] - rho[l]);
    }
  }
  return -1.0;
}

TEST(DrydenStatistics, AutocorrelationOracles) {
  // V = 40 m/s, Ts = 0.01: τ_u = τ_v = 0.576 s, τ_w = 0.0762 s; 4 seeds × 2000 s.
  const double ts = 0.01;
  const Record r = make_record(moderate(40.0), ts, 200000, 4, 50);
  const DrydenScales& sc = r.sc;
  const int lu = static_cast<int>(std::lround(sc.tau_u / ts));
  const auto ru = autocorrelation(r, 0, 2 * lu);
  const auto rv = autocorrelation(r, 1, 3 * lu);
  const auto rw = autocorrelation(r, 2, static_cast<int>(std::lround(3 * sc.tau_w / ts)));
  // u: e^(−t/τ); at t = τ it is 1/e, at 2τ 1/e².
  EXPECT_NEAR(ru[static_cast<std::size_t>(lu)], rho_u(lu * ts, sc.tau_u), 0.035);
  EXPECT_NEAR(ru[static_cast<std::size_t>(2 * lu)], rho_u(2 * lu * ts, sc.tau_u), 0.035);
  // v: e^(−t/τ)(1 − t/(2τ)); 1/(2e) at τ, zero at 2τ.
  EXPECT_NEAR(rv[static_cast<std::size_t>(lu)], rho_v(lu * ts, sc.tau_v), 0.035);
  const double zv = first_zero_crossing(rv, ts);
  EXPECT_NEAR(zv, 2.0 * sc.tau_v, 0.3 * sc.tau_v) << "v crosses zero near 2τ";
  // w likewise with its own τ (more τ per record, tighter).
  const double zw = first_zero_crossing(rw, ts);
  EXPECT_NEAR(zw, 2.0 * sc.tau_w, 0.15 * sc.tau_w) << "w crosses zero near 2τ";
  const int lw = static_cast<int>(std::lround(sc.tau_w / ts));
  EXPECT_NEAR(rw[static_cast<std::size_t>(lw)], rho_v(lw * ts, sc.tau_w), 0.02);
}

// ---------------------------------------------------------------------------------------
// Recursion, streams, heading
// ---------------------------------------------------------------------------------------

TEST(DrydenTurbulence, ReproducesTheRecursionOnStreamsOneToThree) {
  // u: x_0 = σ n_0, x_k = a x_{k−1} + σ√(1 − a²) n_k; v, w: ξ_0 = √P∞ n_0,
  // ξ_k = Φ ξ_{k−1} + chol(Q_d) n_k (Q_d from the quadrature above), y = σ√τ [β², √3β] ξ.
  // n_k from stream 1 (n0 at counter k), 2 and 3 ((n0, n1) at counter k).
  const double ts = 0.002;
  const std::uint64_t seed = 424242;
  const TurbulenceParams p = moderate(7.0);
  DrydenTurbulence turb(p, Vec3::Zero(), ts, seed);
  const DrydenScales sc = turb.scales();
  const double a = std::exp(-ts / sc.tau_u);
  struct Chan {
    double sigma, tau, beta, f11, f12, f21, f22, l11, l21, l22, x1 = 0, x2 = 0;
  };
  auto make = [&](double sigma, double tau) {
    Chan c{};
    c.sigma = sigma;
    c.tau = tau;
    c.beta = 1.0 / tau;
    const double e = std::exp(-c.beta * ts);
    c.f11 = e * (1 + c.beta * ts);
    c.f12 = e * ts;
    c.f21 = -e * c.beta * c.beta * ts;
    c.f22 = e * (1 - c.beta * ts);
    const Qd q = qd_quadrature(c.beta, ts);
    c.l11 = static_cast<double>(std::sqrt(q.q11));
    c.l21 = static_cast<double>(q.q12 / std::sqrt(q.q11));
    c.l22 = static_cast<double>(std::sqrt(q.q22 - q.q12 * q.q12 / q.q11));
    return c;
  };
  Chan v = make(sc.sigma_v, sc.tau_v), w = make(sc.sigma_w, sc.tau_w);
  double xu = 0;
  auto out = [](const Chan& c) {
    return c.sigma * std::sqrt(c.tau) * (c.beta * c.beta * c.x1 + std::sqrt(3.0) * c.beta * c.x2);
  };
  auto step = [](Chan& c, const std::array<double, 2>& n, bool first) {
    if (first) {
      c.x1 = std::sqrt(1 / (4 * c.beta * c.beta * c.beta)) * n[0];
      c.x2 = std::sqrt(1 / (4 * c.beta)) * n[1];
      return;
    }
    const double x1 = c.f11 * c.x1 + c.f12 * c.x2 + c.l11 * n[0];
    const double x2 = c.f21 * c.x1 + c.f22 * c.x2 + c.l21 * n[0] + c.l22 * n[1];
    c.x1 = x1;
    c.x2 = x2;
  };
  for (std::int64_t k = 0; k < 5000; ++k) {
    const auto kk = static_cast<std::uint64_t>(k);
    const double nu = random::normals2(seed, kk, random::Stream::kTurbulenceU)[0];
    xu = k == 0 ? sc.sigma_u * nu : a * xu + sc.sigma_u * std::sqrt(1 - a * a) * nu;
    step(v, random::normals2(seed, kk, random::Stream::kTurbulenceV), k == 0);
    step(w, random::normals2(seed, kk, random::Stream::kTurbulenceW), k == 0);
    const Vec3 got = turb.sample(k);
    ASSERT_NEAR(got[0], xu, 1e-9 * sc.sigma_u) << k;
    ASSERT_NEAR(got[1], out(v), 1e-9 * sc.sigma_v) << k;
    ASSERT_NEAR(got[2], out(w), 1e-9 * sc.sigma_w) << k;
  }
}

TEST(DrydenTurbulence, HeadingRotatesLongitudinalAndLateralIntoXY) {
  const double ts = 0.01;
  for (double heading : {0.7, -2.0, kPi / 2}) {
    DrydenTurbulence t0(moderate(5.0, 0.0), Vec3::Zero(), ts, 3);
    DrydenTurbulence th(moderate(5.0, heading), Vec3::Zero(), ts, 3);
    const double c = std::cos(heading), s = std::sin(heading);
    for (std::int64_t k = 0; k < 2000; ++k) {
      const Vec3 a = t0.sample(k);  // (u, v, w)
      const Vec3 b = th.sample(k);
      ASSERT_NEAR(b[0], c * a[0] - s * a[1], 1e-12) << k;
      ASSERT_NEAR(b[1], s * a[0] + c * a[1], 1e-12) << k;
      ASSERT_EQ(b[2], a[2]) << k;  // vertical untouched
    }
  }
}

TEST(DrydenTurbulence, DefaultHeadingAndAirspeedFollowTheMeanWind) {
  TurbulenceParams implicit = moderate(1.0);
  implicit.airspeed.reset();
  implicit.heading.reset();
  const Vec3 mean(-3.0, 4.0, 0.5);
  TurbulenceParams explicit_p = moderate(mean.norm(), std::atan2(4.0, -3.0));
  DrydenTurbulence a(implicit, mean, 0.001, 11);
  DrydenTurbulence b(explicit_p, Vec3::Zero(), 0.001, 11);
  for (std::int64_t k = 0; k < 1000; ++k) ASSERT_EQ(a.sample(k), b.sample(k)) << k;
}

// ---------------------------------------------------------------------------------------
// The wind field
// ---------------------------------------------------------------------------------------

WindParams mean_and_gusts() {
  WindParams p;
  p.mean = Vec3(2.0, -0.5, 0.25);
  GustParams g1;
  g1.t_start = 0.5;
  g1.rise = 0.3;
  g1.hold = 0.2;
  g1.fall = 0.4;
  g1.amplitude = Vec3(0.0, 3.0, -1.0);
  GustParams g2;
  g2.t_start = 0.9;
  g2.rise = 1.0;
  g2.fall = 0.5;
  g2.amplitude = Vec3(1.5, 0.0, 0.0);
  p.gusts = {g1, g2};
  return p;
}

TEST(WindField, WithoutTurbulenceIsExactlyMeanPlusGustsForAnySeed) {
  const WindParams p = mean_and_gusts();
  const double ts = 0.001;
  WindField a(p, ts, 1), b(p, ts, 987654321);
  EXPECT_TRUE(a.active());
  for (std::int64_t k = 0; k < 3000; ++k) {
    const double t = static_cast<double>(k) * ts;
    Vec3 expect = p.mean;
    for (const GustParams& g : p.gusts) {
      expect += g.amplitude * gust_formula(t - g.t_start, g.rise, g.hold, g.fall);
    }
    const Vec3 wa = a.sample(k, t);
    ASSERT_EQ(wa, expect) << "k " << k;
    ASSERT_EQ(b.sample(k, t), wa) << "seed changed a deterministic wind, k " << k;
  }
}

TEST(WindField, WithTurbulenceIsMeanPlusGustsPlusTheDrydenProcess) {
  WindParams p = mean_and_gusts();
  p.turbulence = moderate(3.0);
  p.turbulence.airspeed.reset();
  p.turbulence.heading.reset();
  const double ts = 0.001;
  const std::uint64_t seed = 5;
  WindField field(p, ts, seed);
  DrydenTurbulence turb(p.turbulence, p.mean, ts, seed);
  for (std::int64_t k = 0; k < 3000; ++k) {
    const double t = static_cast<double>(k) * ts;
    Vec3 expect = p.mean;
    for (const GustParams& g : p.gusts) {
      expect += g.amplitude * gust_formula(t - g.t_start, g.rise, g.hold, g.fall);
    }
    expect += turb.sample(k);
    ASSERT_EQ(field.sample(k, t), expect) << k;
  }
}

TEST(WindField, ActiveOnlyWithSomeWind) {
  WindParams p;
  EXPECT_FALSE(p.active());
  EXPECT_FALSE(WindField(p, 0.001, 1).active());
  EXPECT_EQ(WindField(p, 0.001, 1).sample(0, 0.0), Vec3::Zero());
  p.mean = Vec3(0, 0, 1e-300);
  EXPECT_TRUE(p.active());
  p.mean.setZero();
  p.gusts.push_back(GustParams{});
  EXPECT_TRUE(p.active());
  p.gusts.clear();
  p.turbulence.model = TurbulenceModel::kDryden;
  EXPECT_TRUE(p.active());
}

// ---------------------------------------------------------------------------------------
// Drag on the air-relative velocity
// ---------------------------------------------------------------------------------------

TEST(WindDrag, StateDerivativeUsesTheAirRelativeVelocity) {
  VehicleParams vp;
  vp.mass = 1.3;
  vp.drag = 0.4;
  Vec12 x = Vec12::Zero();
  x.segment<3>(6) = Vec3(1.0, -2.0, 0.5);
  x.segment<3>(9) = Vec3(0.1, -0.2, 0.3);
  PlantInput u;
  u.u1 = vp.mass * vp.gravity;
  const Vec6 d = Vec6::Zero();
  const Vec3 w(3.0, 1.0, -0.5);
  const Vec12 a = state_derivative(vp, Coupling::kAttitude, x, u, d, w);
  const Vec12 b = state_derivative(vp, Coupling::kAttitude, x, u, d, Vec3::Zero());
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(a[6 + i], -vp.drag * (x[6 + i] - w[i]) / vp.mass, 1e-14) << i;
    EXPECT_NEAR(a[6 + i] - b[6 + i], vp.drag * w[i] / vp.mass, 1e-14) << i;
  }
  // The attitude equations do not see the wind.
  for (int i = 0; i < 6; ++i) EXPECT_EQ(a[i], b[i]);
  for (int i = 9; i < 12; ++i) EXPECT_EQ(a[i], b[i]);
  // Zero wind is eq. (1) exactly, bit for bit.
  EXPECT_EQ(state_derivative(vp, Coupling::kAttitude, x, u, d), b);
}

TEST(WindDrag, HoveringVehicleDriftsWithTheFirstOrderSolution) {
  // u1 = m g, attitude 0, no disturbance, constant wind w: v(t) = w (1 − e^(−λt)),
  // p(t) = w (t − (1 − e^(−λt))/λ), λ = k_f/m.
  VehicleParams vp;
  vp.mass = 1.3;
  vp.drag = 0.4;
  const double lambda = vp.drag / vp.mass;
  const Vec3 w(3.0, -2.0, 0.5);
  PlantInput u;
  u.u1 = vp.mass * vp.gravity;
  const auto no_dist = [](double, Vec6& d) { d.setZero(); };
  Vec12 x = Vec12::Zero();
  const double h = 0.01;
  for (int k = 1; k <= 2000; ++k) {
    x = rk4_step(vp, Coupling::kAttitude, x, u, (k - 1) * h, h, no_dist, w);
    const double t = k * h;
    const double e = std::exp(-lambda * t);
    for (int i = 0; i < 3; ++i) {
      ASSERT_NEAR(x[6 + i], w[i] * (1 - e), 1e-9) << "t " << t << " axis " << i;
      ASSERT_NEAR(x[i], w[i] * (t - (1 - e) / lambda), 1e-9) << "t " << t << " axis " << i;
    }
    for (int i = 3; i < 6; ++i) ASSERT_EQ(x[i], 0.0);
    for (int i = 9; i < 12; ++i) ASSERT_EQ(x[i], 0.0);
  }
  // After 20 s (λt = 6.15) the vehicle moves at nearly the wind speed.
  EXPECT_NEAR(x[6], w[0], 0.01 * std::abs(w[0]));
}

}  // namespace
}  // namespace quadtwist
