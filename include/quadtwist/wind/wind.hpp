// quadtwist — wind in the world frame [m/s] (docs/realistic-world.md#wind): w = mean + profile +
// Σ gusts + turbulence.
//
// Profile (an input signal, docs/realistic-world.md#wind-profile): knots t_0 < t_1 < … < t_n with
// vectors v_0 … v_n, held outside [t_0, t_n], linear in between: for t_i ≤ t < t_{i+1},
//   profile(t) = v_i + ((v_{i+1} − v_i)/(t_{i+1} − t_i))·(t − t_i)      (per component).
//
// Wind acts only through the drag on the air-relative velocity (plant/paper.hpp):
//   m v̇ = −k_f (v − w) + u_xyz + m d.
// w_k is evaluated at t_k and held over the sample (docs/model.md#discrete-time-execution), like
// U_k.
//
// 1-cosine gust (MIL-F-8785C shape in time), τ = t − t_start:
//   g = (1 − cos(π τ/rise))/2 for 0 ≤ τ < rise; 1 while holding (rise ≤ τ < rise + hold);
//   g = (1 + cos(π (τ − rise − hold)/fall))/2 during the fall; 0 before and after.
//   The gust is amplitude·g.
//
// Dryden turbulence, MIL-F-8785C low-altitude form (h < 1000 ft), h in ft, h ≥ 10 ft:
//   L_w = h, L_u = L_v = h/(0.177 + 0.000823 h)^1.2   [ft; ×0.3048 for m]
//   σ_w = 0.1·w20,  σ_u = σ_v = σ_w/(0.177 + 0.000823 h)^0.4,  τ = L/V
//   H_u(s) = σ_u √(2τ_u)/(1 + τ_u s),  H_v(s) = σ_v √τ_v (1 + √3 τ_v s)/(1 + τ_v s)² (H_w alike)
// driven by unit white noise (each output's variance is σ²), discretized exactly at Ts:
//   u:    a = e^(−Ts/τ_u),  x_{k+1} = a x_k + σ_u √(1 − a²) n_k
//   v, w: β = 1/τ, ξ ∈ R², A = [[0, 1], [−β², −2β]], B = [0, 1]ᵀ, y = σ√τ [β², √3 β] ξ,
//         ξ_{k+1} = Φ ξ_k + chol(Q_d) n_k,  Φ = e^(−βTs) [[1 + βTs, Ts], [−β²Ts, 1 − βTs]],
//         P∞ = diag(1/(4β³), 1/(4β)),  Q_d = P∞ − Φ P∞ Φᵀ (closed form below).
// Initial states come from the stationary distribution. u and v are rotated by `heading`
// into x, y; w is z. Random numbers: random/streams.hpp (streams 1–3).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "quadtwist/random/streams.hpp"
#include "quadtwist/types.hpp"

namespace quadtwist {

struct GustParams {
  double t_start = 0.0;           ///< [s]
  double rise = 1.0;              ///< [s], > 0
  double hold = 0.0;              ///< [s], ≥ 0
  double fall = 1.0;              ///< [s], > 0
  Vec3 amplitude = Vec3::Zero();  ///< [m/s], world frame
};

enum class TurbulenceModel { kNone, kDryden };

struct TurbulenceParams {
  TurbulenceModel model = TurbulenceModel::kNone;
  double w20 = 7.72;               ///< wind speed at 20 ft [m/s] (light 7.72, moderate 15.43)
  double altitude = 3.0;           ///< [m], clamped below at 10 ft = 3.048 m
  std::optional<double> airspeed;  ///< V [m/s]; absent = max(‖mean‖, 1 m/s)
  std::optional<double> heading;   ///< [rad] from +x toward +y; absent = the mean's heading
};

struct WindParams {
  Vec3 mean = Vec3::Zero();           ///< [m/s]
  std::vector<double> profile_times;  ///< [s], strictly increasing; empty: no profile
  std::vector<Vec3> profile_values;   ///< [m/s], one per time
  std::vector<GustParams> gusts;
  TurbulenceParams turbulence;
  /// False when w ≡ 0 (no mean, no profile, no gust, no turbulence): the ideal world of the
  /// paper.
  [[nodiscard]] bool active() const noexcept {
    return !mean.isZero(0.0) || !profile_times.empty() || !gusts.empty() ||
           turbulence.model != TurbulenceModel::kNone;
  }
  /// The profile at t (the header's formula); zero without one.
  [[nodiscard]] Vec3 profile(double t) const noexcept;
};

/// The 1-cosine gust shape g(τ) ∈ [0, 1] (docs/realistic-world.md#wind).
[[nodiscard]] double gust_shape(double tau, double rise, double hold, double fall) noexcept;

/// MIL-F-8785C low-altitude scales and intensities, resolved for a run.
struct DrydenScales {
  double sigma_u = 0, sigma_v = 0, sigma_w = 0;     ///< [m/s]
  double length_u = 0, length_v = 0, length_w = 0;  ///< [m]
  double tau_u = 0, tau_v = 0, tau_w = 0;           ///< L/V [s]
  double airspeed = 1;                              ///< V [m/s]
  double heading = 0;                               ///< [rad]
};
[[nodiscard]] DrydenScales dryden_scales(const TurbulenceParams& p, const Vec3& mean) noexcept;

/// Q_d = P∞ − Φ P∞ Φᵀ of the v/w filter in closed form, accurate for any βTs (series where
/// βTs is small, so no cancellation): returns (Q11, Q12, Q22).
[[nodiscard]] Vec3 dryden_qd(double beta, double ts) noexcept;

/// The turbulence process, sampled at k = 0, 1, 2, … in order.
class DrydenTurbulence {
 public:
  DrydenTurbulence(const TurbulenceParams& p, const Vec3& mean, double ts,
                   std::uint64_t seed) noexcept;
  /// Turbulence at sample k in the world frame; k must be 0 on the first call and grow by
  /// one per call (the state advances with counter k).
  [[nodiscard]] Vec3 sample(std::int64_t k) noexcept;
  [[nodiscard]] const DrydenScales& scales() const noexcept { return sc_; }

 private:
  struct Second {                                       // one second-order channel (v or w)
    double phi11 = 0, phi12 = 0, phi21 = 0, phi22 = 0;  // Φ
    double l11 = 0, l21 = 0, l22 = 0;                   // chol(Q_d)
    double p11 = 0, p22 = 0;                            // √P∞ diagonal
    double c1 = 0, c2 = 0;                              // σ√τ (β², √3 β)
    double xi1 = 0, xi2 = 0;
  };
  static Second make_second(double sigma, double tau, double ts) noexcept;
  DrydenScales sc_;
  random::PhiloxBlocks draws_u_, draws_v_, draws_w_;  // streams 1–3, four samples ahead
  double a_u_ = 0, s_u_ = 0, x_u_ = 0;
  Second v_, w_;
  double ch_ = 1, sh_ = 0;  // cos, sin of the heading
};

/// The whole wind field of a run. `sample(k, t)` is called once per sample, k = 0, 1, …
class WindField {
 public:
  WindField(const WindParams& p, double ts, std::uint64_t seed);
  [[nodiscard]] Vec3 sample(std::int64_t k, double t) noexcept;
  [[nodiscard]] bool active() const noexcept { return active_; }

 private:
  WindParams p_;
  bool active_;
  std::optional<DrydenTurbulence> turb_;
};

}  // namespace quadtwist
