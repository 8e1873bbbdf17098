// quadtwist — the per-axis control laws of the cascade (SPEC §4.1, §4.3–§4.6).
//
// A law maps the axis error (e, ė) to an acceleration v (u_i = M_i (q̈_d,i + h_i + v_i),
// see controller.hpp) and keeps its own state, advanced by forward Euler in `advance`
// (SPEC §5 step 7). Both laws are plain value types: no allocation, no exceptions.
#pragma once

#include "quadtwist/control/controller.hpp"

namespace quadtwist {

/// Sliding-mode family (SPEC §4.1, §4.3–§4.5): surface (eq. 8), switching law, adaptation.
class SlidingLaw {
 public:
  explicit SlidingLaw(const ControllerParams& p) noexcept : p_(p) {
    for (int i = 0; i < kNumAxes; ++i) rate1_[i] = p.omega1[i] * std::sqrt(p.gamma1[i] / 2.0);
    alpha2_ = 2.0 * p.alpha1 / (1.0 + p.alpha1);  // eq. (9)
    reset();
  }
  void reset() noexcept {
    integral_.setZero();
    z_.setZero();
    a_.setZero();
    s_.setZero();
    lambda1_ = p_.type == ControllerType::kStsmc ? p_.lambda1 : p_.lambda1_init;
    for (int i = 0; i < kNumAxes; ++i) lambda2_[i] = current_lambda2(i);
  }
  /// v_i = −A_i + u_sw,i / M_i at the current sample; caches A, s, λ2 for `advance`.
  double axis(int i, double e, double de) noexcept {
    a_[i] = surface_accel(e, de, p_.alpha1, alpha2_, p_.beta1[i], p_.beta2[i], p_.beta3[i]);
    const double s = de + integral_[i];  // eq. (8): s = ė + ∫A dt
    s_[i] = s;
    double sw = 0.0;
    switch (p_.type) {
      case ControllerType::kAstsmc:
        lambda2_[i] = current_lambda2(i);
        sw = p_.switching_form == SwitchingForm::kIntegral
                 ? -lambda1_[i] * sig_half(s) + z_[i]                 // SPEC §4.3 (default)
                 : -lambda1_[i] * sig_half(s) - lambda2_[i] * z_[i];  // literal eq. (11), z ≡ w
        break;
      case ControllerType::kStsmc:
        sw = -lambda1_[i] * sig_half(s) + z_[i];  // SPEC §4.4
        break;
      case ControllerType::kSmc: {
        const double phi = p_.boundary_layer[i];
        sw = phi > 0.0 ? -p_.k[i] * sat(s / phi) : -p_.k[i] * sign(s);  // SPEC §4.5
        break;
      }
      case ControllerType::kPid:
        break;
    }
    return -a_[i] + sw;
  }
  /// SPEC §5 step 7: I += Ts·A, z += −Ts·λ2·sign(s) (or w += Ts·sign(s)), λ1 += Ts·λ̇1.
  void advance(double ts) noexcept {
    for (int i = 0; i < kNumAxes; ++i) {
      integral_[i] += ts * a_[i];
      const double sg = sign(s_[i]);
      switch (p_.type) {
        case ControllerType::kAstsmc: {
          if (p_.switching_form == SwitchingForm::kIntegral) {
            z_[i] += -ts * lambda2_[i] * sg;
          } else {
            z_[i] += ts * sg;
          }
          double rate;
          const double abs_s = std::abs(s_[i]);
          if (p_.adaptation == Adaptation::kPaper) {
            rate = abs_s > p_.mu[i] ? rate1_[i] : 0.0;  // eq. (13), dead band μ (SPEC §4.3)
          } else {
            // Shtessel, Taleb, Plestan (2012): λ̇1 = ω1√(γ1/2) sign(|s| − μ) while
            // λ1 > λ1_min, else η (SPEC §4.3).
            rate = lambda1_[i] > p_.lambda1_min[i] ? rate1_[i] * sign(abs_s - p_.mu[i]) : p_.eta[i];
          }
          lambda1_[i] += ts * rate;
          break;
        }
        case ControllerType::kStsmc:
          z_[i] += -ts * lambda2_[i] * sg;
          break;
        default:
          break;
      }
    }
  }
  [[nodiscard]] const Vec6& s() const noexcept { return s_; }
  [[nodiscard]] const Vec6& surface_integral() const noexcept { return integral_; }  ///< I
  [[nodiscard]] const Vec6& z() const noexcept { return z_; }  ///< z (integral form) or w (literal)
  [[nodiscard]] const Vec6& lambda1() const noexcept { return lambda1_; }
  [[nodiscard]] const Vec6& lambda2() const noexcept { return lambda2_; }
  [[nodiscard]] Vec6 lambda2_now() const noexcept {
    Vec6 l;
    for (int i = 0; i < kNumAxes; ++i) l[i] = current_lambda2(i);
    return l;
  }
  [[nodiscard]] bool has_surface() const noexcept { return true; }
  [[nodiscard]] bool has_gains() const noexcept {
    return p_.type == ControllerType::kAstsmc || p_.type == ControllerType::kStsmc;
  }

 private:
  [[nodiscard]] double current_lambda2(int i) const noexcept {
    return p_.type == ControllerType::kStsmc ? p_.lambda2[i]
                                             : lambda2_of(lambda1_[i], p_.chi[i], p_.epsilon[i]);
  }
  ControllerParams p_;
  double alpha2_ = 0.0;
  Vec6 rate1_;
  Vec6 integral_, z_, a_, s_, lambda1_, lambda2_;
};

/// Cascade PID (SPEC §4.6): v = −Kp e − Kd ė − Ki ∫e; ∫e by forward Euler.
class PidLaw {
 public:
  explicit PidLaw(const ControllerParams& p) noexcept : p_(p) { reset(); }
  void reset() noexcept {
    integral_.setZero();
    e_.setZero();
  }
  double axis(int i, double e, double de) noexcept {
    e_[i] = e;
    return -p_.kp[i] * e - p_.kd[i] * de - p_.ki[i] * integral_[i];
  }
  void advance(double ts) noexcept { integral_ += ts * e_; }
  [[nodiscard]] Vec6 s() const noexcept { return Vec6::Zero(); }
  [[nodiscard]] const Vec6& error_integral() const noexcept { return integral_; }  ///< ∫e
  [[nodiscard]] Vec6 lambda1() const noexcept { return Vec6::Zero(); }
  [[nodiscard]] Vec6 lambda2() const noexcept { return Vec6::Zero(); }
  [[nodiscard]] Vec6 lambda2_now() const noexcept { return Vec6::Zero(); }
  [[nodiscard]] bool has_surface() const noexcept { return false; }
  [[nodiscard]] bool has_gains() const noexcept { return false; }

 private:
  ControllerParams p_;
  Vec6 integral_, e_;
};

}  // namespace quadtwist
