// Faults (docs/realistic-world.md#faults) in the actuators and through the simulator: the
// analytic wrench change of a weakened or dead rotor, the thrust cap of a sagging battery,
// a sensor dropout holding exactly the sample before it began, the activation times, and
// faults that never act leaving every bit of the run unchanged.
#include "quadtwist/faults/faults.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "quadtwist/actuators/rotors.hpp"
#include "quadtwist/io/scenario_io.hpp"
#include "quadtwist/sim/simulator.hpp"

namespace quadtwist {
namespace {

/// Every sample's true state and layer quantities.
struct Recorder : RowSink {
  std::vector<Vec12> x;
  std::vector<LayerRow> layer;
  std::vector<Vec4> u;
  void on_row(std::int64_t, double, const Vec12&, const ControlOutput&) override {}
  void on_sample(std::int64_t, double, const Vec12& s, const ControlOutput& c,
                 const LayerRow& l) override {
    x.push_back(s);
    layer.push_back(l);
    u.emplace_back(c.input.u1, c.input.torque[0], c.input.torque[1], c.input.torque[2]);
  }
};

struct FlownRun {
  Recorder rec;
  RunResult res;
};

FlownRun run(const std::string& yaml, const std::vector<std::string>& sets = {}) {
  FlownRun r;
  const Scenario sc = parse_scenario(yaml, "test.yaml", sets);
  r.res = simulate(sc, nullptr, nullptr, &r.rec);
  return r;
}

// A short flight through rotors without motor lag: the thrust at row k is what sample k−1
// commanded, as delivered at sample k.
const std::string kRotors = "duration: 1.0\nactuators: {model: rotors, time_constant: 0}\n";

ActuatorParams rotor_params(double tau) {
  ActuatorParams p;
  p.model = ActuatorModel::kRotors;
  p.time_constant = tau;
  return p;
}

TEST(FaultActuators, DeadRotorChangesTheWrenchByBTimesEMinusOneTimesF) {
  for (const double e2 : {0.0, 0.7}) {
    Rotors nominal(rotor_params(0.0)), faulty(rotor_params(0.0));
    const Vec4 u(9.81, 0.01, -0.02, 0.003);
    const Vec4 e(1.0, e2, 1.0, 1.0);
    faulty.set_faults(e, 1.0);
    const Allocation a = nominal.command(u);
    const Allocation af = faulty.command(u);
    // The allocation does not know: same thrusts, same wrench, same saturation.
    EXPECT_EQ(af.thrust, a.thrust);
    EXPECT_EQ(af.wrench, a.wrench);
    const Vec4 w = nominal.advance(1e-3);
    const Vec4 wf = faulty.advance(1e-3);
    const Vec4 f = nominal.thrust();
    const Vec4 expected = nominal.mixer().wrench((e - Vec4::Ones()).cwiseProduct(f));
    for (int i = 0; i < 4; ++i) {
      EXPECT_NEAR(wf[i] - w[i], expected[i], 1e-12) << "e2 " << e2 << " component " << i;
    }
    // Rotor 2 delivers e2·f2, the others all of theirs (the motor spins as commanded).
    EXPECT_DOUBLE_EQ(faulty.thrust()[1], e2 * f[1]);
    EXPECT_EQ(faulty.thrust()[0], f[0]);
    // By hand for e2 = 0 (X layout, a = arm/√2): u1 loses f2, u2 and u3 gain a·f2, u4 c·f2.
    if (e2 == 0.0) {
      const double a_arm = 0.165 / std::sqrt(2.0);
      EXPECT_NEAR(wf[0] - w[0], -f[1], 1e-12);
      EXPECT_NEAR(wf[1] - w[1], a_arm * f[1], 1e-12);
      EXPECT_NEAR(wf[2] - w[2], a_arm * f[1], 1e-12);
      EXPECT_NEAR(wf[3] - w[3], 0.02 * f[1], 1e-12);
    }
  }
}

TEST(FaultActuators, ThrustLimitCapsTheCommandNotTheAllocation) {
  Rotors r(rotor_params(0.0));
  r.set_faults(Vec4::Ones(), 0.5);
  const Vec4 u(19.0, 0.0, 0.0, 0.0);  // 4.75 N per rotor, above the cap of 2.5 N
  const Allocation& a = r.command(u);
  EXPECT_NEAR(a.thrust.sum(), 19.0, 1e-12);  // the allocation keeps the nominal f_max
  EXPECT_FALSE(a.saturated);
  r.advance(1e-3);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(r.thrust()[i], 2.5, 1e-12);
  EXPECT_NEAR(r.wrench()[0], 10.0, 1e-12);
}

TEST(FaultSchedule, OverlapsTakeTheSmallestAndSpansAreTheSamplesTimes) {
  std::vector<FaultParams> f(4);
  f[0].type = FaultType::kRotor;
  f[0].rotor = 3;
  f[0].effectiveness = 0.8;
  f[0].t_start = 0.2;
  f[1] = f[0];
  f[1].effectiveness = 0.5;
  f[1].t_start = 0.3;
  f[1].t_end = 0.4;
  f[2].type = FaultType::kThrustLimit;
  f[2].scale = 0.9;
  f[3].type = FaultType::kThrustLimit;
  f[3].scale = 0.6;
  f[3].t_start = 0.25;
  f[3].t_end = 0.35;
  FaultSchedule s(f);
  EXPECT_EQ(s.begin_sample(0.1).effectiveness, Vec4::Ones());
  EXPECT_EQ(s.begin_sample(0.1).thrust_scale, 0.9);
  EXPECT_EQ(s.begin_sample(0.2).effectiveness[2], 0.8);
  EXPECT_EQ(s.begin_sample(0.3).effectiveness[2], 0.5);
  EXPECT_EQ(s.begin_sample(0.3).thrust_scale, 0.6);
  EXPECT_EQ(s.begin_sample(0.4).effectiveness[2], 0.8);
  EXPECT_EQ(s.begin_sample(0.4).thrust_scale, 0.9);
  ASSERT_EQ(s.spans().size(), 4u);
  EXPECT_EQ(*s.spans()[0].active_from, 0.2);
  EXPECT_FALSE(s.spans()[0].active_until.has_value());
  EXPECT_EQ(*s.spans()[1].active_from, 0.3);
  EXPECT_EQ(*s.spans()[1].active_until, 0.4);
  EXPECT_EQ(*s.spans()[2].active_from, 0.1);
  EXPECT_EQ(*s.spans()[3].active_from, 0.3);
  EXPECT_EQ(*s.spans()[3].active_until, 0.4);
}

TEST(FaultSchedule, DropoutHoldsThePreviousSampleAndSampleZeroItsOwn) {
  std::vector<FaultParams> f(2);
  f[0].type = FaultType::kSensorDropout;
  f[0].channel = FaultChannel::kVelocity;
  f[0].t_end = 2.0;  // active at sample 0
  f[1].type = FaultType::kSensorDropout;
  f[1].channel = FaultChannel::kRates;
  f[1].t_start = 3.0;
  f[1].t_end = 5.0;
  FaultSchedule s(f);
  std::vector<Vec12> seen;
  for (int k = 0; k < 7; ++k) {
    Vec12 y = Vec12::Constant(10.0 * k);
    s.begin_sample(static_cast<double>(k));
    s.hold_dropouts(y);
    seen.push_back(y);
  }
  for (int k = 0; k < 7; ++k) {
    EXPECT_EQ(seen[k][0], 10.0 * k);                           // position: never dropped
    EXPECT_EQ(seen[k][6], k < 2 ? 0.0 : 10.0 * k);             // velocity: sample 0's Y
    EXPECT_EQ(seen[k][9], k >= 3 && k < 5 ? 20.0 : 10.0 * k);  // rates: Y_2 during [3, 5)
  }
}

TEST(FaultSimulation, ARotorFaultChangesTheDeliveredWrenchAtItsFirstSample) {
  // Up to the first faulted sample both runs are the same; there the thrusts delivered at
  // t_k are e·f of the nominal run's, so the wrench differs by B·(e−1)·f.
  const FlownRun nominal = run(kRotors);
  const FlownRun dead =
      run(kRotors + "faults: [{type: rotor, rotor: 4, effectiveness: 0, t_start: 0.5}]\n");
  const std::size_t k0 = 500;
  ASSERT_GT(dead.rec.x.size(), k0 + 1);
  EXPECT_EQ(dead.rec.x[k0], nominal.rec.x[k0]);
  const Vec4 f = nominal.rec.layer[k0].rotor_thrust;
  const Vec4 e(1.0, 1.0, 1.0, 0.0);
  EXPECT_EQ(dead.rec.layer[k0].rotor_thrust, e.cwiseProduct(f));
  const Mixer b(RotorLayout::kX, 0.165, 0.02);
  const Vec4 du = dead.rec.layer[k0].u_act - nominal.rec.layer[k0].u_act;
  const Vec4 expected = b.wrench((e - Vec4::Ones()).cwiseProduct(f));
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(du[i], expected[i], 1e-12) << i;
  // The allocation is not told: at k0 the same allocated wrench.
  EXPECT_EQ(dead.rec.layer[k0].u_alloc, nominal.rec.layer[k0].u_alloc);
  EXPECT_NE(dead.rec.x[k0 + 1], nominal.rec.x[k0 + 1]);
  ASSERT_EQ(dead.res.faults.size(), 1u);
  EXPECT_EQ(*dead.res.faults[0].active_from, 0.5);
  EXPECT_FALSE(dead.res.faults[0].active_until.has_value());
}

TEST(FaultSimulation, AThrustLimitCapsTheSumOfTheRotorThrusts) {
  const FlownRun r =
      run(kRotors + "faults: [{type: thrust_limit, scale: 0.3, t_start: 0.2, t_end: 0.6}]\n");
  const double cap = 0.3 * 5.0;  // scale · k_η ω_max²
  bool binding = false;
  ASSERT_EQ(r.rec.layer.size(), 1000u);
  for (std::size_t k = 201; k <= 600; ++k) {  // delivers what samples 200 … 599 commanded
    const Vec4& f = r.rec.layer[k].rotor_thrust;
    EXPECT_LE(f.sum(), 4.0 * cap + 1e-12) << k;
    EXPECT_LE(f.maxCoeff(), cap + 1e-12) << k;
    binding = binding || std::abs(f.maxCoeff() - cap) < 1e-12;
  }
  EXPECT_TRUE(binding);  // hover needs ~2.45 N per rotor: the cap binds
  EXPECT_GT(r.rec.layer[200].rotor_thrust.sum(), 4.0 * cap);  // before: not capped
  EXPECT_EQ(*r.res.faults[0].active_from, 0.2);
  EXPECT_EQ(*r.res.faults[0].active_until, 0.6);
}

TEST(FaultSimulation, ADropoutHoldsExactlyThePreDropoutSampleOfNoisyDelayedSensors) {
  const std::string base =
      "duration: 0.3\nsensors: {model: noisy, position: {rate: 1000, delay: 0.002},"
      " velocity: {rate: 500, delay: 0.004}}\n";
  const FlownRun nominal = run(base);
  // Position: two overlapping dropouts act as one, [0.1, 0.2): Y_{k0−1} throughout.
  const FlownRun drop =
      run(base +
          "faults: [{type: sensor_dropout, channel: position, t_start: 0.1, t_end: 0.15},"
          " {type: sensor_dropout, channel: position, t_start: 0.12, t_end: 0.2}]\n");
  const std::size_t k0 = 100;
  ASSERT_EQ(drop.rec.layer.size(), 300u);
  for (std::size_t k = 0; k < k0; ++k) {
    ASSERT_EQ(drop.rec.layer[k].measured, nominal.rec.layer[k].measured) << k;
  }
  const Vec3 held = nominal.rec.layer[k0 - 1].measured.head<3>();
  EXPECT_NE(held, nominal.rec.layer[k0].measured.head<3>());  // noisy: every sample differs
  for (std::size_t k = k0; k < 200; ++k) {
    EXPECT_EQ(drop.rec.layer[k].measured.head<3>(), held) << k;
  }
  EXPECT_NE(drop.rec.layer[200].measured.head<3>(), held);
  // The other channels go on (attitude at k0 is still the nominal run's).
  EXPECT_EQ(drop.rec.layer[k0].measured.segment<3>(3),
            nominal.rec.layer[k0].measured.segment<3>(3));
  // Velocity from sample 0: sample 0's Y for k < 10, then the sensors again.
  const FlownRun drop0 =
      run(base + "faults: [{type: sensor_dropout, channel: velocity, t_end: 0.01}]\n");
  const Vec3 y0 = nominal.rec.layer[0].measured.segment<3>(6);
  for (std::size_t k = 0; k < 10; ++k) {
    EXPECT_EQ(drop0.rec.layer[k].measured.segment<3>(6), y0) << k;
  }
  EXPECT_NE(drop0.rec.layer[10].measured.segment<3>(6), y0);
}

TEST(FaultSimulation, FaultsThatNeverActChangeNoBit) {
  const std::string base =
      "duration: 0.5\nactuators: {model: rotors}\nsensors: {model: noisy}\n"
      "wind: {turbulence: {model: dryden}}\n";
  const FlownRun nominal = run(base);
  for (const std::string faults : {"faults: []\n", "faults: null\n",
                                   "faults: [{type: rotor, rotor: 1, effectiveness: 1},"
                                   " {type: thrust_limit, scale: 1}]\n",
                                   "faults: [{type: rotor, rotor: 2, effectiveness: 0, t_start: 9},"
                                   " {type: thrust_limit, scale: 0.1, t_start: 0.6},"
                                   " {type: sensor_dropout, channel: rates, t_start: 0.5}]\n"}) {
    SCOPED_TRACE(faults);
    const FlownRun r = run(base + faults);
    ASSERT_EQ(r.rec.x.size(), nominal.rec.x.size());
    for (std::size_t k = 0; k < r.rec.x.size(); ++k) {
      ASSERT_EQ(r.rec.x[k], nominal.rec.x[k]) << k;
      ASSERT_EQ(r.rec.u[k], nominal.rec.u[k]) << k;
      ASSERT_EQ(r.rec.layer[k].rotor_thrust, nominal.rec.layer[k].rotor_thrust) << k;
      ASSERT_EQ(r.rec.layer[k].measured, nominal.rec.layer[k].measured) << k;
    }
    EXPECT_EQ(r.res.final_state, nominal.res.final_state);
  }
}

}  // namespace
}  // namespace quadtwist
