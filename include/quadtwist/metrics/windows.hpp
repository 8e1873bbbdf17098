// quadtwist — per-window statistics of a run's logged rows, for reports: how the
// chattering, the gains and the tilt evolve (docs/controller.md#astsmc finding). Fed every sample
// (the simulator's observer), whatever `output.decimation`.
#pragma once

#include <optional>
#include <vector>

#include "quadtwist/sim/simulator.hpp"

namespace quadtwist {

struct WindowStat {
  double t_begin = 0.0, t_end = 0.0;  ///< [s], t_end = time of the last row in the window
  Vec4 total_variation =
      Vec4::Zero();                 ///< Σ|Δu| over the rows of the window (and the step into it)
  Vec6 lambda1_end = Vec6::Zero();  ///< λ1 at the window's last row
  double max_tilt = 0.0;            ///< max(|φ|, |θ|) [rad]
  double max_pos_error = 0.0;       ///< max ‖e_p‖ [m]
  double max_abs_s_pos = 0.0;       ///< max |s| over x, y, z
  std::int64_t rows = 0;
};

class WindowStats final : public RowSink {
 public:
  explicit WindowStats(double window = 1.0) : window_(window) {}
  void on_row(std::int64_t k, double t, const Vec12& x, const ControlOutput& c) override;
  [[nodiscard]] const std::vector<WindowStat>& windows() const noexcept { return w_; }
  /// Chattering index of window i: Σ|Δu| / (rows × row spacing) [unit/s].
  [[nodiscard]] Vec4 tv_per_second(std::size_t i) const;
  /// First time after which max_i |s_i| (6 axes) ≤ tol on every later row; nullopt if never.
  [[nodiscard]] std::optional<double> s_converged(double tol) const;
  /// First row time at which max(|φ|, |θ|) exceeds `angle`.
  [[nodiscard]] std::optional<double> tilt_exceeds(double angle) const;

 private:
  double window_;
  std::vector<WindowStat> w_;
  Vec4 u_prev_ = Vec4::Zero();
  bool have_prev_ = false;
  double last_t_ = -1.0, row_dt_ = 0.0;
  std::vector<std::pair<double, double>> s_max_;  // (t, max|s|) per row, for s_converged
  std::vector<std::pair<double, double>> tilt_;   // (t, tilt) per row
};

}  // namespace quadtwist
