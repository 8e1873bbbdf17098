#include "quadtwist/sim/simulator.hpp"

#include <fmt/format.h>

#include <optional>

namespace quadtwist {

namespace {

enum class Fault { kNone, kNonFiniteState, kNonFiniteInput, kPositionError, kAngle };

struct FaultInfo {
  Fault fault = Fault::kNone;
  double value = 0.0;
  int axis = 0;
};

// docs/metrics.md#outputs-of-a-run: non-finite state, ‖e_p‖ > 1e3 m, or |angle| > 10 rad.
FaultInfo check_state(const Vec12& x, const Vec3& p_d) noexcept {
  if (!x.allFinite()) return {Fault::kNonFiniteState, 0.0, 0};
  const double ep = (x.head<3>() - p_d).norm();
  if (ep > 1e3) return {Fault::kPositionError, ep, 0};
  for (int i = 3; i < 6; ++i) {
    if (std::abs(x[i]) > 10.0) return {Fault::kAngle, x[i], i};
  }
  return {};
}

/// One-entry cache in front of the disturbance: rk4_step asks for d(t), d(t + h/2), d(t + h),
/// and the next step's d(t_{k+1}) is often the same double as this one's t + h.
class CachedDisturbance {
 public:
  explicit CachedDisturbance(const DisturbanceModel& m) noexcept : m_(m) {}
  void operator()(double t, Vec6& d) const noexcept {
    if (valid_ && t == t_) {
      d = d_;
      return;
    }
    m_(t, d);
    t_ = t;
    d_ = d;
    valid_ = true;
  }

