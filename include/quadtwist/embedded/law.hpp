// quadtwist — the embeddable control law: one source for the simulator (double) and a
// flight computer (float). docs/embedded.md.
//
// Everything the cascade of the paper's Fig. 2 computes lives here, templated on the scalar
// type T: the sliding surface (eqs. 8–9), the equivalent control (eq. 10), the switching
// laws of astsmc / stsmc / smc and the cascade PID (docs/controller.md), the gain adaptation
// (eq. 13, the Shtessel law, and the dual-layer and barrier laws of adaptation.hpp), the
// anti-windup freeze (docs/controller.md#anti-windup), eq. (2) with its floor, clamp, tilt limit
// and event counts (docs/controller.md#attitude-command), and the second-order command filter
// (docs/controller.md#attitude-command). The host-side `quadtwist::Controller`
// (control/controller.hpp) is a thin adapter that copies Eigen vectors in and out of the plain
// arrays used here.
//
// Constraints (docs/embedded.md): header-only; no heap, no exceptions, no RTTI, no I/O; no
// dependency but <stdint.h> and the compiler's math builtins (they lower to libm: sqrt,
// pow, sin, cos, asin, atan), so it builds with arm-none-eabi-g++ and newlib without a C++
// standard library; every array has a size known at compile time.
//
// Floating point: the double instantiation performs the same operations in the same order
// as the simulator always has (its results are bit-identical to the pre-docs/embedded.md code).
// Compile with -ffp-contract=off (GCC contracts a·b + c into an FMA by default in C++ where
// the target has one, e.g. Cortex-M4F) to get the same float results on every target, up to
// the last-ulp differences of the libm transcendental functions.
//
// Use (one sample, docs/model.md#discrete-time-execution steps 2–4 and 7):
//   quadtwist::embedded::Cascade<float> law(params);   // once
//   law.compute(x, ref, out);                          // every Ts: x, setpoint → out
//   apply(out.input.u1, out.input.torque);             // thrust [N], torques [N·m]
//   law.advance(ts, allocator_saturated);              // forward-Euler state update
#pragma once

#include "quadtwist/embedded/adaptation.hpp"
#include "quadtwist/embedded/scalar.hpp"

