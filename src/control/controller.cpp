#include "quadtwist/control/controller.hpp"

namespace quadtwist {

std::string_view to_string(ControllerType t) noexcept {
  switch (t) {
    case ControllerType::kAstsmc: return "astsmc";
    case ControllerType::kStsmc: return "stsmc";
    case ControllerType::kSmc: return "smc";
    case ControllerType::kPid: return "pid";
  }
  return "?";
}

namespace {

/// Sliding-mode family (SPEC §4.1, §4.3–§4.5): surface (eq. 8), switching law, adaptation.
class SlidingLaw {
 public:
  explicit SlidingLaw(const ControllerParams& p) : p_(p) {
    for (int i = 0; i < kNumAxes; ++i) rate1_[i] = p.omega1[i] * std::sqrt(p.gamma1[i] / 2.0);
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
    a_[i] = surface_accel(e, de, p_.alpha1, p_.beta1[i], p_.beta2[i], p_.beta3[i]);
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
            rate = lambda1_[i] > p_.lambda1_min[i] ? rate1_[i] * sign(abs_s - p_.mu[i])
                                                   : p_.eta[i];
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
  Vec6 rate1_;
  Vec6 integral_, z_, a_, s_, lambda1_, lambda2_;
};

/// Cascade PID (SPEC §4.6): v = −Kp e − Kd ė − Ki ∫e; ∫e by forward Euler.
class PidLaw {
 public:
  explicit PidLaw(const ControllerParams& p) : p_(p) { reset(); }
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
  [[nodiscard]] Vec6 lambda1() const noexcept { return Vec6::Zero(); }
  [[nodiscard]] Vec6 lambda2() const noexcept { return Vec6::Zero(); }
  [[nodiscard]] Vec6 lambda2_now() const noexcept { return Vec6::Zero(); }
  [[nodiscard]] bool has_surface() const noexcept { return false; }
  [[nodiscard]] bool has_gains() const noexcept { return false; }

 private:
  ControllerParams p_;
  Vec6 integral_, e_;
};

/// The Fig. 2 cascade around a per-axis law (SPEC §4.1–§4.2, §5 steps 2–4 and 7).
template <class Law>
class CascadeController final : public Controller {
 public:
  explicit CascadeController(const ControllerParams& p)
      : p_(p), law_(p), filter_(p.command_filter) {}

  void reset() noexcept override {
    law_.reset();
    filter_.reset();
    events_ = {};
  }

  void compute(double /*t*/, const Vec12& x, const ReferenceSample& r,
               ControlOutput& out) noexcept override {
    const VehicleParams& m = p_.model;
    // Step 2 — position loop: u_p = m (P̈_d + (k_f/m) V − G + v), G = (0, 0, −g) (eq. 10, 12).
    Vec3 u_p;
    for (int i = 0; i < 3; ++i) {
      const double e = x[i] - r.pos[i];        // eq. (6)
      const double de = x[6 + i] - r.vel[i];   // eq. (7)
      const double v = law_.axis(i, e, de);
      const double h = (m.drag / m.mass) * x[6 + i] + (i == 2 ? m.gravity : 0.0);
      u_p[i] = m.mass * (r.acc[i] + h + v);
    }
    // Step 3 — eq. (2) and the command filter (SPEC §4.2).
    const AttitudeCommand cmd = attitude_command(u_p, r.psi, p_.thrust_floor, p_.max_tilt, events_);
    filter_.set_input(Vec2(cmd.phi, cmd.theta));
    const Vec2& th_d = filter_.value();
    const Vec2& dth_d = filter_.rate();
    const Vec2& ddth_d = filter_.accel();
    // Step 4 — attitude loop: τ = J (Θ̈_d + J⁻¹(Ω × JΩ) + J⁻¹ k_r Ω + v) (eq. 10, 12).
    const Vec3 omega = x.segment<3>(9);
    const Vec3& jd = m.inertia;
    const Vec3 gyro = omega.cross(Vec3(jd[0] * omega[0], jd[1] * omega[1], jd[2] * omega[2]));
    const double att_d[3] = {th_d[0], th_d[1], r.psi};
    const double datt_d[3] = {dth_d[0], dth_d[1], r.dpsi};
    const double ddatt_d[3] = {ddth_d[0], ddth_d[1], r.ddpsi};
    Vec3 tau;
    for (int j = 0; j < 3; ++j) {
      const int i = 3 + j;
      const double e = x[i] - att_d[j];
      const double de = x[6 + i] - datt_d[j];
      const double v = law_.axis(i, e, de);
      const double h = (gyro[j] + m.rot_drag * omega[j]) / jd[j];
      tau[j] = jd[j] * (ddatt_d[j] + h + v);
    }
    out.input.u1 = cmd.u1;
    out.input.torque = tau;
    out.input.force = cmd.force;
    out.phi_raw = cmd.phi;
    out.theta_raw = cmd.theta;
    out.desired << r.pos, th_d[0], th_d[1], r.psi;
    out.desired_rate << r.vel, dth_d[0], dth_d[1], r.dpsi;
    out.s = law_.s();
    out.lambda1 = law_.lambda1();
    out.lambda2 = law_.lambda2();
  }

  void advance(double ts) noexcept override {
    law_.advance(ts);
    filter_.advance(ts);
  }
  [[nodiscard]] const EventCounts& events() const noexcept override { return events_; }
  [[nodiscard]] Vec6 lambda1() const noexcept override { return law_.lambda1(); }
  [[nodiscard]] Vec6 lambda2() const noexcept override { return law_.lambda2_now(); }
  [[nodiscard]] bool has_surface() const noexcept override { return law_.has_surface(); }
  [[nodiscard]] bool has_gains() const noexcept override { return law_.has_gains(); }

 private:
  ControllerParams p_;
  Law law_;
  CommandFilter filter_;
  EventCounts events_;
};

}  // namespace

std::unique_ptr<Controller> make_controller(const ControllerParams& p) {
  if (p.type == ControllerType::kPid) return std::make_unique<CascadeController<PidLaw>>(p);
  return std::make_unique<CascadeController<SlidingLaw>>(p);
}

}  // namespace quadtwist
