// quadtwist — lane groups of flights (batch/lanes.hpp, docs/performance.md#lanes): the sample
// loop of `simulate` (src/sim/simulator.cpp, docs/model.md#discrete-time-execution steps 1–7) for
// the ideal world, with the state, the plant and the law in lanes and the tests, metrics and
// outcome of each flight on its own lane, in the same order as `simulate`.
#include "quadtwist/batch/lanes.hpp"

#include <cstring>
#include <optional>
#include <stdexcept>

#include "../sim/cached_disturbance.hpp"
#include "../sim/run_checks.hpp"
#include "lane_ops.hpp"
#include "quadtwist/control/controller.hpp"
#include "quadtwist/sim/time_inputs.hpp"

namespace quadtwist::batch {

namespace {

using sim_detail::all_finite;
using sim_detail::check_state;
using sim_detail::describe;
using sim_detail::Fault;
using sim_detail::FaultInfo;
using Law = embedded::Cascade<Lane, double>;

template <class T>
bool same_bits(const T& a, const T& b) noexcept {
  return std::memcmp(&a, &b, sizeof(T)) == 0;  // T: a double or an array of doubles
}

/// The law's parameters of a and b bit for bit the same, but the nominal model and the floor.
bool same_law(const embedded::Params<double>& a, const embedded::Params<double>& b) noexcept {
  const auto& da = a.dual_layer;
  const auto& db = b.dual_layer;
  const auto& ba = a.barrier;
  const auto& bb = b.barrier;
  return a.type == b.type && a.adaptation == b.adaptation && a.switching_form == b.switching_form &&
         a.anti_windup == b.anti_windup && same_bits(a.alpha1, b.alpha1) &&
         same_bits(a.beta1, b.beta1) && same_bits(a.beta2, b.beta2) &&
         same_bits(a.beta3, b.beta3) && same_bits(a.omega1, b.omega1) &&
         same_bits(a.gamma1, b.gamma1) && same_bits(a.chi, b.chi) &&
         same_bits(a.epsilon, b.epsilon) && same_bits(a.lambda1_init, b.lambda1_init) &&
         same_bits(a.mu, b.mu) && same_bits(a.lambda1_min, b.lambda1_min) &&
         same_bits(a.eta, b.eta) && same_bits(a.lambda1, b.lambda1) &&
         same_bits(a.lambda2, b.lambda2) && same_bits(a.k, b.k) &&
         same_bits(a.boundary_layer, b.boundary_layer) && same_bits(a.kp, b.kp) &&
         same_bits(a.ki, b.ki) && same_bits(a.kd, b.kd) &&
         same_bits(a.command_filter.omega_n, b.command_filter.omega_n) &&
         same_bits(a.command_filter.zeta, b.command_filter.zeta) &&
         same_bits(a.max_tilt, b.max_tilt) && same_bits(da.a0, db.a0) &&
         same_bits(da.l_init, db.l_init) && same_bits(da.alpha, db.alpha) &&
         same_bits(da.margin, db.margin) && same_bits(da.tau, db.tau) && same_bits(da.r0, db.r0) &&
         same_bits(da.gamma, db.gamma) && same_bits(da.l_min, db.l_min) &&
         same_bits(da.l_max, db.l_max) && same_bits(da.r_max, db.r_max) &&
         same_bits(ba.a0, bb.a0) && same_bits(ba.l_init, bb.l_init) &&
         same_bits(ba.width, bb.width) && same_bits(ba.l_floor, bb.l_floor) &&
         same_bits(ba.k_reach, bb.k_reach) && same_bits(ba.l_max, bb.l_max);
}

/// Lanes of v[l] (lanes past n copy flight 0: they fly along, unused).
template <class F>
Lane gather(int n, F v) noexcept {
  alignas(Lane::arch_type::alignment()) double a[Lane::size];
  for (int l = 0; l < kWidth; ++l) a[l] = v(l < n ? l : 0);
  return Lane::load_aligned(a);
}

/// One flight's lane: what `simulate` keeps of it.
struct Flight {
  const Scenario* sc = nullptr;
  std::optional<MetricsAccumulator> acc;
  bool flying = true;
  FaultInfo fault;
  double fault_t = 0.0;
  std::int64_t samples_run = 0;
  Vec12 x = Vec12::Zero();  ///< X_k of the sample it stopped at, or X_N
  embedded::EventCounts events;
  Vec6 lambda1 = Vec6::Zero(), lambda2 = Vec6::Zero();  ///< the law's gains when it stopped
};

/// The plant of a lane group: eq. (1) (model/quadrotor.hpp state_derivative) with each lane's
/// vehicle, no wind, in the same operations and order as the scalar plant.
struct Plant {
  Lane mass, drag, rot_drag, gravity, ix, iy, iz;
  Lane iy_iz, iz_ix, ix_iy;  ///< I_y − I_z, I_z − I_x, I_x − I_y
  Coupling coupling = Coupling::kAttitude;