namespace quadtwist::embedded {

// ---- parameters ------------------------------------------------------------------------
enum class ControllerType : uint8_t { kAstsmc, kStsmc, kSmc, kPid };  ///< docs/controller.md
/// The gain law of astsmc (docs/controller.md): eq. (13), its dead-band fix, and the two
/// laws that adapt the integral gain (adaptation.hpp).
enum class Adaptation : uint8_t { kPaper, kShtessel, kDualLayer, kBarrier };
enum class SwitchingForm : uint8_t { kIntegral, kLiteral };  ///< docs/controller.md#astsmc
/// docs/controller.md#anti-windup: `kFreeze` holds z (or w), every adaptation state and the
/// PID ∫e over a saturated sample.
enum class AntiWindup : uint8_t { kNone, kFreeze };

/// The controller's nominal vehicle model (docs/model.md#equations-of-motion,
/// docs/controller.md#sliding-surface). Units: kg, N·s/m, N·m·s/rad, kg·m², m/s².
template <class T>
struct Vehicle {
  T mass = T(1.0);
  T drag = T(0.02);                                        ///< k_f
  T rot_drag = T(0.02);                                    ///< k_r
  T inertia[3] = {T(0.005445), T(0.005445), T(0.010890)};  ///< (I_x, I_y, I_z)
  T gravity = T(9.81);
};

/// Second-order command filter of φ_d, θ_d (docs/controller.md#attitude-command).
template <class T>
struct CommandFilterParams {
  T omega_n = T(50.0);  ///< ωn [rad/s]
  T zeta = T(1.0);      ///< ζ [-]
};

/// Every parameter of the law (docs/controller.md, docs/scenario-reference.md); per-axis arrays in
/// the order (x, y, z, φ, θ, ψ). The defaults are the paper's (docs/controller.md#astsmc) and the
/// project's (docs/controller.md).
template <class T>
struct Params {
  ControllerType type = ControllerType::kAstsmc;
  Vehicle<T> model;
  // Surface (eqs. 8–9): astsmc, stsmc, smc.
  T alpha1 = T(0.5);
  T beta1[kNumAxes] = {T(1), T(1), T(1), T(10), T(10), T(10)};
  T beta2[kNumAxes] = {T(2), T(2), T(2), T(20), T(20), T(20)};
  T beta3[kNumAxes] = {T(1), T(1), T(1), T(100), T(100), T(100)};
  // astsmc (docs/controller.md#astsmc).
  T omega1[kNumAxes] = {T(5), T(5), T(5), T(10), T(10), T(5)};
  T gamma1[kNumAxes] = {T(2), T(2), T(2), T(2), T(2), T(2)};
  T chi[kNumAxes] = {T(1), T(1), T(1), T(1), T(1), T(1)};
  T epsilon[kNumAxes] = {T(5), T(5), T(5), T(5), T(5), T(5)};
  T lambda1_init[kNumAxes] = {};
  T mu[kNumAxes] = {};  ///< dead band μ [units of s]
  Adaptation adaptation = Adaptation::kPaper;
  T lambda1_min[kNumAxes] = {T(0.01), T(0.01), T(0.01), T(0.01), T(0.01), T(0.01)};
  T eta[kNumAxes] = {T(0.1), T(0.1), T(0.1), T(0.1), T(0.1), T(0.1)};
  SwitchingForm switching_form = SwitchingForm::kIntegral;
  DualLayerParams<T> dual_layer;  ///< adaptation kDualLayer
  BarrierParams<T> barrier;       ///< adaptation kBarrier
  // stsmc (docs/controller.md#stsmc).
  T lambda1[kNumAxes] = {T(2), T(2), T(2), T(10), T(10), T(10)};
  T lambda2[kNumAxes] = {T(1), T(1), T(1), T(20), T(20), T(20)};
  // smc (docs/controller.md#smc).
  T k[kNumAxes] = {T(2), T(2), T(2), T(2), T(2), T(2)};
  T boundary_layer[kNumAxes] = {};  ///< Φ; 0 = pure sign
  // pid (docs/controller.md#pid).
  T kp[kNumAxes] = {T(6), T(6), T(6), T(100), T(100), T(100)};
  T ki[kNumAxes] = {T(2), T(2), T(2), T(0), T(0), T(0)};
  T kd[kNumAxes] = {T(4), T(4), T(4), T(20), T(20), T(20)};
  // Attitude command (docs/controller.md#attitude-command).
  CommandFilterParams<T> command_filter;
  T thrust_floor = T(0.1 * 1.0 * 9.81);        ///< [N], 0.1·m·g of the nominal model
  T max_tilt = T(0);                           ///< [rad]; ≤ 0 or infinite = none
  AntiWindup anti_windup = AntiWindup::kNone;  ///< every controller type
};

/// The same parameters in another scalar type (e.g. the simulator's double → float).
template <class To, class From>
[[nodiscard]] constexpr Params<To> convert(const Params<From>& f) noexcept {
  Params<To> t;
  t.type = f.type;
  t.model.mass = static_cast<To>(f.model.mass);
  t.model.drag = static_cast<To>(f.model.drag);
  t.model.rot_drag = static_cast<To>(f.model.rot_drag);
  t.model.gravity = static_cast<To>(f.model.gravity);
  for (int j = 0; j < 3; ++j) t.model.inertia[j] = static_cast<To>(f.model.inertia[j]);
  t.alpha1 = static_cast<To>(f.alpha1);
  t.adaptation = f.adaptation;
  t.switching_form = f.switching_form;
  t.anti_windup = f.anti_windup;
  t.dual_layer.alpha = static_cast<To>(f.dual_layer.alpha);
  t.dual_layer.tau = static_cast<To>(f.dual_layer.tau);
  for (int i = 0; i < kNumAxes; ++i) {
    t.beta1[i] = static_cast<To>(f.beta1[i]);
    t.beta2[i] = static_cast<To>(f.beta2[i]);
    t.beta3[i] = static_cast<To>(f.beta3[i]);
    t.omega1[i] = static_cast<To>(f.omega1[i]);
    t.gamma1[i] = static_cast<To>(f.gamma1[i]);
    t.chi[i] = static_cast<To>(f.chi[i]);
    t.epsilon[i] = static_cast<To>(f.epsilon[i]);
    t.lambda1_init[i] = static_cast<To>(f.lambda1_init[i]);
    t.mu[i] = static_cast<To>(f.mu[i]);
    t.lambda1_min[i] = static_cast<To>(f.lambda1_min[i]);
    t.eta[i] = static_cast<To>(f.eta[i]);
    t.lambda1[i] = static_cast<To>(f.lambda1[i]);
    t.lambda2[i] = static_cast<To>(f.lambda2[i]);
    t.k[i] = static_cast<To>(f.k[i]);
    t.boundary_layer[i] = static_cast<To>(f.boundary_layer[i]);
    t.kp[i] = static_cast<To>(f.kp[i]);
    t.ki[i] = static_cast<To>(f.ki[i]);
    t.kd[i] = static_cast<To>(f.kd[i]);
    t.dual_layer.a0[i] = static_cast<To>(f.dual_layer.a0[i]);
    t.dual_layer.l_init[i] = static_cast<To>(f.dual_layer.l_init[i]);
    t.dual_layer.margin[i] = static_cast<To>(f.dual_layer.margin[i]);
    t.dual_layer.r0[i] = static_cast<To>(f.dual_layer.r0[i]);
    t.dual_layer.gamma[i] = static_cast<To>(f.dual_layer.gamma[i]);
    t.dual_layer.l_min[i] = static_cast<To>(f.dual_layer.l_min[i]);
    t.dual_layer.l_max[i] = static_cast<To>(f.dual_layer.l_max[i]);
    t.dual_layer.r_max[i] = static_cast<To>(f.dual_layer.r_max[i]);
    t.barrier.a0[i] = static_cast<To>(f.barrier.a0[i]);
    t.barrier.l_init[i] = static_cast<To>(f.barrier.l_init[i]);
    t.barrier.width[i] = static_cast<To>(f.barrier.width[i]);
    t.barrier.l_floor[i] = static_cast<To>(f.barrier.l_floor[i]);
    t.barrier.k_reach[i] = static_cast<To>(f.barrier.k_reach[i]);
    t.barrier.l_max[i] = static_cast<To>(f.barrier.l_max[i]);
  }
  t.command_filter.omega_n = static_cast<To>(f.command_filter.omega_n);
  t.command_filter.zeta = static_cast<To>(f.command_filter.zeta);
  t.thrust_floor = static_cast<To>(f.thrust_floor);
  t.max_tilt = static_cast<To>(f.max_tilt);
  return t;
}

// ---- eq. (2): position command → attitude command (docs/controller.md#attitude-command)
// -------------------------

/// How often eq. (2) had to be guarded (docs/controller.md#attitude-command,
/// docs/metrics.md#outputs-of-a-run): one count per sample and event.
struct EventCounts {
  int64_t thrust_floor = 0;    ///< u_z floored
  int64_t asin_clamp = 0;      ///< |asin argument| > 1 clamped
  int64_t max_tilt_phi = 0;    ///< |φ_d| limited by max_tilt
  int64_t max_tilt_theta = 0;  ///< |θ_d| limited by max_tilt
};

template <class T>
struct AttitudeCommand {
  T force[3] = {};  ///< (u_x, u_y, u_z) after the floor [N]
  T u1 = T(0);      ///< total thrust [N]
  T phi = T(0);     ///< raw φ_d [rad]
  T theta = T(0);   ///< raw θ_d [rad]
};

/// Eq. (2) with the floor, the asin clamp and the optional tilt limit
/// (docs/controller.md#attitude-command):
///   u_z ← max(u_z, thrust_floor),  u1 = ‖u_p‖,
///   φ_d = asin(clamp((u_x sin ψ_d − u_y cos ψ_d)/u1, −1, 1)),
///   θ_d = atan((u_x cos ψ_d + u_y sin ψ_d)/u_z),  |φ_d|, |θ_d| ≤ max_tilt if max_tilt > 0.
/// Counts every guard that fired into `ev`.
template <class T>
[[nodiscard]] inline AttitudeCommand<T> attitude_command_sc(const T (&u_p)[3], T sp, T cp,
                                                            T thrust_floor, T max_tilt,
                                                            EventCounts& ev) noexcept;
template <class T>
[[nodiscard]] inline AttitudeCommand<T> attitude_command(const T (&u_p)[3], T psi_d, T thrust_floor,
                                                         T max_tilt, EventCounts& ev) noexcept {
  return attitude_command_sc(u_p, math::sin(psi_d), math::cos(psi_d), thrust_floor, max_tilt, ev);
}

/// attitude_command with sin ψ_d, cos ψ_d given (the cascade keeps them while ψ_d stays).
template <class T>
[[nodiscard]] inline AttitudeCommand<T> attitude_command_sc(const T (&u_p)[3], T sp, T cp,
                                                            T thrust_floor, T max_tilt,
                                                            EventCounts& ev) noexcept {
  AttitudeCommand<T> c;
  c.force[0] = u_p[0];
  c.force[1] = u_p[1];
  c.force[2] = u_p[2];
  if (c.force[2] <
      thrust_floor) {  // docs/controller.md#attitude-command [decision]: floor u_z before eq. (2)
    c.force[2] = thrust_floor;
    ++ev.thrust_floor;
  }
  const T ux = c.force[0], uy = c.force[1], uz = c.force[2];
  c.u1 = math::sqrt((ux * ux + uy * uy) + uz * uz);
  T arg = (ux * sp - uy * cp) / c.u1;
  if (arg > T(1) || arg < T(-1)) {
    arg = arg > T(1) ? T(1) : T(-1);
    ++ev.asin_clamp;
  }
  c.phi = math::asin(arg);
  c.theta = math::atan((ux * cp + uy * sp) / uz);
  if (max_tilt > T(0) && math::isfinite(max_tilt)) {
    if (math::abs(c.phi) > max_tilt) {
      c.phi = math::copysign(max_tilt, c.phi);
      ++ev.max_tilt_phi;
    }
    if (math::abs(c.theta) > max_tilt) {
      c.theta = math::copysign(max_tilt, c.theta);
      ++ev.max_tilt_theta;
    }
  }
  return c;
}

// ---- command filter (docs/controller.md#attitude-command)
// --------------------------------------------------------

/// Two second-order filters (φ, θ channels), state (p, q): Θ_d = p, Θ̇_d = q,
/// Θ̈_d = ωn²(r − p) − 2ζωn q, p(0) = r(0), q(0) = 0; forward Euler
/// (docs/model.md#discrete-time-execution step 7).
template <class T>
class CommandFilter {
 public:
  explicit CommandFilter(const CommandFilterParams<T>& p = {}) noexcept : p_(p) {}
  void reset() noexcept { initialized_ = false; }
  /// Sets the input r at the current sample; on the first call p = r, q = 0.
  void set_input(T r0, T r1) noexcept {
    const T r[2] = {r0, r1};
    if (!initialized_) {
      pos_[0] = r0;
      pos_[1] = r1;
      vel_[0] = vel_[1] = T(0);
      initialized_ = true;
    }
    const T wn2 = p_.omega_n * p_.omega_n;
    const T damp = T(2) * p_.zeta * p_.omega_n;
    for (int c = 0; c < 2; ++c) acc_[c] = wn2 * (r[c] - pos_[c]) - damp * vel_[c];
  }
  [[nodiscard]] const T (&value() const noexcept)[2] { return pos_; }  ///< Θ_d
  [[nodiscard]] const T (&rate() const noexcept)[2] { return vel_; }   ///< Θ̇_d
  [[nodiscard]] const T (&accel() const noexcept)[2] { return acc_; }  ///< Θ̈_d
  /// (p, q) += Ts (q, q̇).
  void advance(T ts) noexcept {
    for (int c = 0; c < 2; ++c) {
      pos_[c] += ts * vel_[c];
      vel_[c] += ts * acc_[c];
    }
  }

