#include "quadtwist/sim/simulator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "quadtwist/control/controller.hpp"
#include "quadtwist/io/scenario_io.hpp"

namespace quadtwist {
namespace {

// The `paper` preset of docs/scenario-reference.md, built by hand from the struct defaults plus the
// disturbance.
Scenario paper() {
  Scenario sc;
  DisturbanceTerm d;
  d.type = DisturbanceType::kSine;
  d.amplitude.setConstant(0.5);
  d.omega << 0.5, 0.5, 0.5, 1.0, 1.0, 1.0;
  sc.disturbance = {d};
  return sc;
}

struct Row {
  std::int64_t k;
  double t;
  Vec12 x;
  ControlOutput c;
};

struct RecordingSink : RowSink {
  std::vector<Row> rows;
  void on_row(std::int64_t k, double t, const Vec12& x, const ControlOutput& c) override {
    rows.push_back({k, t, x, c});
  }
};

// Guards the hand-built scenario: it is the preset the loader resolves.
TEST(Simulator, HandBuiltPaperScenarioMatchesPreset) {
  const Scenario loaded = load_scenario("paper").scenario;
  Scenario a = paper(), b = loaded;
  a.duration = b.duration = 1.0;
  RecordingSink ra, rb;
  (void)simulate(a, &ra);
  (void)simulate(b, &rb);
  ASSERT_EQ(ra.rows.size(), rb.rows.size());
  for (std::size_t k = 0; k < ra.rows.size(); ++k) {
    ASSERT_EQ(ra.rows[k].x, rb.rows[k].x) << k;
    ASSERT_EQ(ra.rows[k].c.input.u1, rb.rows[k].c.input.u1) << k;
  }
  EXPECT_EQ(loaded.duration, 20.0);
}

// docs/controller.md#astsmc: the `paper` preset diverges at t ≈ 15.4 s.
TEST(Simulator, PaperPresetDiverges) {
  const RunResult res = simulate(paper());
  EXPECT_EQ(res.status, RunStatus::kDiverged);
  EXPECT_GE(res.diverged_at, 15.0);
  EXPECT_LE(res.diverged_at, 15.8);
  EXPECT_FALSE(res.reason.empty());
  EXPECT_GT(res.events.thrust_floor, 0);  // the floor saturates before divergence
}

// docs/controller.md#astsmc: with coupling none (paper-eq1) the same controller tracks.
TEST(Simulator, PaperEq1Tracks) {
  Scenario sc = paper();
  sc.coupling = Coupling::kNone;
  const RunResult res = simulate(sc);
  ASSERT_EQ(res.status, RunStatus::kOk) << res.reason;
  ASSERT_TRUE(res.metrics.settling_time.has_value());
  EXPECT_GE(*res.metrics.settling_time, 2.0);
  EXPECT_LE(*res.metrics.settling_time, 2.7);
  for (int i = 0; i < 3; ++i)
    EXPECT_LT(res.metrics.axes[static_cast<std::size_t>(i)].rmse_steady, 1e-3);
  // Known defect (docs/controller.md#astsmc): with μ = 0, λ1 grows by ω1 √(γ1/2) per second.
  EXPECT_NEAR(res.metrics.lambda1_final[0], 5.0 * 20.0, 0.5);
}

// docs/controller.md#astsmc: adaptation shtessel with μ = 0.05 (paper-deadband) stabilises the
// cascade.
TEST(Simulator, PaperDeadbandIsStable) {
  Scenario sc = paper();
  sc.controller.adaptation = Adaptation::kShtessel;
  sc.controller.mu.setConstant(0.05);
  RecordingSink sink;
  const RunResult res = simulate(sc, &sink);
  ASSERT_EQ(res.status, RunStatus::kOk) << res.reason;
  ASSERT_TRUE(res.metrics.settling_time.has_value());
  EXPECT_GE(*res.metrics.settling_time, 2.0);
  EXPECT_LE(*res.metrics.settling_time, 2.7);
  for (int i = 0; i < 3; ++i)
    EXPECT_LT(res.metrics.axes[static_cast<std::size_t>(i)].rmse_steady, 0.01);

  // The run's metrics are those of its rows (decimation 1): e = x − desired.
  ASSERT_EQ(static_cast<std::int64_t>(sink.rows.size()), res.metrics.samples);
  const double ts = sc.sample_time;
  for (int i = 0; i < 6; ++i) {
    double sq = 0.0, iae = 0.0;
    for (const Row& r : sink.rows) {
      const double e = r.x[i] - r.c.desired[i];
      sq += e * e;
      iae += std::abs(e) * ts;
    }
    const AxisMetrics& m = res.metrics.axes[static_cast<std::size_t>(i)];
    EXPECT_NEAR(m.rmse, std::sqrt(sq / static_cast<double>(sink.rows.size())),
                1e-12 + 1e-9 * m.rmse);
    EXPECT_NEAR(m.iae, iae, 1e-9 * (1.0 + iae));
  }
  double tv = 0.0;
  for (std::size_t k = 1; k < sink.rows.size(); ++k) {
    tv += std::abs(sink.rows[k].c.input.u1 - sink.rows[k - 1].c.input.u1);
  }
  EXPECT_NEAR(res.metrics.chattering[0], tv / sc.duration, 1e-9 * (1.0 + tv));
}

// docs/model.md#discrete-time-execution step order: row k at t_k = k·Ts holds X_k, the gains before
// the k-th update (row 0: λ1_init), and X_{k+1} is RK4 over [t_k, t_k + Ts] with U_k held.
TEST(Simulator, StepOrderAndZeroOrderHold) {
  Scenario sc = paper();
  sc.duration = 0.5;
  sc.controller.lambda1_init << 0.3, 0.4, 0.5, 0.6, 0.7, 0.8;
  sc.controller.mu.setConstant(0.02);
  sc.initial_state.velocity = Vec3(0.1, -0.2, 0.05);
  RecordingSink sink;
  const RunResult res = simulate(sc, &sink);
  ASSERT_EQ(res.status, RunStatus::kOk);
  const std::int64_t n = 500;
  ASSERT_EQ(static_cast<std::int64_t>(sink.rows.size()), n);
  const double ts = sc.sample_time;
  const DisturbanceModel dist(sc.disturbance);
  EXPECT_EQ(sink.rows[0].x, sc.initial_state.state());
  EXPECT_EQ(sink.rows[0].c.lambda1, sc.controller.lambda1_init);
  Vec6 rate;
  for (int i = 0; i < 6; ++i)
    rate[i] = sc.controller.omega1[i] * std::sqrt(sc.controller.gamma1[i] / 2.0);
  int grew = 0, frozen = 0;
  for (std::int64_t k = 0; k < n; ++k) {
    const Row& r = sink.rows[static_cast<std::size_t>(k)];
    ASSERT_EQ(r.k, k);
    ASSERT_EQ(r.t, static_cast<double>(k) * ts);
    for (int i = 0; i < 6; ++i) {
      ASSERT_NEAR(r.c.lambda2[i], lambda2_of(r.c.lambda1[i], 1.0, 5.0), 1e-12);
    }
    const Vec12 next = rk4_step(sc.vehicle, sc.coupling, r.x, r.c.input, r.t, ts, dist);
    const Vec6 l1_next = k + 1 < n ? sink.rows[static_cast<std::size_t>(k + 1)].c.lambda1
                                   : res.metrics.lambda1_final;
    const Vec12 x_next = k + 1 < n ? sink.rows[static_cast<std::size_t>(k + 1)].x : res.final_state;
    ASSERT_LT((x_next - next).norm(), 1e-12 * (1.0 + next.norm())) << k;
    for (int i = 0; i < 6; ++i) {
      const bool out = std::abs(r.c.s[i]) > 0.02;
      (out ? grew : frozen) += 1;
      ASSERT_NEAR(l1_next[i], r.c.lambda1[i] + (out ? ts * rate[i] : 0.0), 1e-12) << k << " " << i;
    }
  }
  EXPECT_GT(grew, 0);
  EXPECT_GT(frozen, 0);
  EXPECT_EQ(res.final_time, 0.5);
  EXPECT_EQ(res.samples_run, n);
}

// With substeps = 3 the plant takes three RK4 steps of Ts/3 per sample, input held.
TEST(Simulator, SubstepsIntegrateWithHeldInput) {
  Scenario sc = paper();
  sc.duration = 0.05;
  sc.substeps = 3;
  RecordingSink sink;
  (void)simulate(sc, &sink);
  ASSERT_EQ(sink.rows.size(), 50u);
  const DisturbanceModel dist(sc.disturbance);
  const double h = sc.sample_time / 3.0;
  for (std::size_t k = 0; k + 1 < sink.rows.size(); ++k) {
    Vec12 x = sink.rows[k].x;
    for (int j = 0; j < 3; ++j) {
      x = rk4_step(sc.vehicle, sc.coupling, x, sink.rows[k].c.input, sink.rows[k].t + j * h, h,
                   dist);
    }
    ASSERT_LT((sink.rows[k + 1].x - x).norm(), 1e-12 * (1.0 + x.norm())) << k;
  }
}

// N = round(duration/Ts); decimation logs every n-th sample, metrics still take all.
TEST(Simulator, SampleCountAndDecimation) {
  for (double duration : {0.2996, 0.3004}) {
    Scenario sc = paper();
    sc.duration = duration;
    RecordingSink all;
    const RunResult res = simulate(sc, &all);
    EXPECT_EQ(all.rows.size(), 300u) << duration;
    EXPECT_EQ(res.samples_run, 300);
    EXPECT_EQ(res.metrics.samples, 300);
    EXPECT_NEAR(res.final_time, 0.3, 1e-15);

    sc.decimation = 7;
    RecordingSink dec;
    const RunResult rd = simulate(sc, &dec);
    ASSERT_EQ(dec.rows.size(), 43u);  // k = 0, 7, …, 294
    for (std::size_t j = 0; j < dec.rows.size(); ++j) {
      const Row& r = dec.rows[j];
      ASSERT_EQ(r.k, static_cast<std::int64_t>(7 * j));
      const Row& full = all.rows[7 * j];
      EXPECT_EQ(r.t, full.t);
      EXPECT_EQ(r.x, full.x);
      EXPECT_EQ(r.c.input.u1, full.c.input.u1);
    }
    EXPECT_EQ(rd.metrics.samples, 300);
    EXPECT_EQ(rd.metrics.axes[0].rmse, res.metrics.axes[0].rmse);
    EXPECT_EQ(rd.final_state, res.final_state);
  }
}

TEST(Simulator, RunsAreBitIdentical) {
  Scenario sc = paper();
  sc.duration = 3.0;
  RecordingSink a, b;
  const RunResult ra = simulate(sc, &a);
  const RunResult rb = simulate(sc, &b);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (std::size_t k = 0; k < a.rows.size(); ++k) {
    ASSERT_EQ(a.rows[k].x, b.rows[k].x);
    ASSERT_EQ(a.rows[k].c.input.u1, b.rows[k].c.input.u1);
    ASSERT_EQ(a.rows[k].c.input.torque, b.rows[k].c.input.torque);
    ASSERT_EQ(a.rows[k].c.s, b.rows[k].c.s);
    ASSERT_EQ(a.rows[k].c.lambda1, b.rows[k].c.lambda1);
    ASSERT_EQ(a.rows[k].c.desired, b.rows[k].c.desired);
  }
  EXPECT_EQ(ra.final_state, rb.final_state);
  EXPECT_EQ(ra.metrics.chattering, rb.metrics.chattering);
}

// Divergence: ‖e_p‖ > 1e3 m. The failing sample is not logged; the last logged row is still
// within the limit and the next RK4 step leaves it.
TEST(Simulator, DivergenceOnPositionError) {
  Scenario sc = paper();
  sc.duration = 5.0;
  DisturbanceTerm kick;
  kick.type = DisturbanceType::kStep;
  kick.offset[kZ] = 1e6;
  kick.t_on[kZ] = 0.01;
  sc.disturbance.push_back(kick);
  RecordingSink sink;
  const RunResult res = simulate(sc, &sink);
  ASSERT_EQ(res.status, RunStatus::kDiverged);
  EXPECT_FALSE(res.reason.empty());
  EXPECT_LT(res.diverged_at, 0.1);
  EXPECT_NEAR(res.diverged_at, static_cast<double>(res.samples_run) * sc.sample_time, 1e-15);
  ASSERT_EQ(static_cast<std::int64_t>(sink.rows.size()), res.samples_run);
  const Row& last = sink.rows.back();
  EXPECT_LT(last.t, res.diverged_at);
  const Vec3 pd_last = evaluate_reference(sc.reference, last.t).pos;
  EXPECT_LE((last.x.head<3>() - pd_last).norm(), 1e3);
  const Vec12 next = rk4_step(sc.vehicle, sc.coupling, last.x, last.c.input, last.t, sc.sample_time,
                              DisturbanceModel(sc.disturbance));
  const Vec3 pd = evaluate_reference(sc.reference, res.diverged_at).pos;
  EXPECT_GT((next.head<3>() - pd).norm(), 1e3);
  EXPECT_EQ(res.metrics.samples, res.samples_run);
}

// Divergence: |angle| > 10 rad.
TEST(Simulator, DivergenceOnAngle) {
  Scenario sc = paper();
  sc.duration = 5.0;
  sc.coupling = Coupling::kNone;
  DisturbanceTerm spin;
  spin.type = DisturbanceType::kStep;
  spin.offset[kPhi] = 1e5;
  sc.disturbance.push_back(spin);
  RecordingSink sink;
  const RunResult res = simulate(sc, &sink);
  ASSERT_EQ(res.status, RunStatus::kDiverged);
  EXPECT_FALSE(res.reason.empty());
  ASSERT_EQ(static_cast<std::int64_t>(sink.rows.size()), res.samples_run);
  for (const Row& r : sink.rows) EXPECT_LE(std::abs(r.x[kPhi]), 10.0);
  EXPECT_LT(res.diverged_at, 0.1);
}

// Divergence: a non-finite state at k = 0 stops before anything is logged.
TEST(Simulator, DivergenceOnNonFiniteState) {
  Scenario sc = paper();
  sc.duration = 1.0;
  sc.initial_state.velocity[1] = std::numeric_limits<double>::quiet_NaN();
  RecordingSink sink;
  const RunResult res = simulate(sc, &sink);
  EXPECT_EQ(res.status, RunStatus::kDiverged);
  EXPECT_EQ(res.diverged_at, 0.0);
  EXPECT_EQ(res.samples_run, 0);
  EXPECT_TRUE(sink.rows.empty());
  EXPECT_FALSE(res.reason.empty());
}

}  // namespace
}  // namespace quadtwist
