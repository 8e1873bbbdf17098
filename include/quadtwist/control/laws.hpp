// quadtwist — the per-axis control laws of the cascade (docs/controller.md) on Eigen types.
//
// A law maps the axis error (e, ė) to an acceleration v (u_i = M_i (q̈_d,i + h_i + v_i),
// see controller.hpp) and keeps its own state, advanced by forward Euler in `advance`
// (docs/model.md#discrete-time-execution step 7). The law is embedded::AxisLaws (embedded/law.hpp,
// docs/embedded.md); these two classes present its sliding-mode and PID faces with Vec6 accessors,
// for tests and tools. Both are plain value types: no allocation, no exceptions.
#pragma once

#include "quadtwist/control/controller.hpp"

namespace quadtwist {

namespace detail {
[[nodiscard]] inline Vec6 to_vec6(const double (&a)[kNumAxes]) noexcept {
  Vec6 v;
  for (int i = 0; i < kNumAxes; ++i) v[i] = a[i];
  return v;
}
}  // namespace detail

/// Sliding-mode family (docs/controller.md): surface (eq. 8), switching law, adaptation.
/// `p.type` is astsmc, stsmc or smc.
class SlidingLaw {
 public:
  explicit SlidingLaw(const ControllerParams& p) noexcept : law_(to_embedded(p)) {}
  void reset() noexcept { law_.reset(); }
  /// v_i = −A_i + u_sw,i / M_i at the current sample; caches A, s, λ2 for `advance`.
  double axis(int i, double e, double de) noexcept { return law_.axis(i, e, de); }
  /// docs/model.md#discrete-time-execution step 7: I += Ts·A, z += −Ts·λ2·sign(s) (or w +=
  /// Ts·sign(s)), λ1 += Ts·λ̇1 (or the L laws' updates); `freeze`: the anti-windup hold of a
  /// saturated sample (docs/controller.md#anti-windup) — z and the adaptation states stay, I
  /// advances.
  void advance(double ts, bool freeze = false) noexcept { law_.advance(ts, freeze); }
  [[nodiscard]] Vec6 s() const noexcept { return detail::to_vec6(law_.s()); }
  [[nodiscard]] Vec6 surface_integral() const noexcept {  ///< I
    return detail::to_vec6(law_.integral());
  }
  [[nodiscard]] Vec6 z() const noexcept {  ///< z (integral form) or w (literal)
    return detail::to_vec6(law_.z());
  }
  [[nodiscard]] Vec6 lambda1() const noexcept { return detail::to_vec6(law_.lambda1()); }
  [[nodiscard]] Vec6 lambda2() const noexcept { return detail::to_vec6(law_.lambda2()); }
  [[nodiscard]] Vec6 lambda2_now() const noexcept {
    Vec6 l;
    for (int i = 0; i < kNumAxes; ++i) l[i] = law_.lambda2_now(i);
    return l;
  }
  [[nodiscard]] Vec6 lambda1_now() const noexcept {
    Vec6 l;
    for (int i = 0; i < kNumAxes; ++i) l[i] = law_.lambda1_now(i);
    return l;
  }
  /// The dual-layer states L, ū, r and the barrier's L and phase of axis i.
  [[nodiscard]] const embedded::DualLayerState<double>& dual_layer_state(int i) const noexcept {
    return law_.dual_layer_state(i);
  }
  [[nodiscard]] const embedded::BarrierState<double>& barrier_state(int i) const noexcept {
    return law_.barrier_state(i);
  }
  [[nodiscard]] bool has_surface() const noexcept { return true; }
  [[nodiscard]] bool has_gains() const noexcept { return law_.has_gains(); }

 private:
  embedded::AxisLaws<double> law_;
};

/// Cascade PID (docs/controller.md#pid): v = −Kp e − Kd ė − Ki ∫e; ∫e by forward Euler.
class PidLaw {
 public:
  explicit PidLaw(const ControllerParams& p) noexcept : law_(pid_params(p)) {}
  void reset() noexcept { law_.reset(); }
  double axis(int i, double e, double de) noexcept { return law_.axis(i, e, de); }
  void advance(double ts, bool freeze = false) noexcept { law_.advance(ts, freeze); }
  [[nodiscard]] Vec6 s() const noexcept { return Vec6::Zero(); }
  [[nodiscard]] Vec6 error_integral() const noexcept {  ///< ∫e
    return detail::to_vec6(law_.integral());
  }
  [[nodiscard]] Vec6 lambda1() const noexcept { return Vec6::Zero(); }
  [[nodiscard]] Vec6 lambda2() const noexcept { return Vec6::Zero(); }
  [[nodiscard]] Vec6 lambda2_now() const noexcept { return Vec6::Zero(); }
  [[nodiscard]] bool has_surface() const noexcept { return false; }
  [[nodiscard]] bool has_gains() const noexcept { return false; }

 private:
  [[nodiscard]] static embedded::Params<double> pid_params(const ControllerParams& p) noexcept {
    embedded::Params<double> e = to_embedded(p);
    e.type = embedded::ControllerType::kPid;
    return e;
  }
  embedded::AxisLaws<double> law_;
};

}  // namespace quadtwist
