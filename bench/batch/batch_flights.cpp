// quadtwist — the scenario side of the batched kernel prototype (batch_flights.hpp,
// docs/performance.md#a-batched-kernel-measured).
#include "batch_flights.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "quadtwist/control/controller.hpp"
#include "quadtwist/disturbance/disturbance.hpp"
#include "quadtwist/io/scenario_io.hpp"
#include "quadtwist/reference/reference.hpp"
#include "quadtwist/sim/simulator.hpp"

namespace quadtwist::batch {

std::string_view name(Isa isa) noexcept {
  switch (isa) {
    case Isa::kSse2:
      return "sse2";
    case Isa::kAvx2:
      return "avx2";
    case Isa::kAvx512:
      return "avx512";
  }
  return "?";
}

std::string_view name(Math m) noexcept { return m == Math::kScalar ? "scalar" : "xsimd"; }

int lane_width(Isa isa) noexcept {
  switch (isa) {
    case Isa::kSse2:
      return 2;
    case Isa::kAvx2:
      return 4;
    case Isa::kAvx512:
      return 8;
  }
  return 1;
}

bool supported(Isa isa) noexcept {
  __builtin_cpu_init();
  switch (isa) {
    case Isa::kSse2:
      return __builtin_cpu_supports("sse2") != 0;
    case Isa::kAvx2:
      return __builtin_cpu_supports("avx2") != 0;
    case Isa::kAvx512:
      return __builtin_cpu_supports("avx512f") != 0;
  }
  return false;
}

namespace {

/// The reference and the disturbance of sample k for every lane: evaluate_reference at t_k and
/// DisturbanceModel at t_j, t_j + h/2, t_j + h (t_j = t_k + j h, the times rk4_step asks for),
/// behind a one-entry cache on t (the same double gives the same d).
class Inputs {
 public:
  explicit Inputs(const Scenario& sc)
      : ref_(sc.reference),
        model_(sc.disturbance),
        ts_(sc.sample_time),
        h_(sc.sample_time / static_cast<double>(sc.substeps)),
        substeps_(sc.substeps),
        dist_(static_cast<std::size_t>(18 * sc.substeps)) {
    in_.dist = dist_.data();
  }
  static const SampleInputs* call(void* ctx, std::int64_t k) {
    return static_cast<Inputs*>(ctx)->at(k);
  }

 private:
  const SampleInputs* at(std::int64_t k) {
    const double t = static_cast<double>(k) * ts_;
    const ReferenceSample r = evaluate_reference(ref_, t);
    for (int i = 0; i < 3; ++i) {
      in_.pos[i] = r.pos[i];
      in_.vel[i] = r.vel[i];
      in_.acc[i] = r.acc[i];
    }
    in_.psi = r.psi;
    in_.dpsi = r.dpsi;
    in_.ddpsi = r.ddpsi;
    in_.sin_psi = math::sin(r.psi);  // what Cascade::compute_as keeps while ψ_d stays
    in_.cos_psi = math::cos(r.psi);
    for (std::int64_t j = 0; j < substeps_; ++j) {
      const double tj = t + static_cast<double>(j) * h_;
      double* d = dist_.data() + 18 * j;
      disturbance(tj, d);
      disturbance(tj + 0.5 * h_, d + 6);
      disturbance(tj + h_, d + 12);
    }
    return &in_;
  }
  void disturbance(double t, double* out) {
    if (!(valid_ && t == t_)) {
      model_(t, d_);
      t_ = t;
      valid_ = true;
    }
    for (int i = 0; i < 6; ++i) out[i] = d_[i];
  }