 private:
  CommandFilterParams<T> p_;
  T pos_[2] = {}, vel_[2] = {}, acc_[2] = {};
  bool initialized_ = false;
};

// ---- per-axis laws (docs/controller.md) ----------------------------------------------

/// The per-axis law of every controller type. `axis(i, e, ė)` returns the acceleration v_i
/// of u_i = M_i (q̈_d,i + h_i + v_i) and caches what `advance` needs:
///   sliding family: v = −A(e, ė) + u_sw/M, s = ė + I, İ = A (eqs. 8–9), with
///     astsmc  u_sw/M = −λ1 sig(s)^½ + z, ż = −λ2 sign(s)   (integral form,
///     docs/controller.md#astsmc)
///             u_sw/M = −λ1 sig(s)^½ − λ2 w, ẇ = sign(s)    (literal form)
///             λ̇1 = ω1√(γ1/2) while |s| > μ, else 0 (eq. 13), or the Shtessel law;
///             λ2 = χ + ε²/4 + λ1 ε/4
///     stsmc   u_sw/M = −λ1 sig(s)^½ + z, ż = −λ2 sign(s), constant gains
///     (docs/controller.md#stsmc) smc     u_sw/M = −k sign(s), or −k sat(s/Φ) with Φ > 0
///     (docs/controller.md#smc)
///   pid:      v = −Kp e − Kd ė − Ki ∫e (docs/controller.md#pid), no surface, no gains.
template <class T>
class AxisLaws {
 public:
  explicit AxisLaws(const Params<T>& p) noexcept : p_(p) {
    for (int i = 0; i < kNumAxes; ++i) rate1_[i] = p.omega1[i] * math::sqrt(p.gamma1[i] / T(2));
    alpha2_ = alpha2_of(p.alpha1);  // eq. (9)
    reset();
  }
  void reset() noexcept {
    const bool pid = p_.type == ControllerType::kPid;
    for (int i = 0; i < kNumAxes; ++i) {
      integral_[i] = z_[i] = a_[i] = s_[i] = T(0);
      dual_[i] = {p_.dual_layer.l_init[i], T(0), T(0)};
      barrier_[i] = {p_.barrier.l_init[i], false};
      lk_[i] = adaptation_l_init(i);
      lambda1_[i] = pid                                 ? T(0)
                    : p_.type == ControllerType::kStsmc ? p_.lambda1[i]
                    : adapts_l()                        ? adaptation_a0(i) * math::sqrt(lk_[i])
                                                        : p_.lambda1_init[i];
      lambda2_[i] = pid ? T(0) : current_lambda2(i);
    }
  }
  /// v_i at the current sample (i in 0…5, the axis order of docs/conventions.md).
  T axis(int i, T e, T de) noexcept {
    switch (p_.type) {
      case ControllerType::kAstsmc:
        return axis_as<ControllerType::kAstsmc>(i, e, de);
      case ControllerType::kStsmc:
        return axis_as<ControllerType::kStsmc>(i, e, de);
      case ControllerType::kSmc:
        return axis_as<ControllerType::kSmc>(i, e, de);
      case ControllerType::kPid:
        break;
    }
    return axis_as<ControllerType::kPid>(i, e, de);
  }
  /// axis() for the controller type kType (= params().type), the type fixed at compile time.
  template <ControllerType kType>
  T axis_as(int i, T e, T de) noexcept {
    if constexpr (kType == ControllerType::kPid) {
      a_[i] = e;  // the integrand of ∫e
      return -p_.kp[i] * e - p_.kd[i] * de - p_.ki[i] * integral_[i];
    }
    a_[i] = surface_accel(e, de, p_.alpha1, alpha2_, p_.beta1[i], p_.beta2[i], p_.beta3[i]);
    const T s = de + integral_[i];  // eq. (8): s = ė + ∫A dt
    s_[i] = s;
    T sw = T(0);
    switch (kType) {
      case ControllerType::kAstsmc:
        if (adapts_l()) {
          // λ2 = L_k, λ1 = a0 √L_k (docs/controller.md#dual-layer, #barrier); integral form.
          const T l = p_.adaptation == Adaptation::kDualLayer
                          ? dual_[i].l
                          : barrier_gain(p_.barrier, i, s, barrier_[i]);
          lk_[i] = l;
          lambda1_[i] = adaptation_a0(i) * math::sqrt(l);
          lambda2_[i] = l;
          sw = -lambda1_[i] * sig_half(s) + z_[i];
          break;
        }
        lambda2_[i] = current_lambda2(i);
        sw = p_.switching_form == SwitchingForm::kIntegral
                 ? -lambda1_[i] * sig_half(s) + z_[i]  // docs/controller.md#astsmc (default)
                 : -lambda1_[i] * sig_half(s) - lambda2_[i] * z_[i];  // literal eq. (11), z ≡ w
        break;
      case ControllerType::kStsmc:
        sw = -lambda1_[i] * sig_half(s) + z_[i];  // docs/controller.md#stsmc
        break;
      case ControllerType::kSmc: {
        const T phi = p_.boundary_layer[i];
        sw = phi > T(0) ? -p_.k[i] * sat(s / phi) : -p_.k[i] * sign(s);  // docs/controller.md#smc
        break;
      }
      case ControllerType::kPid:
        break;
    }
    return -a_[i] + sw;
  }
  /// docs/model.md#discrete-time-execution step 7: I += Ts·A (pid: ∫e += Ts·e), z += −Ts·λ2·sign(s)
  /// (or w += Ts·sign(s)), λ1 += Ts·λ̇1, or the L laws' updates (adaptation.hpp). With `freeze` (a
  /// saturated sample under anti-windup freeze, docs/controller.md#anti-windup) z (w), every
  /// adaptation state and the PID ∫e stay; I advances; the barrier's phase test still runs.
  void advance(T ts, bool freeze = false) noexcept {
    switch (p_.type) {
      case ControllerType::kAstsmc:
        return advance_as<ControllerType::kAstsmc>(ts, freeze);
      case ControllerType::kStsmc:
        return advance_as<ControllerType::kStsmc>(ts, freeze);
      case ControllerType::kSmc:
        return advance_as<ControllerType::kSmc>(ts, freeze);
      case ControllerType::kPid:
        break;
    }
    advance_as<ControllerType::kPid>(ts, freeze);
  }
  /// advance() for the controller type kType (= params().type).
  template <ControllerType kType>
  void advance_as(T ts, bool freeze) noexcept {
    if constexpr (kType == ControllerType::kPid) {
      if (freeze) return;
      for (int i = 0; i < kNumAxes; ++i) integral_[i] += ts * a_[i];
      return;
    }
    for (int i = 0; i < kNumAxes; ++i) {
      integral_[i] += ts * a_[i];
      const T sg = sign(s_[i]);
      switch (kType) {
        case ControllerType::kAstsmc: {
          if (adapts_l()) {
            if (!freeze) z_[i] += -ts * lambda2_[i] * sg;  // z ← z − Ts L_k sign(s_k)
            if (p_.adaptation == Adaptation::kDualLayer) {
              if (!freeze) dual_layer_advance(p_.dual_layer, i, s_[i], ts, dual_[i]);
            } else {
              barrier_advance(p_.barrier, i, s_[i], ts, !freeze, barrier_[i]);
            }
            break;
          }
          if (freeze) break;
          if (p_.switching_form == SwitchingForm::kIntegral) {
            z_[i] += -ts * lambda2_[i] * sg;
          } else {
            z_[i] += ts * sg;
          }
          T rate;
          const T abs_s = math::abs(s_[i]);
          if (p_.adaptation == Adaptation::kPaper) {
            rate = abs_s > p_.mu[i] ? rate1_[i]
                                    : T(0);  // eq. (13), dead band μ (docs/controller.md#astsmc)
          } else {
            // Shtessel, Taleb, Plestan (2012): λ̇1 = ω1√(γ1/2) sign(|s| − μ) while
            // λ1 > λ1_min, else η (docs/controller.md#astsmc).
            rate = lambda1_[i] > p_.lambda1_min[i] ? rate1_[i] * sign(abs_s - p_.mu[i]) : p_.eta[i];
          }
          lambda1_[i] += ts * rate;
          break;
        }
        case ControllerType::kStsmc:
          if (!freeze) z_[i] += -ts * lambda2_[i] * sg;
          break;
        default:
          break;
      }
    }
  }
  [[nodiscard]] const Params<T>& params() const noexcept { return p_; }
  [[nodiscard]] const T (&s() const noexcept)[kNumAxes] { return s_; }  ///< zero for pid
  /// I of eq. (8) (sliding family) or ∫e (pid).
  [[nodiscard]] const T (&integral() const noexcept)[kNumAxes] { return integral_; }
  /// z (integral form) or w (literal form).
  [[nodiscard]] const T (&z() const noexcept)[kNumAxes] { return z_; }
  [[nodiscard]] const T (&lambda1() const noexcept)[kNumAxes] { return lambda1_; }
  /// λ2 in use at the last `axis` call.
  [[nodiscard]] const T (&lambda2() const noexcept)[kNumAxes] { return lambda2_; }
  /// λ1 after the last `advance` (the summary's final gain): the state λ1, or a0 √L with
  /// the L of `lambda2_now`.
  [[nodiscard]] T lambda1_now(int i) const noexcept {
    if (p_.type == ControllerType::kPid) return T(0);
    return adapts_l() ? adaptation_a0(i) * math::sqrt(l_now(i)) : lambda1_[i];
  }
  /// λ2 of the current λ1 (after the last `advance`); for the L laws L_N, except on a
  /// barrier axis past its reaching phase, whose L depends on s at a sample not yet taken:
  /// there the L of the last sample.
  [[nodiscard]] T lambda2_now(int i) const noexcept {
    return p_.type == ControllerType::kPid ? T(0) : current_lambda2(i);
  }
  /// Whether λ2 = L, λ1 = a0 √L are adapted (astsmc with dual_layer or barrier).
  [[nodiscard]] bool adapts_l() const noexcept {
    return p_.type == ControllerType::kAstsmc &&
           (p_.adaptation == Adaptation::kDualLayer || p_.adaptation == Adaptation::kBarrier);
  }
  [[nodiscard]] const DualLayerState<T>& dual_layer_state(int i) const noexcept { return dual_[i]; }
  [[nodiscard]] const BarrierState<T>& barrier_state(int i) const noexcept { return barrier_[i]; }
  [[nodiscard]] bool has_surface() const noexcept { return p_.type != ControllerType::kPid; }
  [[nodiscard]] bool has_gains() const noexcept {
    return p_.type == ControllerType::kAstsmc || p_.type == ControllerType::kStsmc;
  }