 private:
  const DisturbanceModel& m_;
  mutable bool valid_ = false;
  mutable double t_ = 0.0;
  mutable Vec6 d_ = Vec6::Zero();
};

std::string describe(const FaultInfo& f) {
  switch (f.fault) {
    case Fault::kNonFiniteState:
      return "non-finite state";
    case Fault::kNonFiniteInput:
      return "non-finite control input";
    case Fault::kPositionError:
      return fmt::format("position error {:.6g} m exceeds 1e3 m", f.value);
    case Fault::kAngle:
      return fmt::format("|{}| = {:.6g} rad exceeds 10 rad",
                         kAxisNames[static_cast<std::size_t>(f.axis)], std::abs(f.value));
    case Fault::kNone:
      break;
  }
  return {};
}

}  // namespace

LayerRow layers_of(const Scenario& sc) noexcept {
  LayerRow l;
  l.wind_on = sc.wind.active();
  l.rotors_on = sc.actuators.model == ActuatorModel::kRotors;
  l.sensors_on = sc.sensors.model == SensorModel::kNoisy;
  return l;
}

RunResult simulate(const Scenario& sc, RowSink* sink, const ProgressFn* progress,
                   RowSink* observer) {
  RunResult res;
  const std::int64_t n = sc.samples();
  const double ts = sc.sample_time;
  const double h = ts / static_cast<double>(sc.substeps);
  const DisturbanceModel model(sc.disturbance);
  const CachedDisturbance dist(model);
  auto ctrl = make_controller(sc.controller);
  res.has_surface = ctrl->has_surface();
  res.has_gains = ctrl->has_gains();
  MetricsAccumulator acc(ts, sc.metrics.steady_after, sc.metrics.settle_band, sc.metrics.hf_cutoff);
  // The layers of docs/realistic-world.md#wind, docs/realistic-world.md#rotors-and-motors,
  // docs/realistic-world.md#sensors; each is absent (and costs nothing) when off.
  LayerRow layer = layers_of(sc);
  res.layers = layer;
  WindField wind(sc.wind, ts, sc.seed);
  std::optional<Rotors> rotors;
  if (layer.rotors_on) rotors.emplace(sc.actuators);
  std::optional<Sensors> sensors;
  if (layer.sensors_on) sensors.emplace(sc.sensors, ts, sc.seed);
  std::optional<FaultSchedule> faults;
  if (!sc.faults.empty()) faults.emplace(sc.faults);
  Vec12 held = Vec12::Zero();  // what the controller sees during a sensor dropout
  Vec12 x = sc.initial_state.state();
  ControlOutput out;
  FaultInfo fault;
  double fault_t = 0.0;
  // Progress about every 2^16 RK4 steps, whatever the substeps.
  const std::int64_t progress_every = std::max<std::int64_t>(1, 65536 / sc.substeps);
  std::int64_t k = 0;
  for (; k < n; ++k) {
    const double t = static_cast<double>(k) * ts;
    if (progress != nullptr && k > 0 && k % progress_every == 0) {
      (*progress)(static_cast<double>(k) / static_cast<double>(n), t);
    }
    // 1. state and reference at t_k; the wind w_k and the measurement Y_k.
    const ReferenceSample r = evaluate_reference(sc.reference, t);
    fault = check_state(x, r.pos);
    if (fault.fault != Fault::kNone) {
      fault_t = t;
      break;
    }
    if (layer.wind_on) layer.wind = wind.sample(k, t);
    const Vec12* seen = &x;
    if (sensors) {
      sensors->measure(k, x, layer.measured);
      seen = &layer.measured;
    }
    if (faults) {  // the faults active at t_k
      const FaultEffect& fe = faults->begin_sample(t);
      if (rotors) rotors->set_faults(fe.effectiveness, fe.thrust_scale);
      if (faults->has_dropouts()) {
        held = *seen;
        faults->hold_dropouts(held);
        if (sensors) layer.measured = held;
        seen = &held;
      }
    }
    // 2–4. the controller, on what it sees.
    ctrl->compute(t, *seen, r, out);
    if (!std::isfinite(out.input.u1) || !out.input.torque.allFinite() ||
        !out.input.force.allFinite()) {
      fault = {Fault::kNonFiniteInput, 0.0, 0};
      fault_t = t;
      break;
    }
    const Vec4 u(out.input.u1, out.input.torque[0], out.input.torque[1], out.input.torque[2]);
    // 4b. the allocation turns U_k into rotor thrust commands.
    PlantInput applied = out.input;
    bool alloc_saturated = false;
    if (rotors) {
      const Allocation& a = rotors->command(u);
      layer.rotor_thrust = rotors->thrust();
      layer.u_alloc = a.wrench;
      layer.u_act = rotors->wrench();
      alloc_saturated = a.saturated;
      acc.add_rotors(a.saturated, layer.rotor_thrust);
    }
    // The saturated-sample test of the anti-windup (docs/controller.md#anti-windup): the
    // allocator's saturation or an eq. (2) guard of this sample.
    acc.add_limited(alloc_saturated || ctrl->guarded());
    // 5. log and metrics (on the true state).
    const Vec6 e = x.head<6>() - out.desired;
    acc.add(t, e, u, out.lambda1, out.lambda2);
    acc.add_tilt(x[3], x[4]);
    if (sink != nullptr && k % sc.decimation == 0) sink->on_sample(k, t, x, out, layer);
    if (observer != nullptr) observer->on_sample(k, t, x, out, layer);
    // 6. the plant over [t_k, t_k + Ts], U_k (or, with rotors, U_act per substep) and w_k held.
    for (std::int64_t j = 0; j < sc.substeps; ++j) {
      if (rotors) {
        const Vec4& ua = rotors->advance(h);
        applied.u1 = ua[0];
        applied.torque = ua.tail<3>();
      }
      x = rk4_step(sc.vehicle, sc.coupling, x, applied, t + static_cast<double>(j) * h, h, dist,
                   layer.wind);
    }
    // 7. controller states; the law is told what the allocator knows.
    ctrl->advance(ts, alloc_saturated);
  }
  res.samples_run = k;
  if (faults) res.faults = faults->spans();
  if (fault.fault == Fault::kNone) {
    const double t_n = static_cast<double>(n) * ts;
    fault = check_state(x, evaluate_reference(sc.reference, t_n).pos);
    fault_t = t_n;
  }
  res.final_time = static_cast<double>(k) * ts;
  res.final_state = x;
  if (fault.fault != Fault::kNone) {
    res.status = RunStatus::kDiverged;
    res.diverged_at = fault_t;
    res.reason = describe(fault);
  }
  res.events = ctrl->events();
  res.metrics = acc.finish(ctrl->lambda1(), ctrl->lambda2());
  return res;
}

}  // namespace quadtwist