  ReferenceParams ref_;
  DisturbanceModel model_;
  double ts_, h_;
  std::int64_t substeps_;
  std::vector<double> dist_;
  SampleInputs in_;
  bool valid_ = false;
  double t_ = 0.0;
  Vec6 d_ = Vec6::Zero();
};

void require(bool ok, const std::string& key, const std::string& reason) {
  if (!ok) throw InputError("batch kernel", key, reason);
}

void check_scope(const Scenario& sc) {
  require(!sc.wind.active(), "wind", "the batch kernel flies the ideal world only");
  require(sc.actuators.model != ActuatorModel::kRotors, "actuators.model", "must be ideal");
  require(sc.sensors.model != SensorModel::kNoisy, "sensors.model", "must be ideal");
  require(sc.faults.empty(), "faults", "must be empty");
  require(sc.controller.type == ControllerType::kStsmc, "controller.type", "must be stsmc");
  require(sc.coupling == Coupling::kAttitude, "vehicle.coupling", "must be attitude");
  require(sc.controller.anti_windup == AntiWindup::kNone, "controller.anti_windup", "must be none");
}

/// sc with the per-lane fields of `like`: equal YAML means the flights share everything else.
std::string shared_yaml(Scenario sc, const Scenario& like) {
  sc.vehicle.mass = like.vehicle.mass;
  sc.controller.model.mass = like.controller.model.mass;
  sc.controller.thrust_floor = like.controller.thrust_floor;
  sc.initial_state = like.initial_state;
  return to_yaml(sc);
}

}  // namespace

Batch make_batch(const std::vector<Scenario>& flights) {
  require(!flights.empty(), "flights", "none given");
  Batch b;
  b.base = flights.front();
  const Scenario& s = b.base;
  check_scope(s);
  const std::string yaml = to_yaml(s);
  for (const Scenario& f : flights) {
    require(shared_yaml(f, s) == yaml, "flights",
            "they may differ only in vehicle.mass, controller.model.mass, "
            "controller.thrust_floor and initial_state");
    LaneInit l;
    l.mass = f.vehicle.mass;
    l.c_mass = f.controller.model.mass;
    l.thrust_floor = f.controller.thrust_floor;
    const Vec12 x0 = f.initial_state.state();
    for (int i = 0; i < 12; ++i) l.x0[i] = x0[i];
    b.lanes.push_back(l);
  }
  SharedParams& p = b.shared;
  p.samples = s.samples();
  p.substeps = s.substeps;
  p.ts = s.sample_time;
  p.drag = s.vehicle.drag;
  p.rot_drag = s.vehicle.rot_drag;
  p.gravity = s.vehicle.gravity;
  const ControllerParams& c = s.controller;
  p.c_drag = c.model.drag;
  p.c_rot_drag = c.model.rot_drag;
  p.c_gravity = c.model.gravity;
  for (int j = 0; j < 3; ++j) {
    p.inertia[j] = s.vehicle.inertia[j];
    p.c_inertia[j] = c.model.inertia[j];
  }
  p.alpha1 = c.alpha1;
  p.alpha2 = embedded::alpha2_of(c.alpha1);  // as AxisLaws computes it
  for (int i = 0; i < 6; ++i) {
    p.beta1[i] = c.beta1[i];
    p.beta2[i] = c.beta2[i];
    p.beta3[i] = c.beta3[i];
    p.lambda1[i] = c.lambda1[i];
    p.lambda2[i] = c.lambda2[i];
  }
  p.omega_n = c.command_filter.omega_n;
  p.zeta = c.command_filter.zeta;
  p.max_tilt = c.max_tilt;
  return b;
}

std::vector<LaneResult> fly(const Batch& b, Isa isa, Math m) {
  require(supported(isa), "isa", std::string(name(isa)) + " is not supported by this CPU");
  void (*entry)(const KernelArgs&, Math) = isa == Isa::kSse2   ? &run_sse2
                                           : isa == Isa::kAvx2 ? &run_avx2
                                                               : &run_avx512;
  std::vector<LaneResult> out(b.lanes.size());
  for (std::size_t first = 0; first < b.lanes.size(); first += kMaxLanes) {
    Inputs inputs(b.base);
    KernelArgs a;
    a.shared = &b.shared;
    a.lanes = b.lanes.data() + first;
    a.n_lanes = static_cast<int>(std::min<std::size_t>(kMaxLanes, b.lanes.size() - first));
    a.sample = &Inputs::call;
    a.ctx = &inputs;
    a.out = out.data() + first;
    entry(a, m);
  }
  return out;
}

namespace {

/// Σ ‖P_k − P_d(t_k)‖² over the samples simulate runs.
class SquaredError final : public RowSink {
 public:
  void on_row(std::int64_t /*k*/, double /*t*/, const Vec12& x, const ControlOutput& c) override {
    const double e0 = x[0] - c.desired[0], e1 = x[1] - c.desired[1], e2 = x[2] - c.desired[2];
    sum += (e0 * e0 + e1 * e1) + e2 * e2;
  }
  double sum = 0.0;
};

}  // namespace

LaneResult fly_scalar(const Scenario& sc) {
  SquaredError err;
  const RunResult r = simulate(sc, nullptr, nullptr, &err);
  LaneResult l;
  for (int i = 0; i < 12; ++i) l.final_state[i] = r.final_state[i];
  l.samples_run = r.samples_run;
  l.sq_pos_error = err.sum;
  l.diverged = r.status == RunStatus::kDiverged;
  return l;
}

}  // namespace quadtwist::batch
