#include "quadtwist/metrics/windows.hpp"

#include <cmath>

namespace quadtwist {

void WindowStats::on_row(std::int64_t, double t, const Vec12& x, const ControlOutput& c) {
  const auto idx = static_cast<std::size_t>(std::floor(t / window_ + 1e-9));
  while (w_.size() <= idx) {
    WindowStat w;
    w.t_begin = static_cast<double>(w_.size()) * window_;
    w_.push_back(w);
  }
  WindowStat& w = w_[idx];
  const Vec4 u(c.input.u1, c.input.torque[0], c.input.torque[1], c.input.torque[2]);
  if (have_prev_) w.total_variation += (u - u_prev_).cwiseAbs();
  u_prev_ = u;
  have_prev_ = true;
  w.t_end = t;
  w.lambda1_end = c.lambda1;
  const double tilt = std::max(std::abs(x[3]), std::abs(x[4]));
  w.max_tilt = std::max(w.max_tilt, tilt);
  w.max_pos_error = std::max(w.max_pos_error, (x.head<3>() - c.desired.head<3>()).norm());
  w.max_abs_s_pos = std::max(w.max_abs_s_pos, c.s.head<3>().cwiseAbs().maxCoeff());
  ++w.rows;
  s_max_.emplace_back(t, c.s.cwiseAbs().maxCoeff());
  tilt_.emplace_back(t, tilt);
  if (row_dt_ == 0.0 && last_t_ >= 0.0) row_dt_ = t - last_t_;
  last_t_ = t;
}

Vec4 WindowStats::tv_per_second(std::size_t i) const {
  const WindowStat& w = w_[i];
  const double span = w.rows > 0 ? static_cast<double>(w.rows) * row_dt_ : 0.0;
  return span > 0.0 ? Vec4(w.total_variation / span) : Vec4::Zero();
}

std::optional<double> WindowStats::s_converged(double tol) const {
  std::optional<double> since;
  for (const auto& [t, s] : s_max_) {
    if (s <= tol) {
      if (!since) since = t;
    } else {
      since.reset();
    }
  }
  return since;
}

std::optional<double> WindowStats::tilt_exceeds(double angle) const {
  for (const auto& [t, a] : tilt_) {
    if (a > angle) return t;
  }
  return std::nullopt;
}

}  // namespace quadtwist