  [[gnu::always_inline]] void derivative(const Lane (&x)[12], const Lane& u1, const Lane (&tq)[3],
                                         const Lane (&force)[3], const Vec6& d,
                                         Lane (&dx)[12]) const noexcept {
    Lane f0, f1, f2;
    if (coupling == Coupling::kAttitude) {  // thrust_projection
      Lane sf, cf, st, ct, sp, cp;
      sincos_lanes(x[3], sf, cf);
      sincos_lanes(x[4], st, ct);
      sincos_lanes(x[5], sp, cp);
      f0 = u1 * (cf * st * cp + sf * sp);
      f1 = u1 * (cf * st * sp - sf * cp);
      f2 = u1 * cf * ct;
    } else {
      f0 = force[0];
      f1 = force[1];
      f2 = force[2];
    }
    for (int i = 0; i < 6; ++i) dx[i] = x[6 + i];
    const Lane nd = -drag;
    dx[6] = nd * x[6] / mass + f0 / mass + Lane(d[0]);
    dx[7] = nd * x[7] / mass + f1 / mass + Lane(d[1]);
    dx[8] = nd * x[8] / mass + f2 / mass - gravity + Lane(d[2]);
    dx[9] = (tq[0] + x[10] * x[11] * iy_iz - rot_drag * x[9]) / ix + Lane(d[3]);
    dx[10] = (tq[1] + x[9] * x[11] * iz_ix - rot_drag * x[10]) / iy + Lane(d[4]);
    dx[11] = (tq[2] + x[9] * x[10] * ix_iy - rot_drag * x[11]) / iz + Lane(d[5]);
  }

