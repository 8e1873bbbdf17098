#include "quadtwist/control/controller.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "quadtwist/control/laws.hpp"
#include "quadtwist/sim/simulator.hpp"

namespace quadtwist {
namespace {

constexpr ControllerType kAllTypes[] = {ControllerType::kAstsmc, ControllerType::kStsmc,
                                        ControllerType::kSmc, ControllerType::kPid};

VehicleParams test_vehicle() {
  VehicleParams v;
  v.mass = 1.3;
  v.drag = 0.05;
  v.rot_drag = 0.01;
  v.inertia = Vec3(0.006, 0.007, 0.012);
  v.gravity = 9.81;
  return v;
}

ReferenceParams setpoint_ref(const Vec3& pos, double psi) {
  ReferenceParams r;
  r.type = ReferenceType::kSetpoint;
  r.position = pos;
  r.yaw.type = YawType::kConstant;
  r.yaw.value = psi;
  return r;
}

// docs/testing.md#test-oracles hover: vehicle at the reference, ψ = ψ_d, at rest, no disturbance:
// u1 = m g and all torques vanish, for every controller.
TEST(Controller, HoverOracleEveryType) {
  const Vec3 pos(1.0, -2.0, 3.0);
  const double psi = 0.7;
  for (ControllerType type : kAllTypes) {
    ControllerParams p;
    p.type = type;
    p.model = test_vehicle();
    p.thrust_floor = 0.1 * p.model.mass * p.model.gravity;
    auto ctrl = make_controller(p);
    Vec12 x = Vec12::Zero();
    x.head<3>() = pos;
    x[5] = psi;
    const ReferenceSample r = evaluate_reference(setpoint_ref(pos, psi), 0.0);
    ControlOutput out;
    for (int k = 0; k < 5; ++k) {
      ctrl->compute(k * 1e-3, x, r, out);
      EXPECT_NEAR(out.input.u1, 1.3 * 9.81, 1e-12) << to_string(type);
      EXPECT_LT(out.input.torque.norm(), 1e-12) << to_string(type);
      EXPECT_LT((out.input.force - Vec3(0.0, 0.0, 1.3 * 9.81)).norm(), 1e-12);
      EXPECT_EQ(out.phi_raw, 0.0);
      EXPECT_EQ(out.theta_raw, 0.0);
      EXPECT_LT((out.desired - (Vec6() << pos, 0.0, 0.0, psi).finished()).norm(), 1e-15);
      ctrl->advance(1e-3);
    }
    EXPECT_EQ(ctrl->events().thrust_floor, 0);
    EXPECT_EQ(ctrl->events().asin_clamp, 0);
  }
}

// The closed loop at hover stays put (simulate, setpoint reference, no disturbance).
TEST(Controller, HoverClosedLoopStaysPut) {
  for (ControllerType type : kAllTypes) {
    Scenario sc;
    sc.duration = 2.0;
    sc.vehicle = test_vehicle();
    sc.controller.type = type;
    sc.controller.model = sc.vehicle;
    sc.controller.thrust_floor = 0.1 * sc.vehicle.mass * sc.vehicle.gravity;
    sc.reference = setpoint_ref(Vec3(0.5, 1.5, 2.0), -0.4);
    sc.disturbance.clear();
    sc.initial_state.position = Vec3(0.5, 1.5, 2.0);
    sc.initial_state.attitude = Vec3(0.0, 0.0, -0.4);
    const RunResult res = simulate(sc);
    EXPECT_EQ(res.status, RunStatus::kOk) << to_string(type);
    EXPECT_EQ(res.samples_run, 2000);
    EXPECT_LT((res.final_state - sc.initial_state.state()).norm(), 1e-9) << to_string(type);
    for (int i = 0; i < 6; ++i) EXPECT_LT(res.metrics.axes[static_cast<std::size_t>(i)].rmse, 1e-9);
    ASSERT_TRUE(res.metrics.settling_time.has_value());
    EXPECT_EQ(*res.metrics.settling_time, 0.0);
    EXPECT_EQ(res.events.thrust_floor + res.events.asin_clamp, 0);
  }
}

// Equivalent control (eq. 10) with the NOMINAL model: with β = 0 and smc k = 0 the law's v is
// 0, so u_p = m (P̈_d + (k_f/m) V − G) and τ = J Θ̈_d + Ω × JΩ + k_r Ω (first sample: the
// command filter starts at rest, Θ̈_d = (0, 0, ψ̈_d)). Another nominal model changes u.
TEST(Controller, EquivalentControlUsesNominalModel) {
  ReferenceParams ref;  // helix
  ref.yaw.type = YawType::kSine;
  ref.yaw.offset = 0.2;
  ref.yaw.amplitude = 0.3;
  ref.yaw.omega = 1.7;
  const double t = 1.3;
  const ReferenceSample r = evaluate_reference(ref, t);
  Vec12 x;
  x << 0.9, 0.4, 1.2, 0.05, -0.03, 0.25, 0.3, -0.2, 0.1, 0.4, -0.6, 0.8;
  const Vec3 omega = x.segment<3>(9);

  const auto output_for = [&](const VehicleParams& m) {
    ControllerParams p;
    p.type = ControllerType::kSmc;
    p.k.setZero();
    p.beta1.setZero();
    p.beta2.setZero();
    p.beta3.setZero();
    p.model = m;
    p.thrust_floor = 0.1 * m.mass * m.gravity;
    auto ctrl = make_controller(p);
    ControlOutput out;
    ctrl->compute(t, x, r, out);
    return out;
  };
  const auto check = [&](const VehicleParams& m, const ControlOutput& out) {
    const Vec3 up = m.mass * (r.acc + Vec3(0.0, 0.0, m.gravity)) + m.drag * x.segment<3>(6);
    EXPECT_LT((out.input.force - up).norm(), 1e-12);
    EXPECT_NEAR(out.input.u1, up.norm(), 1e-12);
    // Eq. (2) with ψ_d: the raw commands reproduce u_p through the thrust projection.
    EXPECT_LT((thrust_projection(out.input.u1, out.phi_raw, out.theta_raw, r.psi) - up).norm(),
              1e-12);
    // Filter output at its first sample is the raw command itself.
    EXPECT_EQ(out.desired[3], out.phi_raw);
    EXPECT_EQ(out.desired[4], out.theta_raw);
    EXPECT_EQ(out.desired[5], r.psi);
    const Vec3 j = m.inertia;
    const Vec3 jw = j.cwiseProduct(omega);
    const Vec3 tau = j.cwiseProduct(Vec3(0.0, 0.0, r.ddpsi)) + omega.cross(jw) + m.rot_drag * omega;
    EXPECT_LT((out.input.torque - tau).norm(), 1e-12);
  };
  const VehicleParams a = test_vehicle();
  VehicleParams b = a;
  b.mass = 1.9;
  b.drag = 0.2;
  b.rot_drag = 0.03;
  b.inertia = Vec3(0.012, 0.009, 0.02);
  b.gravity = 9.7;
  const ControlOutput oa = output_for(a), ob = output_for(b);
  check(a, oa);
  check(b, ob);
  // Physical meaning: on the plant the nominal model describes, the equivalent control yields
  // exactly the reference accelerations (eq. 1 with coupling none: P̈ = P̈_d, Θ̈ = Θ̈_d) ...
  const Vec12 dxa = state_derivative(a, Coupling::kNone, x, oa.input, Vec6::Zero());
  EXPECT_LT((dxa.segment<3>(6) - r.acc).norm(), 1e-12);
  EXPECT_LT((dxa.segment<3>(9) - Vec3(0.0, 0.0, r.ddpsi)).norm(), 1e-9);
  // ... and on a mismatched plant it does not.
  const Vec12 dxb = state_derivative(a, Coupling::kNone, x, ob.input, Vec6::Zero());
  EXPECT_GT((dxb.segment<3>(6) - r.acc).norm(), 1.0);
  EXPECT_GT((dxb.segment<3>(9) - Vec3(0.0, 0.0, r.ddpsi)).norm(), 0.1);
  EXPECT_GT((oa.input.force - ob.input.force).norm(), 1.0);
  EXPECT_GT((oa.input.torque - ob.input.torque).norm(), 1e-3);
}

// Mismatch in the closed loop: the controller believing m = 1.2 commands 1.2 g at hover while
// the 1 kg vehicle then accelerates upwards.
TEST(Controller, MassMismatchInClosedLoop) {
  struct Rows : RowSink {
    std::vector<double> u1, vz;
    void on_row(std::int64_t, double, const Vec12& x, const ControlOutput& c) override {
      u1.push_back(c.input.u1);
      vz.push_back(x[8]);
    }
  };
  Scenario sc;
  sc.duration = 0.01;
  sc.reference = setpoint_ref(Vec3(0.0, 0.0, 1.0), 0.0);
  sc.initial_state.position = Vec3(0.0, 0.0, 1.0);
  sc.disturbance.clear();
  sc.controller.model.mass = 1.2;
  Rows rows;
  (void)simulate(sc, &rows);
  ASSERT_GE(rows.u1.size(), 2u);
  EXPECT_NEAR(rows.u1[0], 1.2 * 9.81, 1e-12);
  const double expected_vz1 = (1.2 * 9.81 - 9.81) * 1e-3;  // drag on v = O(Ts²)
  EXPECT_NEAR(rows.vz[1], expected_vz1, 1e-6);
  // Matched model: stays at rest.
  sc.controller.model.mass = 1.0;
  Rows matched;
  (void)simulate(sc, &matched);
  EXPECT_NEAR(matched.vz[1], 0.0, 1e-15);
}

TEST(Controller, ThrustFloorEventsAreCountedAndResetClearsThem) {
  ControllerParams p;
  p.type = ControllerType::kPid;
  auto ctrl = make_controller(p);
  const ReferenceSample r = evaluate_reference(setpoint_ref(Vec3(0.0, 0.0, 1.0), 0.0), 0.0);
  Vec12 x = Vec12::Zero();
  x[2] = 100.0;  // far above: a_z = −Kp·99 → u_z < 0
  ControlOutput out;
  ctrl->compute(0.0, x, r, out);
  EXPECT_EQ(ctrl->events().thrust_floor, 1);
  EXPECT_EQ(out.input.force[2], p.thrust_floor);
  ctrl->advance(1e-3);
  ctrl->compute(1e-3, x, r, out);
  EXPECT_EQ(ctrl->events().thrust_floor, 2);
  ctrl->reset();
  EXPECT_EQ(ctrl->events().thrust_floor, 0);
}

// reset() brings every state back (integrals, z, λ1, filter).
TEST(Controller, ResetReproducesFreshController) {
  for (ControllerType type : kAllTypes) {
    ControllerParams p;
    p.type = type;
    auto ctrl = make_controller(p);
    ReferenceParams ref;
    Vec12 x = Vec12::Zero();
    x[0] = 0.2;
    x[7] = -0.1;
    ControlOutput first, again;
    ctrl->compute(0.0, x, evaluate_reference(ref, 0.0), first);
    for (int k = 1; k < 50; ++k) {
      ctrl->advance(1e-3);
      ctrl->compute(k * 1e-3, x, evaluate_reference(ref, k * 1e-3), again);
    }
    ctrl->advance(1e-3);
    ctrl->reset();
    ctrl->compute(0.0, x, evaluate_reference(ref, 0.0), again);
    EXPECT_EQ(again.input.u1, first.input.u1) << to_string(type);
    EXPECT_EQ(again.input.torque, first.input.torque) << to_string(type);
    EXPECT_EQ(again.lambda1, first.lambda1) << to_string(type);
  }
}

// The cascade's surfaces and gains: s = ė + I per axis, λ columns are the gains in use; the
// controller's λ2() after an update follows λ1 through eq. (13).
TEST(Controller, SurfaceAndGainsOutputs) {
  ControllerParams p;  // astsmc
  auto ctrl = make_controller(p);
  ReferenceParams ref;
  Vec12 x = Vec12::Zero();
  x[6] = 0.3;
  ControlOutput out;
  const ReferenceSample r = evaluate_reference(ref, 0.0);
  ctrl->compute(0.0, x, r, out);
  EXPECT_DOUBLE_EQ(out.s[0], 0.3 - r.vel[0]);
  EXPECT_DOUBLE_EQ(out.s[1], 0.0 - r.vel[1]);
  EXPECT_DOUBLE_EQ(out.s[2], 0.0 - r.vel[2]);
  EXPECT_EQ(out.lambda1, Vec6::Zero());
  EXPECT_EQ(out.lambda2, Vec6::Constant(7.25));
  ctrl->advance(1e-3);
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(ctrl->lambda2()[i], lambda2_of(ctrl->lambda1()[i], 1.0, 5.0), 1e-12);
  }
  EXPECT_NEAR(ctrl->lambda1()[0], 5e-3, 1e-15);  // s_x ≠ 0
  EXPECT_TRUE(ctrl->has_surface());
  EXPECT_TRUE(ctrl->has_gains());
  p.type = ControllerType::kPid;
  auto pid = make_controller(p);
  EXPECT_FALSE(pid->has_surface());
  EXPECT_FALSE(pid->has_gains());
}

}  // namespace
}  // namespace quadtwist
