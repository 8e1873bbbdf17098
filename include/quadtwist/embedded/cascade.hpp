// quadtwist — the embeddable law's Fig. 2 cascade (docs/controller.md, docs/embedded.md):
// position loop → eq. (2) → command filter → attitude loop, with its reference, input and
// output types. Header-only, no heap, no exceptions, no C++ standard library
// (docs/embedded.md).
#pragma once

#include "quadtwist/embedded/attitude_command.hpp"
#include "quadtwist/embedded/axis_laws.hpp"
#include "quadtwist/embedded/params.hpp"
#include "quadtwist/embedded/scalar.hpp"

namespace quadtwist::embedded {

// ---- the Fig. 2 cascade (docs/controller.md, docs/model.md steps 2–4 and 7)
// --------------------------

/// The reference at one sample: P_d, Ṗ_d, P̈_d [m, m/s, m/s²] and ψ_d, ψ̇_d, ψ̈_d [rad, rad/s,
/// rad/s²] (docs/scenario-reference.md#trajectories).
template <class T>
struct Reference {
  T pos[3] = {}, vel[3] = {}, acc[3] = {};
  T psi = T(0), dpsi = T(0), ddpsi = T(0);
};

/// The plant input U of one sample (docs/conventions.md) and the position loop's force.
template <class T>
struct Command {
  T u1 = T(0);       ///< total thrust [N]
  T torque[3] = {};  ///< (u2, u3, u4) [N·m]
  T force[3] = {};   ///< floored (u_x, u_y, u_z) of the position loop [N]
};

/// What the law produces at one sample; a flight loop needs only input.u1 and input.torque.
template <class T>
struct Output {
  Command<T> input;
  T phi_raw = T(0);               ///< raw φ_d of eq. (2) [rad]
  T theta_raw = T(0);             ///< raw θ_d of eq. (2) [rad]
  T desired[kNumAxes] = {};       ///< (x_d, y_d, z_d, filtered φ_d, filtered θ_d, ψ_d)
  T desired_rate[kNumAxes] = {};  ///< their rates
  T s[kNumAxes] = {};             ///< sliding variables (zero for pid)
  T lambda1[kNumAxes] = {};       ///< gains in use (astsmc, stsmc)
  T lambda2[kNumAxes] = {};
};

/// The whole law: position loop → eq. (2) → command filter → attitude loop. The state is
/// fixed-size (no heap); `compute` then `advance` is one sample.
///
/// T is float or double, or a lane type holding one value of each of several flights, with P
/// its scalar (docs/embedded.md#lanes): every lane then flies the same gains (Params<P>) with its
/// own nominal model and thrust floor, and the reference (r) is shared; the laws that adapt L
/// (dual_layer, barrier) run on scalars only. Math is the policy of the law's transcendental
/// functions (scalar.hpp, docs/embedded.md#math): the target's libm by default, SLEEF on the
/// host (quadtwist/math/math.hpp).
template <class T, class P = T, class Math = BuiltinMath>
class Cascade {
 public:
  using M = Mask<T>;
  using Count = CountOf<T>;
  explicit Cascade(const Params<P>& p) noexcept
      : Cascade(p, model_of(p.model), T(p.thrust_floor)) {}
  /// Lanes: `model` and `thrust_floor` per lane instead of p.model and p.thrust_floor.
  Cascade(const Params<P>& p, const Vehicle<T>& model, T thrust_floor) noexcept
      : law_(p), filter_(p.command_filter), model_(model), thrust_floor_(thrust_floor) {}

  /// Back to the initial state (integrals, z, λ1, filter, events).
  void reset() noexcept {
    law_.reset();
    filter_.reset();
    events_ = {};
    guarded_ = false;
  }