  /// rk4_step_given: d0 = d(t), dh = d(t + h/2), d1 = d(t + h).
  void rk4(Lane (&x)[12], const Lane& u1, const Lane (&tq)[3], const Lane (&force)[3], double h,
           const Vec6& d0, const Vec6& dh, const Vec6& d1) const noexcept {
    Lane k1[12], k2[12], k3[12], k4[12], xs[12];
    const Lane half(0.5 * h), full(h), sixth(h / 6.0), two(2.0);
    derivative(x, u1, tq, force, d0, k1);
    for (int i = 0; i < 12; ++i) xs[i] = x[i] + half * k1[i];
    derivative(xs, u1, tq, force, dh, k2);
    for (int i = 0; i < 12; ++i) xs[i] = x[i] + half * k2[i];
    derivative(xs, u1, tq, force, dh, k3);
    for (int i = 0; i < 12; ++i) xs[i] = x[i] + full * k3[i];
    derivative(xs, u1, tq, force, d1, k4);
    for (int i = 0; i < 12; ++i) x[i] = x[i] + sixth * (k1[i] + two * k2[i] + two * k3[i] + k4[i]);
  }
};

/// The state of lane l as a Vec12.
Vec12 lane_state(const Lane (&x)[12], int l) noexcept {
  Vec12 v;
  for (int i = 0; i < 12; ++i) v[i] = lane(x[i], l);
  return v;
}

/// n lane values stored once, read lane by lane.
template <int N>
struct Stored {
  alignas(Lane::arch_type::alignment()) double v[N][Lane::size];
  explicit Stored(const Lane* from) noexcept {
    for (int i = 0; i < N; ++i) from[i].store_aligned(v[i]);
  }
  [[nodiscard]] double at(int i, int l) const noexcept { return v[i][l]; }
};

/// The lanes that may fail check_state (docs/metrics.md#outputs-of-a-run): a non-finite state,
/// ‖e_p‖ near or above 1e3 m, or |angle| > 10 rad. The exact test (and the reason) is
/// check_state's on each lane flagged, so a lane never flagged passes it.
LaneMask may_fail(const Lane (&x)[12], const Vec3& p_d) noexcept {
  const Lane zero(0.0);
  Lane s0 = zero, s1 = zero;
  for (int i = 0; i < 12; i += 2) {
    s0 = s0 + x[i] * zero;
    s1 = s1 + x[i + 1] * zero;
  }
  const Lane s = s0 + s1;
  const Lane e0 = x[0] - Lane(p_d[0]), e1 = x[1] - Lane(p_d[1]), e2 = x[2] - Lane(p_d[2]);
  const Lane ep2 = (e0 * e0 + e1 * e1) + e2 * e2;
  const Lane ten(10.0);
  // (1e3 m)² less a margin far above the few ulps a sum of three squares can differ by.
  return (s != s) | (ep2 > Lane(0.999999e6)) | (xsimd::abs(x[3]) > ten) | (xsimd::abs(x[4]) > ten) |
         (xsimd::abs(x[5]) > ten);
}

embedded::EventCounts lane_events(const embedded::EventCountsOf<Lane>& e, int l) noexcept {
  embedded::EventCounts c;
  c.thrust_floor = static_cast<std::int64_t>(lane(e.thrust_floor, l));
  c.asin_clamp = static_cast<std::int64_t>(lane(e.asin_clamp, l));
  c.max_tilt_phi = static_cast<std::int64_t>(lane(e.max_tilt_phi, l));
  c.max_tilt_theta = static_cast<std::int64_t>(lane(e.max_tilt_theta, l));
  return c;
}

/// Flight f stops at sample k (X_k stays its state): what simulate's loop keeps when it breaks.
void stop(Flight& f, const Law& law, int l, std::int64_t k, double t, const FaultInfo& fault) {
  f.flying = false;
  f.fault = fault;
  f.fault_t = t;
  f.samples_run = k;
  f.events = lane_events(law.events(), l);
  for (int i = 0; i < 6; ++i) {
    f.lambda1[i] = lane(law.law().lambda1_now(i), l);
    f.lambda2[i] = lane(law.law().lambda2_now(i), l);
  }
}

/// The group of n ≤ kWidth compatible flights, from X_0 to the end.
void fly_group(const Scenario* const* scs, int n, const TimeInputs* table,
               std::vector<RunResult>& out) {
  const Scenario& sc0 = *scs[0];
  const std::int64_t steps = sc0.samples();
  const double ts = sc0.sample_time;
  const double h = ts / static_cast<double>(sc0.substeps);
  const DisturbanceModel model(sc0.disturbance);
  const sim_detail::CachedDisturbance dist(model);
  const embedded::Params<double> params = to_embedded(sc0.controller);
  embedded::Params<double> lane_params[kWidth];
  for (int l = 0; l < n; ++l) lane_params[l] = to_embedded(scs[l]->controller);
  auto per = [&](auto field) { return gather(n, [&](int l) { return field(l); }); };
  embedded::Vehicle<Lane> nominal;
  nominal.mass = per([&](int l) { return lane_params[l].model.mass; });
  nominal.drag = per([&](int l) { return lane_params[l].model.drag; });
  nominal.rot_drag = per([&](int l) { return lane_params[l].model.rot_drag; });
  nominal.gravity = per([&](int l) { return lane_params[l].model.gravity; });
  for (int j = 0; j < 3; ++j) {
    nominal.inertia[j] = per([&](int l) { return lane_params[l].model.inertia[j]; });
  }
  Law law(params, nominal, per([&](int l) { return lane_params[l].thrust_floor; }));
  Plant plant;
  plant.coupling = sc0.coupling;
  plant.mass = per([&](int l) { return scs[l]->vehicle.mass; });
  plant.drag = per([&](int l) { return scs[l]->vehicle.drag; });
  plant.rot_drag = per([&](int l) { return scs[l]->vehicle.rot_drag; });
  plant.gravity = per([&](int l) { return scs[l]->vehicle.gravity; });
  plant.ix = per([&](int l) { return scs[l]->vehicle.inertia[0]; });
  plant.iy = per([&](int l) { return scs[l]->vehicle.inertia[1]; });
  plant.iz = per([&](int l) { return scs[l]->vehicle.inertia[2]; });
  plant.iy_iz = plant.iy - plant.iz;
  plant.iz_ix = plant.iz - plant.ix;
  plant.ix_iy = plant.ix - plant.iy;

  Flight f[kWidth];
  Lane x[12];
  for (int l = 0; l < kWidth; ++l) {
    if (l < n) {
      f[l].sc = scs[l];
      f[l].acc.emplace(ts, scs[l]->metrics.steady_after, scs[l]->metrics.settle_band,
                       scs[l]->metrics.hf_cutoff);
    } else {
      f[l].flying = false;
    }
  }
  {
    Vec12 x0[kWidth];
    for (int l = 0; l < n; ++l) x0[l] = scs[l]->initial_state.state();
    for (int i = 0; i < 12; ++i) x[i] = per([&](int l) { return x0[l][i]; });
  }
  int flying = n;
  embedded::Output<Lane> o;
  Vec6 d_eval[3];
  std::int64_t k = 0;
  for (; k < steps && flying > 0; ++k) {
    const double t = static_cast<double>(k) * ts;
    // 1. state and reference at t_k; the divergence test of each lane.
    const ReferenceSample r_eval = table ? ReferenceSample{} : evaluate_reference(sc0.reference, t);
    const ReferenceSample& r = table ? table->reference(k) : r_eval;
    const Stored<12> xs(x);
    if (xsimd::any(may_fail(x, r.pos))) {
      for (int l = 0; l < kWidth; ++l) {
        if (!f[l].flying) continue;
        const Vec12 xl = lane_state(x, l);
        const FaultInfo fault = check_state(xl, r.pos);
        if (fault.fault != Fault::kNone) {
          stop(f[l], law, l, k, t, fault);
          f[l].x = xl;
          --flying;
        }
      }
      if (flying == 0) break;
    }
    // 2–4. the law on every lane.
    law.compute(x, r, o);
    const Lane zero(0.0);
    const Lane fin =
        ((o.input.u1 * zero + o.input.torque[0] * zero) +
         (o.input.torque[1] * zero + o.input.torque[2] * zero)) +
        ((o.input.force[0] * zero + o.input.force[1] * zero) + o.input.force[2] * zero);
    const Lane flags[2] = {xsimd::select(fin == fin, Lane(1.0), zero),
                           xsimd::select(law.guarded(), Lane(1.0), zero)};
    const Stored<2> flag(flags);
    const Stored<6> desired(o.desired), l1s(o.lambda1), l2s(o.lambda2);
    const Lane inputs[4] = {o.input.u1, o.input.torque[0], o.input.torque[1], o.input.torque[2]};
    const Stored<4> us(inputs);
    bool alive[kWidth] = {};
    for (int l = 0; l < kWidth; ++l) {
      if (!f[l].flying) continue;
      if (flag.at(0, l) == 0.0) {
        stop(f[l], law, l, k, t, {Fault::kNonFiniteInput, 0.0, 0});
        f[l].x = lane_state(x, l);
        --flying;
        continue;
      }
      alive[l] = true;
      // 5. metrics, on the true state (no rotors: no allocation saturation).
      MetricsAccumulator& acc = *f[l].acc;
      acc.add_limited(flag.at(1, l) != 0.0);
      Vec6 e, l1, l2;
      for (int i = 0; i < 6; ++i) {
        e[i] = xs.at(i, l) - desired.at(i, l);  // e = x.head<6>() − desired
        l1[i] = l1s.at(i, l);
        l2[i] = l2s.at(i, l);
      }
      const Vec4 u(us.at(0, l), us.at(1, l), us.at(2, l), us.at(3, l));
      acc.add(t, e, u, l1, l2);
      acc.add_tilt(xs.at(3, l), xs.at(4, l));
    }
    if (flying == 0) break;
    // 6. the plant over [t_k, t_k + Ts] with U_k held.
    Lane xn[12];
    for (int i = 0; i < 12; ++i) xn[i] = x[i];
    for (std::int64_t j = 0; j < sc0.substeps; ++j) {
      const Vec6* d = d_eval;
      if (table != nullptr) {
        d = table->disturbance(k, j);
      } else {
        rk4_disturbances(dist, t + static_cast<double>(j) * h, h, d_eval);
      }
      plant.rk4(xn, o.input.u1, o.input.torque, o.input.force, h, d[0], d[1], d[2]);
    }
    const LaneMask on = gather(kWidth, [&](int l) { return alive[l] ? 1.0 : 0.0; }) != zero;
    for (int i = 0; i < 12; ++i) x[i] = xsimd::select(on, xn[i], x[i]);
    // 7. the law's states.
    law.advance(ts);
  }
  // The lanes that flew every sample: X_N tested at t_N.
  const double t_n = static_cast<double>(steps) * ts;
  for (int l = 0; l < n; ++l) {
    Flight& fl = f[l];
    if (fl.flying) {
      fl.x = lane_state(x, l);
      fl.samples_run = k;
      fl.fault = check_state(
          fl.x, (table ? table->reference(steps) : evaluate_reference(sc0.reference, t_n)).pos);
      fl.fault_t = t_n;
      fl.events = lane_events(law.events(), l);
      for (int i = 0; i < 6; ++i) {
        fl.lambda1[i] = lane(law.law().lambda1_now(i), l);
        fl.lambda2[i] = lane(law.law().lambda2_now(i), l);
      }
    }
    RunResult res;
    res.has_surface = law.law().has_surface();
    res.has_gains = law.law().has_gains();
    res.layers = layers_of(*fl.sc);
    res.samples_run = fl.samples_run;
    res.final_time = static_cast<double>(fl.samples_run) * ts;
    res.final_state = fl.x;
    if (fl.fault.fault != Fault::kNone) {
      res.status = RunStatus::kDiverged;
      res.diverged_at = fl.fault_t;
      res.reason = describe(fl.fault);
    }
    res.events = fl.events;
    res.metrics = fl.acc->finish(fl.lambda1, fl.lambda2);
    out.push_back(std::move(res));
  }
}

}  // namespace

int lane_width() noexcept { return kWidth; }

bool eligible(const Scenario& sc) noexcept {
  const LayerRow l = layers_of(sc);
  if (l.wind_on || l.rotors_on || l.sensors_on || !sc.faults.empty()) return false;
  const ControllerParams& c = sc.controller;
  return !(c.type == ControllerType::kAstsmc &&
           (c.adaptation == Adaptation::kDualLayer || c.adaptation == Adaptation::kBarrier));
}

bool compatible(const Scenario& a, const Scenario& b) noexcept {
  if (!eligible(a) || !eligible(b) || a.coupling != b.coupling) return false;
  if (!same_bits(a.metrics.steady_after, b.metrics.steady_after) ||
      !same_bits(a.metrics.settle_band, b.metrics.settle_band) ||
      !same_bits(a.metrics.hf_cutoff, b.metrics.hf_cutoff)) {
    return false;
  }
  return TimeInputsKey::of(a).same(TimeInputsKey::of(b)) &&
         same_law(to_embedded(a.controller), to_embedded(b.controller));
}

std::vector<RunResult> simulate_lanes(std::span<const Scenario* const> flights,
                                      const TimeInputs* inputs) {
  std::vector<RunResult> out;
  if (flights.empty()) return out;
  if (flights.size() > static_cast<std::size_t>(kWidth)) {
    throw std::invalid_argument("simulate_lanes: more flights than lanes");
  }
  for (const Scenario* s : flights) {
    if (!compatible(*flights[0], *s)) {
      throw std::invalid_argument("simulate_lanes: the flights cannot share a lane group");
    }
  }
  if (inputs != nullptr && !inputs->matches(*flights[0])) inputs = nullptr;
  out.reserve(flights.size());
  fly_group(flights.data(), static_cast<int>(flights.size()), inputs, out);
  return out;
}

}  // namespace quadtwist::batch
