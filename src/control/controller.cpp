#include "quadtwist/control/controller.hpp"

#include "quadtwist/control/laws.hpp"

namespace quadtwist {

std::string_view to_string(ControllerType t) noexcept {
  switch (t) {
    case ControllerType::kAstsmc:
      return "astsmc";
    case ControllerType::kStsmc:
      return "stsmc";
    case ControllerType::kSmc:
      return "smc";
    case ControllerType::kPid:
      return "pid";
  }
  return "?";
}

namespace {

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
      const double e = x[i] - r.pos[i];       // eq. (6)
      const double de = x[6 + i] - r.vel[i];  // eq. (7)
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
