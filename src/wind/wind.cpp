#include "quadtwist/wind/wind.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "quadtwist/math/math.hpp"
#include "quadtwist/random/streams.hpp"

namespace quadtwist {

double gust_shape(double tau, double rise, double hold, double fall) noexcept {
  // docs/realistic-world.md#wind: 1-cosine rise, hold, 1-cosine fall.
  constexpr double pi = std::numbers::pi;
  if (tau < 0.0) return 0.0;
  if (tau < rise) return (1.0 - math::cos(pi * tau / rise)) / 2.0;
  if (tau < rise + hold) return 1.0;
  const double tf = tau - rise - hold;
  if (tf < fall) return (1.0 + math::cos(pi * tf / fall)) / 2.0;
  return 0.0;
}

DrydenScales dryden_scales(const TurbulenceParams& p, const Vec3& mean) noexcept {
  constexpr double kFt = 0.3048;
  DrydenScales s;
  // docs/realistic-world.md#wind: h in ft, clamped below at 10 ft.
  const double h = std::max(p.altitude / kFt, 10.0);
  const double q = 0.177 + 0.000823 * h;
  s.length_w = h * kFt;
  s.length_u = h / math::pow(q, 1.2) * kFt;
  s.length_v = s.length_u;
  s.sigma_w = 0.1 * p.w20;
  s.sigma_u = s.sigma_w / math::pow(q, 0.4);
  s.sigma_v = s.sigma_u;
  s.airspeed = p.airspeed ? *p.airspeed : std::max(mean.norm(), 1.0);
  s.tau_u = s.length_u / s.airspeed;
  s.tau_v = s.length_v / s.airspeed;
  s.tau_w = s.length_w / s.airspeed;
  if (p.heading) {
    s.heading = *p.heading;
  } else {
    s.heading = (mean[0] == 0.0 && mean[1] == 0.0) ? 0.0 : math::atan2(mean[1], mean[0]);
  }
  return s;
}

namespace {

/// Σ_{m≥3} c_m y^m with c_m = −(−2)^m (m−1)(m−2)/(2 m!): 1 − e^(−2y)(1 + 2y + 2y²).
/// Σ_{m≥1} d_m y^m with d_m = −(−2)^m (m² + m + 2)/(2 m!): 1 − e^(−2y)(1 − 2y + 2y²).
void qd_brackets(double y, double& g11, double& g22) noexcept {
  if (y > 0.25) {
    const double e = math::exp(-2.0 * y);
    g11 = 1.0 - e * (1.0 + 2.0 * y + 2.0 * y * y);
    g22 = 1.0 - e * (1.0 - 2.0 * y + 2.0 * y * y);
    return;
  }
  // Power series (terms fall like (2y)^m/m!): 30 terms reach rounding for y ≤ 0.25.
  double p = 1.0;  // (−2y)^m / m!
  g11 = 0.0;
  g22 = 0.0;
  for (int m = 1; m <= 30; ++m) {
    p *= -2.0 * y / m;
    const double md = m;
    g22 -= p * (md * md + md + 2.0) / 2.0;
    if (m >= 3) g11 -= p * (md - 1.0) * (md - 2.0) / 2.0;
  }
}

}  // namespace

Vec3 dryden_qd(double beta, double ts) noexcept {
  const double y = beta * ts;
  double g11 = 0, g22 = 0;
  qd_brackets(y, g11, g22);
  // Q11 = [1 − e^(−2y)(1 + 2y + 2y²)]/(4β³), Q12 = e^(−2y) Ts²/2, Q22 = [1 − e^(−2y)(1 − 2y +
  // 2y²)]/(4β)
  return Vec3(g11 / (4.0 * beta * beta * beta), math::exp(-2.0 * y) * ts * ts / 2.0,
              g22 / (4.0 * beta));
}

DrydenTurbulence::Second DrydenTurbulence::make_second(double sigma, double tau,
                                                       double ts) noexcept {
  Second c;
  const double beta = 1.0 / tau;
  const double e = math::exp(-beta * ts);
  c.phi11 = e * (1.0 + beta * ts);
  c.phi12 = e * ts;
  c.phi21 = -e * beta * beta * ts;
  c.phi22 = e * (1.0 - beta * ts);
  const Vec3 q = dryden_qd(beta, ts);
  c.l11 = std::sqrt(q[0]);
  c.l21 = c.l11 > 0.0 ? q[1] / c.l11 : 0.0;
  c.l22 = std::sqrt(std::max(q[2] - c.l21 * c.l21, 0.0));
  c.p11 = std::sqrt(1.0 / (4.0 * beta * beta * beta));
  c.p22 = std::sqrt(1.0 / (4.0 * beta));
  const double g = sigma * std::sqrt(tau);
  c.c1 = g * beta * beta;
  c.c2 = g * std::sqrt(3.0) * beta;
  return c;
}

DrydenTurbulence::DrydenTurbulence(const TurbulenceParams& p, const Vec3& mean, double ts,
                                   std::uint64_t seed) noexcept
    : sc_(dryden_scales(p, mean)),
      draws_u_(seed, random::Stream::kTurbulenceU),
      draws_v_(seed, random::Stream::kTurbulenceV),
      draws_w_(seed, random::Stream::kTurbulenceW) {
  a_u_ = math::exp(-ts / sc_.tau_u);
  s_u_ = sc_.sigma_u * std::sqrt(-math::expm1(-2.0 * ts / sc_.tau_u));  // σ_u √(1 − a²)
  v_ = make_second(sc_.sigma_v, sc_.tau_v, ts);
  w_ = make_second(sc_.sigma_w, sc_.tau_w, ts);
  ch_ = math::cos(sc_.heading);
  sh_ = math::sin(sc_.heading);
}

Vec3 DrydenTurbulence::sample(std::int64_t k) noexcept {
  // normals2(seed, k, stream) of streams 1–3, their Philox blocks drawn four samples ahead.
  const auto kk = static_cast<std::uint64_t>(k);
  // n0 of stream 1 (n1 unused), n0 and n1 of streams 2 and 3: one batched Box–Muller of the
  // three blocks' (u0, u1), the bits of normal0_of and normals2_of.
  const random::Words* blocks[3] = {&draws_u_.at(kk), &draws_v_.at(kk), &draws_w_.at(kk)};
  double u0[3], u1[3], n0[3], n1[3];
  for (int i = 0; i < 3; ++i) {
    u0[i] = random::uniform((*blocks[i])[0]);
    u1[i] = random::uniform((*blocks[i])[1]);
  }
  random::box_muller_n(u0, u1, n0, n1, 3);
  const double nu = n0[0];
  const std::array<double, 2> nv = {n0[1], n1[1]}, nw = {n0[2], n1[2]};
  auto step = [](Second& c, const std::array<double, 2>& n, bool first) {
    if (first) {  // ξ_0 ~ N(0, P∞)
      c.xi1 = c.p11 * n[0];
      c.xi2 = c.p22 * n[1];
      return;
    }
    const double x1 = c.phi11 * c.xi1 + c.phi12 * c.xi2 + c.l11 * n[0];
    const double x2 = c.phi21 * c.xi1 + c.phi22 * c.xi2 + (c.l21 * n[0] + c.l22 * n[1]);
    c.xi1 = x1;
    c.xi2 = x2;
  };
  if (k == 0) {
    x_u_ = sc_.sigma_u * nu;  // x_0 ~ N(0, σ_u²)
  } else {
    x_u_ = a_u_ * x_u_ + s_u_ * nu;
  }
  step(v_, nv, k == 0);
  step(w_, nw, k == 0);
  const double u = x_u_;
  const double v = v_.c1 * v_.xi1 + v_.c2 * v_.xi2;
  const double w = w_.c1 * w_.xi1 + w_.c2 * w_.xi2;
  // Longitudinal and lateral rotated by the heading into x, y (docs/realistic-world.md#wind).
  return Vec3(u * ch_ - v * sh_, u * sh_ + v * ch_, w);
}

WindField::WindField(const WindParams& p, double ts, std::uint64_t seed)
    : p_(p), active_(p.active()) {
  if (p.turbulence.model == TurbulenceModel::kDryden) turb_.emplace(p.turbulence, p.mean, ts, seed);
}

Vec3 WindParams::profile(double t) const noexcept {
  const std::vector<double>& ts = profile_times;
  if (ts.empty()) return Vec3::Zero();
  if (t <= ts.front()) return profile_values.front();
  if (t >= ts.back()) return profile_values.back();
  // The last knot at or before t.
  const auto i =
      static_cast<std::size_t>(std::upper_bound(ts.begin(), ts.end(), t) - ts.begin()) - 1;
  const Vec3& a = profile_values[i];
  const Vec3& b = profile_values[i + 1];
  const double dt = ts[i + 1] - ts[i], tau = t - ts[i];
  Vec3 out;
  for (int j = 0; j < 3; ++j) {
    const double slope = (b[j] - a[j]) / dt;
    out[j] = a[j] + slope * tau;
  }
  return out;
}

Vec3 WindField::sample(std::int64_t k, double t) noexcept {
  Vec3 w = p_.mean;
  if (!p_.profile_times.empty()) w += p_.profile(t);
  for (const GustParams& g : p_.gusts) {
    w += g.amplitude * gust_shape(t - g.t_start, g.rise, g.hold, g.fall);
  }
  if (turb_) w += turb_->sample(k);
  return w;
}

}  // namespace quadtwist
