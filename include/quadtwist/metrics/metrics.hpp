// quadtwist — run metrics, accumulated online sample by sample (docs/metrics.md#outputs-of-a-run):
// memory does not grow with the duration.
//   RMSE (whole run, t ≥ steady_after), IAE = Σ|e|Ts, ITAE = Σ t|e|Ts, max |e| for
//   t ≥ steady_after, settling time (first t after which the error stays in the band to the
//   end; ‖e_p‖ for position, per axis too), chattering index of each input
//   Σ|u_{k+1} − u_k| / simulated time, control energy Σu²Ts, final and maximum λ1, λ2.
//   Response speed beyond docs/metrics.md#outputs-of-a-run (docs/metrics.md): rise time t(‖e_p‖ ≤
//   0.1 e0) − t(‖e_p‖ ≤ 0.9 e0), e0 = ‖e_p(0)‖; and the high-frequency fraction of each input: the
//   energy of a 2nd-order Butterworth high-pass (bilinear, cut-off `hf_cutoff`, default
//   50 Hz) of u over the energy of u − mean(u).
//   With the layers (docs/metrics.md#outputs-of-a-run): the maximum tilt acos(cos φ cos θ) of the
//   true state [deg], the share of samples whose allocation saturated, and the chattering index of
//   each actual rotor thrust f1..f4. For every run: the share of samples the anti-windup counts as
//   saturated (an eq. (2) guard engaged or the allocation saturated), limited_share.
// Sums are left Riemann sums over k = 0 … N−1, logged or not.
#pragma once

#include <limits>
#include <optional>

#include "quadtwist/types.hpp"

namespace quadtwist {

struct AxisMetrics {
  double rmse = 0.0, rmse_steady = 0.0, iae = 0.0, itae = 0.0, max_abs_steady = 0.0;
  std::optional<double> settling_time;
};

struct RunMetrics {
  std::array<AxisMetrics, 6> axes;
  std::optional<double> settling_time;  ///< position norm ‖e_p‖
  Vec4 chattering = Vec4::Zero();       ///< per input u1..u4 [unit/s]
  Vec4 energy = Vec4::Zero();           ///< Σ u² Ts
  std::optional<double> rise_time;      ///< 90 % → 10 % of the initial ‖e_p‖ [s]
  std::optional<Vec4> hf_fraction;      ///< share of input variance above hf_cutoff [-]
  double hf_cutoff = 50.0;              ///< [Hz]
  Vec6 lambda1_final = Vec6::Zero(), lambda1_max = Vec6::Zero();
  Vec6 lambda2_final = Vec6::Zero(), lambda2_max = Vec6::Zero();
  double max_ep_steady = 0.0;              ///< max ‖e_p‖ for t ≥ steady_after [m]
  double max_tilt_deg = 0.0;               ///< max over k of acos(cos φ cos θ) [deg]
  std::optional<double> saturation_share;  ///< rotors only: saturated samples / samples
  double limited_share = 0.0;  ///< samples whose eq. (2) guards or allocator saturated / samples
  std::optional<Vec4> rotor_chattering;  ///< rotors only: Σ|f_{k+1} − f_k| / time [N/s]
  double simulated_time = 0.0;           ///< samples × Ts [s]
  std::int64_t samples = 0;
  std::int64_t steady_samples = 0;  ///< samples with t ≥ steady_after
};

class MetricsAccumulator {
 public:
  MetricsAccumulator(double ts, double steady_after, double settle_band,
                     double hf_cutoff = 50.0) noexcept;
  /// Sample k at time t: error e = q − q_d (6 axes), inputs u, gains in use.
  void add(double t, const Vec6& e, const Vec4& u, const Vec6& lambda1,
           const Vec6& lambda2) noexcept;
  /// The true attitude at sample k, for the maximum tilt.
  void add_tilt(double phi, double theta) noexcept;
  /// Rotors only: whether the allocation saturated, and the actual rotor thrusts at t_k.
  void add_rotors(bool saturated, const Vec4& thrust) noexcept;
  /// Whether sample k was saturated in the anti-windup's sense (docs/metrics.md).
  void add_limited(bool limited) noexcept {
    if (limited) ++n_limited_;
  }
  /// Closes the run: `samples` taken, gains after the last update.
  [[nodiscard]] RunMetrics finish(const Vec6& lambda1_final, const Vec6& lambda2_final) const;

 private:
  double ts_, steady_after_, band_;
  std::int64_t n_ = 0, n_steady_ = 0;
  Vec6 sq_ = Vec6::Zero(), sq_steady_ = Vec6::Zero(), iae_ = Vec6::Zero(), itae_ = Vec6::Zero(),
       max_steady_ = Vec6::Zero();
  // Settling: time of the first sample of the current run of in-band samples (or -1).
  Vec6 settle_axis_ = Vec6::Constant(-1.0);
  double settle_norm_ = -1.0;
  Vec4 u_prev_ = Vec4::Zero(), tv_ = Vec4::Zero(), energy_ = Vec4::Zero();
  // Rise time.
  double e0_ = 0.0, t90_ = -1.0, t10_ = -1.0;
  // High-pass biquad per input (RBJ high-pass, Q = 1/√2) and Welford variance of u.
  double hf_cutoff_;
  bool hf_valid_ = false;
  double b0_ = 0, b1_ = 0, b2_ = 0, a1_ = 0, a2_ = 0;
  Vec4 x1_ = Vec4::Zero(), x2_ = Vec4::Zero(), y1_ = Vec4::Zero(), y2_ = Vec4::Zero();
  Vec4 hp_energy_ = Vec4::Zero(), mean_ = Vec4::Zero(), m2_ = Vec4::Zero();
  // Tilt: the smallest cos φ cos θ so far, and a cheap upper bound test (|φ| + |θ|).
  double min_cos_tilt_ = 1.0, max_tilt_bound_ = 0.0;
  double max_ep_steady_ = 0.0;
  std::int64_t n_rotor_ = 0, n_saturated_ = 0, n_limited_ = 0;
  Vec4 f_prev_ = Vec4::Zero(), f_tv_ = Vec4::Zero();
  Vec6 l1_max_ = Vec6::Constant(-std::numeric_limits<double>::infinity());
  Vec6 l2_max_ = Vec6::Constant(-std::numeric_limits<double>::infinity());
};

}  // namespace quadtwist