  /// docs/model.md#discrete-time-execution steps 2–4 for the (measured) state x and the reference
  /// r. The types are Reference<T> and Output<T>, or any with the same members: `x[i]` (i < 12),
  /// `r.pos[j]`, `r.vel[j]`, `r.acc[j]`, `r.psi`, `r.dpsi`, `r.ddpsi`, and `out.input.u1`,
  /// `out.input.torque[j]`, `out.input.force[j]`, `out.phi_raw`, `out.theta_raw`,
  /// `out.desired[i]`, `out.desired_rate[i]`, `out.s[i]`, `out.lambda1[i]`, `out.lambda2[i]`
  /// (the host adapter passes the simulator's Eigen-based types this way, without copies).
  template <class State, class Ref, class Out>
  void compute(const State& x, const Ref& r, Out& out) noexcept {
    switch (law_.params().type) {
      case ControllerType::kAstsmc:
        return compute_as<ControllerType::kAstsmc>(x, r, out);
      case ControllerType::kStsmc:
        return compute_as<ControllerType::kStsmc>(x, r, out);
      case ControllerType::kSmc:
        return compute_as<ControllerType::kSmc>(x, r, out);
      case ControllerType::kPid:
        break;
    }
    compute_as<ControllerType::kPid>(x, r, out);
  }

  /// compute() for the controller type kType (= params().type): the per-axis laws of that
  /// type only, chosen once per sample instead of once per axis.
  template <ControllerType kType, class State, class Ref, class Out>
  void compute_as(const State& x, const Ref& r, Out& out) noexcept {
    const Params<P>& p = law_.params();
    const Vehicle<T>& m = model_;
    // Step 2 — position loop: u_p = m (P̈_d + (k_f/m) V − G + v), G = (0, 0, −g) (eqs. 10, 12).
    T u_p[3], e_p[3], de_p[3], v_p[3];
    for (int i = 0; i < 3; ++i) {
      e_p[i] = x[i] - r.pos[i];       // eq. (6)
      de_p[i] = x[6 + i] - r.vel[i];  // eq. (7)
    }
    law_.template axes_as<kType>(0, e_p, de_p, v_p);
    for (int i = 0; i < 3; ++i) {
      const T h = (m.drag / m.mass) * x[6 + i] + (i == 2 ? m.gravity : T(0));
      u_p[i] = m.mass * (r.acc[i] + h + v_p[i]);
    }
    // Step 3 — eq. (2) and the command filter (docs/controller.md#attitude-command).
    const Count guards_before = guard_count();
    // sin ψ_d, cos ψ_d of the same ψ_d (the same bits: the sign of a zero counts) are the
    // same values: computed again only when ψ_d changes.
    if (!(r.psi == psi_ && math::copysign(P(1), r.psi) == math::copysign(P(1), psi_))) {
      psi_ = r.psi;
      sin_psi_ = Math::sin(psi_);
      cos_psi_ = Math::cos(psi_);
    }
    const AttitudeCommand<T> cmd =
        attitude_command_sc<Math>(u_p, sin_psi_, cos_psi_, thrust_floor_, p.max_tilt, events_);
    guarded_ = guard_count() != guards_before;
    filter_.set_input(cmd.phi, cmd.theta);
    const T(&th_d)[2] = filter_.value();
    const T(&dth_d)[2] = filter_.rate();
    const T(&ddth_d)[2] = filter_.accel();
    // Step 4 — attitude loop: τ = J (Θ̈_d + J⁻¹(Ω × JΩ) + J⁻¹ k_r Ω + v) (eqs. 10, 12).
    const T w[3] = {x[9], x[10], x[11]};
    const T(&jd)[3] = m.inertia;
    const T jw[3] = {jd[0] * w[0], jd[1] * w[1], jd[2] * w[2]};
    const T gyro[3] = {w[1] * jw[2] - w[2] * jw[1], w[2] * jw[0] - w[0] * jw[2],
                       w[0] * jw[1] - w[1] * jw[0]};  // Ω × JΩ
    const T att_d[3] = {th_d[0], th_d[1], r.psi};
    const T datt_d[3] = {dth_d[0], dth_d[1], r.dpsi};
    const T ddatt_d[3] = {ddth_d[0], ddth_d[1], r.ddpsi};
    T e_a[3], de_a[3], v_a[3];
    for (int j = 0; j < 3; ++j) {
      e_a[j] = x[3 + j] - att_d[j];
      de_a[j] = x[9 + j] - datt_d[j];
    }
    law_.template axes_as<kType>(3, e_a, de_a, v_a);
    for (int j = 0; j < 3; ++j) {
      const T h = (gyro[j] + m.rot_drag * w[j]) / jd[j];
      out.input.torque[j] = jd[j] * (ddatt_d[j] + h + v_a[j]);
    }
    out.input.u1 = cmd.u1;
    for (int j = 0; j < 3; ++j) {
      out.input.force[j] = cmd.force[j];
      out.desired[j] = r.pos[j];
      out.desired_rate[j] = r.vel[j];
    }
    out.phi_raw = cmd.phi;
    out.theta_raw = cmd.theta;
    out.desired[3] = th_d[0];
    out.desired[4] = th_d[1];
    out.desired[5] = r.psi;
    out.desired_rate[3] = dth_d[0];
    out.desired_rate[4] = dth_d[1];
    out.desired_rate[5] = r.dpsi;
    for (int i = 0; i < kNumAxes; ++i) {
      out.s[i] = law_.s()[i];
      out.lambda1[i] = law_.lambda1()[i];
      out.lambda2[i] = law_.lambda2()[i];
    }
  }