 private:
  [[nodiscard]] T current_lambda2(int i) const noexcept {
    if (adapts_l()) return l_now(i);
    return p_.type == ControllerType::kStsmc ? p_.lambda2[i]
                                             : lambda2_of(lambda1_[i], p_.chi[i], p_.epsilon[i]);
  }
  [[nodiscard]] T l_now(int i) const noexcept {
    if (p_.adaptation == Adaptation::kDualLayer) return dual_[i].l;
    return barrier_[i].entered ? lk_[i] : barrier_[i].l;
  }
  [[nodiscard]] T adaptation_a0(int i) const noexcept {
    return p_.adaptation == Adaptation::kDualLayer ? p_.dual_layer.a0[i] : p_.barrier.a0[i];
  }
  [[nodiscard]] T adaptation_l_init(int i) const noexcept {
    return p_.adaptation == Adaptation::kDualLayer ? p_.dual_layer.l_init[i] : p_.barrier.l_init[i];
  }
  Params<T> p_;
  T alpha2_ = T(0);
  T rate1_[kNumAxes] = {};
  T integral_[kNumAxes] = {}, z_[kNumAxes] = {}, a_[kNumAxes] = {}, s_[kNumAxes] = {};
  T lambda1_[kNumAxes] = {}, lambda2_[kNumAxes] = {};
  T lk_[kNumAxes] = {};  ///< L in use at the last `axis` (L laws)
  DualLayerState<T> dual_[kNumAxes] = {};
  BarrierState<T> barrier_[kNumAxes] = {};
};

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
template <class T>
class Cascade {
 public:
  explicit Cascade(const Params<T>& p) noexcept : law_(p), filter_(p.command_filter) {}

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
    const Params<T>& p = law_.params();
    const Vehicle<T>& m = p.model;
    // Step 2 — position loop: u_p = m (P̈_d + (k_f/m) V − G + v), G = (0, 0, −g) (eqs. 10, 12).
    T u_p[3];
    for (int i = 0; i < 3; ++i) {
      const T e = x[i] - r.pos[i];       // eq. (6)
      const T de = x[6 + i] - r.vel[i];  // eq. (7)
      const T v = law_.template axis_as<kType>(i, e, de);
      const T h = (m.drag / m.mass) * x[6 + i] + (i == 2 ? m.gravity : T(0));
      u_p[i] = m.mass * (r.acc[i] + h + v);
    }
    // Step 3 — eq. (2) and the command filter (docs/controller.md#attitude-command).
    const int64_t guards_before = guard_count();
    // sin ψ_d, cos ψ_d of the same ψ_d (the same bits: the sign of a zero counts) are the
    // same values: computed again only when ψ_d changes.
    if (!(r.psi == psi_ && math::copysign(T(1), r.psi) == math::copysign(T(1), psi_))) {
      psi_ = r.psi;
      sin_psi_ = math::sin(psi_);
      cos_psi_ = math::cos(psi_);
    }
    const AttitudeCommand<T> cmd =
        attitude_command_sc(u_p, sin_psi_, cos_psi_, p.thrust_floor, p.max_tilt, events_);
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
    for (int j = 0; j < 3; ++j) {
      const int i = 3 + j;
      const T e = x[i] - att_d[j];
      const T de = x[6 + i] - datt_d[j];
      const T v = law_.template axis_as<kType>(i, e, de);
      const T h = (gyro[j] + m.rot_drag * w[j]) / jd[j];
      out.input.torque[j] = jd[j] * (ddatt_d[j] + h + v);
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
  void advance(T ts, bool saturated = false) noexcept {
    const bool freeze = law_.params().anti_windup == AntiWindup::kFreeze && (saturated || guarded_);
    law_.advance(ts, freeze);
    filter_.advance(ts);
  }

  /// Whether the thrust floor, the asin clamp or max_tilt engaged in the last `compute`.
  [[nodiscard]] bool guarded() const noexcept { return guarded_; }

  [[nodiscard]] const EventCounts& events() const noexcept { return events_; }
  [[nodiscard]] const AxisLaws<T>& law() const noexcept { return law_; }
  [[nodiscard]] const CommandFilter<T>& filter() const noexcept { return filter_; }
  [[nodiscard]] const Params<T>& params() const noexcept { return law_.params(); }

 private:
  [[nodiscard]] int64_t guard_count() const noexcept {
    return events_.thrust_floor + events_.asin_clamp + events_.max_tilt_phi +
           events_.max_tilt_theta;
  }
  AxisLaws<T> law_;
  CommandFilter<T> filter_;
  EventCounts events_;
  bool guarded_ = false;
  // The last ψ_d and its sine and cosine (NaN: none yet).
  T psi_ = T(__builtin_nan("")), sin_psi_ = T(0), cos_psi_ = T(1);
};

}  // namespace quadtwist::embedded
