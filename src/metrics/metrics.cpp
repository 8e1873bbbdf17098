#include "quadtwist/metrics/metrics.hpp"

#include <algorithm>
#include <numbers>

#include "quadtwist/math/math.hpp"

namespace quadtwist {

MetricsAccumulator::MetricsAccumulator(double ts, double steady_after, double settle_band,
                                       double hf_cutoff) noexcept
    : ts_(ts), steady_after_(steady_after), band_(settle_band), hf_cutoff_(hf_cutoff) {
  const double fs = 1.0 / ts;
  hf_valid_ = hf_cutoff > 0.0 && hf_cutoff < 0.5 * fs;
  if (hf_valid_) {
    const double w0 = 2.0 * std::numbers::pi * hf_cutoff / fs;
    const double cw = math::cos(w0), alpha = math::sin(w0) / std::numbers::sqrt2;  // Q = 1/√2
    const double a0 = 1.0 + alpha;
    b0_ = (1.0 + cw) / 2.0 / a0;
    b1_ = -(1.0 + cw) / a0;
    b2_ = b0_;
    a1_ = -2.0 * cw / a0;
    a2_ = (1.0 - alpha) / a0;
  }
}

void MetricsAccumulator::add(double t, const Vec6& e, const Vec4& u, const Vec6& lambda1,
                             const Vec6& lambda2) noexcept {
  const bool steady = t >= steady_after_;
  const double ts = ts_, band = band_;
  // Per axis: the same operations as one loop with the tests inside; the sums without
  // branches first (the compiler pairs the axes in SSE2 lanes), then the tests.
  double ev[kNumAxes], a[kNumAxes];
  for (int i = 0; i < kNumAxes; ++i) ev[i] = e[i];
  for (int i = 0; i < kNumAxes; ++i) {
    a[i] = std::abs(ev[i]);
    sq_[i] += ev[i] * ev[i];
    iae_[i] += a[i] * ts;
    itae_[i] += t * a[i] * ts;
  }
  if (steady) {
    for (int i = 0; i < kNumAxes; ++i) {
      sq_steady_[i] += ev[i] * ev[i];
      if (a[i] > max_steady_[i]) max_steady_[i] = a[i];
    }
    ++n_steady_;
  }
  for (int i = 0; i < kNumAxes; ++i) {
    if (a[i] <= band) {
      if (settle_axis_[i] < 0.0) settle_axis_[i] = t;
    } else {
      settle_axis_[i] = -1.0;
    }
  }
  const double ep = e.head<3>().norm();
  if (ep <= band) {
    if (settle_norm_ < 0.0) settle_norm_ = t;
  } else {
    settle_norm_ = -1.0;
  }
  if (steady && ep > max_ep_steady_) max_ep_steady_ = ep;
  if (n_ == 0) e0_ = ep;
  if (e0_ > 0.0) {
    if (t90_ < 0.0 && ep <= 0.9 * e0_) t90_ = t;
    if (t10_ < 0.0 && ep <= 0.1 * e0_) t10_ = t;
  }
  if (n_ == 0) {
    x1_ = u;  // start the high-pass at rest on the first input: no start-up transient
    x2_ = u;
  }
  if (hf_valid_) {
    const Vec4 y = b0_ * u + b1_ * x1_ + b2_ * x2_ - a1_ * y1_ - a2_ * y2_;
    x2_ = x1_;
    x1_ = u;
    y2_ = y1_;
    y1_ = y;
    hp_energy_ += y.cwiseProduct(y);
  }
  const Vec4 delta = u - mean_;
  mean_ += delta / static_cast<double>(n_ + 1);
  m2_ += delta.cwiseProduct(u - mean_);
  if (n_ > 0) tv_ += (u - u_prev_).cwiseAbs();
  u_prev_ = u;
  energy_ += u.cwiseProduct(u) * ts_;
  l1_max_ = l1_max_.cwiseMax(lambda1);
  l2_max_ = l2_max_.cwiseMax(lambda2);
  ++n_;
}

void MetricsAccumulator::add_tilt(double phi, double theta) noexcept {
  // tilt = acos(cos φ cos θ) ≤ |φ| + |θ| while |φ| + |θ| ≤ π, so a sample whose bound does
  // not exceed the tilt found so far cannot raise the maximum: skip its two cosines.
  const double bound = std::abs(phi) + std::abs(theta);
  if (bound <= max_tilt_bound_ && bound <= std::numbers::pi) return;
  const double c = math::cos(phi) * math::cos(theta);
  if (c < min_cos_tilt_) {
    min_cos_tilt_ = c;
    max_tilt_bound_ = math::acos(std::clamp(c, -1.0, 1.0));
  }
}

void MetricsAccumulator::add_rotors(bool saturated, const Vec4& thrust) noexcept {
  if (saturated) ++n_saturated_;
  if (n_rotor_ > 0) f_tv_ += (thrust - f_prev_).cwiseAbs();
  f_prev_ = thrust;
  ++n_rotor_;
}

RunMetrics MetricsAccumulator::finish(const Vec6& lambda1_final, const Vec6& lambda2_final) const {
  RunMetrics m;
  m.samples = n_;
  m.steady_samples = n_steady_;
  m.simulated_time = static_cast<double>(n_) * ts_;
  for (int i = 0; i < kNumAxes; ++i) {
    AxisMetrics& a = m.axes[static_cast<std::size_t>(i)];
    a.rmse = n_ > 0 ? std::sqrt(sq_[i] / static_cast<double>(n_)) : 0.0;
    a.rmse_steady = n_steady_ > 0 ? std::sqrt(sq_steady_[i] / static_cast<double>(n_steady_)) : 0.0;
    a.iae = iae_[i];
    a.itae = itae_[i];
    a.max_abs_steady = max_steady_[i];
    if (settle_axis_[i] >= 0.0) a.settling_time = settle_axis_[i];
  }
  if (settle_norm_ >= 0.0) m.settling_time = settle_norm_;
  if (m.simulated_time > 0.0) m.chattering = tv_ / m.simulated_time;
  m.energy = energy_;
  if (t90_ >= 0.0 && t10_ >= 0.0) m.rise_time = t10_ - t90_;
  m.hf_cutoff = hf_cutoff_;
  if (hf_valid_ && n_ > 1) {
    Vec4 f;
    for (int i = 0; i < 4; ++i) f[i] = m2_[i] > 0.0 ? hp_energy_[i] / m2_[i] : 0.0;
    m.hf_fraction = f;
  }
  m.max_ep_steady = max_ep_steady_;
  m.max_tilt_deg = math::acos(std::clamp(min_cos_tilt_, -1.0, 1.0)) * 180.0 / std::numbers::pi;
  m.limited_share = n_ > 0 ? static_cast<double>(n_limited_) / static_cast<double>(n_) : 0.0;
  if (n_rotor_ > 0) {
    m.saturation_share = static_cast<double>(n_saturated_) / static_cast<double>(n_rotor_);
    m.rotor_chattering = m.simulated_time > 0.0 ? Vec4(f_tv_ / m.simulated_time) : Vec4::Zero();
  }
  m.lambda1_final = lambda1_final;
  m.lambda2_final = lambda2_final;
  m.lambda1_max = n_ > 0 ? l1_max_.cwiseMax(lambda1_final) : lambda1_final;
  m.lambda2_max = n_ > 0 ? l2_max_.cwiseMax(lambda2_final) : lambda2_final;
  return m;
}

}  // namespace quadtwist