  /// docs/model.md#discrete-time-execution step 7: forward-Euler update of every state with the
  /// values of the last `compute`. `saturated` is the caller's knowledge that U_k could not be
  /// delivered (its allocator's saturation); the law ORs its own eq. (2) guards of the sample. With
  /// anti_windup freeze a saturated sample leaves z (w), the adaptation states and the PID
  /// ∫e as they are (docs/controller.md#anti-windup).
  void advance(P ts, M saturated = M(false)) noexcept {
    M freeze = M(false);
    if (law_.params().anti_windup == AntiWindup::kFreeze) freeze = saturated || guarded_;
    law_.advance(ts, freeze);
    filter_.advance(ts);
  }

  /// Whether the thrust floor, the asin clamp or max_tilt engaged in the last `compute`.
  [[nodiscard]] M guarded() const noexcept { return guarded_; }

  [[nodiscard]] const EventCountsOf<Count>& events() const noexcept { return events_; }
  [[nodiscard]] const AxisLaws<T, P, Math>& law() const noexcept { return law_; }
  [[nodiscard]] const CommandFilter<T, P>& filter() const noexcept { return filter_; }
  [[nodiscard]] const Params<P>& params() const noexcept { return law_.params(); }

 private:
  static Vehicle<T> model_of(const Vehicle<P>& v) noexcept {
    Vehicle<T> m;
    m.mass = v.mass;
    m.drag = v.drag;
    m.rot_drag = v.rot_drag;
    for (int j = 0; j < 3; ++j) m.inertia[j] = v.inertia[j];
    m.gravity = v.gravity;
    return m;
  }
  [[nodiscard]] Count guard_count() const noexcept {
    return events_.thrust_floor + events_.asin_clamp + events_.max_tilt_phi +
           events_.max_tilt_theta;
  }
  AxisLaws<T, P, Math> law_;
  CommandFilter<T, P> filter_;
  Vehicle<T> model_;  ///< the nominal model in use (p.model, or one per lane)
  T thrust_floor_;    ///< [N] (p.thrust_floor, or one per lane)
  EventCountsOf<Count> events_;
  M guarded_ = M(false);
  // The last ψ_d and its sine and cosine (NaN: none yet).
  P psi_ = P(__builtin_nan("")), sin_psi_ = P(0), cos_psi_ = P(1);
};

}  // namespace quadtwist::embedded
