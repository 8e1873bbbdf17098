#include "quadtwist/metrics/metrics.hpp"

namespace quadtwist {

void MetricsAccumulator::add(double t, const Vec6& e, const Vec4& u, const Vec6& lambda1,
                             const Vec6& lambda2) noexcept {
  const bool steady = t >= steady_after_;
  for (int i = 0; i < kNumAxes; ++i) {
    const double a = std::abs(e[i]);
    sq_[i] += e[i] * e[i];
    iae_[i] += a * ts_;
    itae_[i] += t * a * ts_;
    if (steady) {
      sq_steady_[i] += e[i] * e[i];
      if (a > max_steady_[i]) max_steady_[i] = a;
    }
    if (a <= band_) {
      if (settle_axis_[i] < 0.0) settle_axis_[i] = t;
    } else {
      settle_axis_[i] = -1.0;
    }
  }
  if (steady) ++n_steady_;
  if (e.head<3>().norm() <= band_) {
    if (settle_norm_ < 0.0) settle_norm_ = t;
  } else {
    settle_norm_ = -1.0;
  }
  if (n_ > 0) tv_ += (u - u_prev_).cwiseAbs();
  u_prev_ = u;
  energy_ += u.cwiseProduct(u) * ts_;
  l1_max_ = l1_max_.cwiseMax(lambda1);
  l2_max_ = l2_max_.cwiseMax(lambda2);
  ++n_;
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
  m.lambda1_final = lambda1_final;
  m.lambda2_final = lambda2_final;
  m.lambda1_max = n_ > 0 ? l1_max_.cwiseMax(lambda1_final) : lambda1_final;
  m.lambda2_max = n_ > 0 ? l2_max_.cwiseMax(lambda2_final) : lambda2_final;
  return m;
}

}  // namespace quadtwist
