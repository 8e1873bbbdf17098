// Tuning (docs/tuning.md), the library: the parameter mapping (log scale, slices), the
// penalties, and the optimizer reaching known optima — a synthetic objective with every
// algorithm, and a PID gain on a short setpoint response against a grid search.
#include "quadtwist/tune/tune.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "cli/output_files.hpp"

namespace quadtwist::tune {
namespace {

namespace fs = std::filesystem;

Parameter param(double lo, double hi, bool log) {
  Parameter p;
  p.path = p.key = "x";
  p.lower = lo;
  p.upper = hi;
  p.log = log;
  return p;
}

TEST(TuneMapping, LogScaleMapsEqualStepsToEqualRatios) {
  const Parameter p = param(0.01, 100.0, true);
  EXPECT_EQ(to_value(p, 0.0), 0.01);
  EXPECT_EQ(to_value(p, 1.0), 100.0);
  EXPECT_NEAR(to_value(p, 0.5), 1.0, 1e-12);
  EXPECT_NEAR(to_value(p, 0.25), 0.1, 1e-13);
  EXPECT_NEAR(to_unit(p, 10.0), 0.75, 1e-12);
  for (double y : {0.1, 0.33, 0.9}) EXPECT_NEAR(to_unit(p, to_value(p, y)), y, 1e-12);
  const Parameter q = param(-2.0, 6.0, false);
  EXPECT_EQ(to_value(q, 0.5), 2.0);
  EXPECT_EQ(to_unit(q, -2.0), 0.0);
  EXPECT_EQ(to_unit(q, 100.0), 1.0);  // clamped
  EXPECT_EQ(to_unit(q, std::nan("")), 0.5);
}

TEST(TuneMapping, AggregatesInFlightOrder) {
  const std::vector<double> v = {3, 1, 2, 10};
  EXPECT_EQ(aggregate(Aggregate::kMean, v), 4.0);
  EXPECT_EQ(aggregate(Aggregate::kMax, v), 10.0);
  EXPECT_NEAR(aggregate(Aggregate::kP95, v), 3 + 0.85 * 7, 1e-12);  // h = 3·0.95 = 2.85
}

std::string write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

TEST(TuneMapping, ASliceSetsEveryElementToOneValueAndKeepsTheOthers) {
  const test::TempDir d("tune_slice");
  const std::string f = write(d / "t.yaml",
                              "tune:\n  base: paper-deadband\n  parameters:\n"
                              "    controller.beta1[0:3]: [0.1, 20]\n"
                              "    controller.beta1[4]: {bounds: [1, 50], log: true}\n"
                              "    controller.alpha1: [0.2, 0.8]\n"
                              "  objective: {metric: itae_p}\n");
  const Tuning t = load_tuning(f, {"duration=1"});
  ASSERT_EQ(t.tunings.size(), 1u);
  const ControllerTuning& ct = t.tunings[0];
  ASSERT_EQ(ct.parameters.size(), 3u);
  EXPECT_TRUE(ct.parameters[1].log);
  const Scenario sc = tuned_scenario(t, ct, {7.25, 33.5, 0.375});
  for (int i = 0; i < 3; ++i) EXPECT_EQ(sc.controller.beta1[i], 7.25) << i;
  EXPECT_EQ(sc.controller.beta1[3], 10.0);
  EXPECT_EQ(sc.controller.beta1[4], 33.5);
  EXPECT_EQ(sc.controller.beta1[5], 10.0);
  EXPECT_EQ(sc.controller.alpha1, 0.375);
  // The start is the base value clamped into the bounds.
  const std::vector<double> x0 = base_values(ct);
  EXPECT_EQ(x0[0], 1.0);
  EXPECT_EQ(x0[1], 10.0);
  EXPECT_EQ(x0[2], 0.5);
}

TEST(TunePenalty, DivergedAndFailedFlightsGetAFinitePenalty) {
  const test::TempDir d("tune_penalty");
  // pid with kp = 3000 on x diverges (as in the campaign tests).
  const std::string f = write(d / "t.yaml",
                              "tune:\n  base: paper-deadband\n  controller: pid\n"
                              "  parameters: {'controller.kp[0]': [1000, 5000]}\n"
                              "  objective: {metric: steady_rmse_p, plus: {chattering_u1: 0}}\n"
                              "  evaluate_on: {campaign: {flights: 3, seed: 4, vary: "
                              "{vehicle.mass: {uniform: [0.9, 1.1]}}}}\n");
  const Tuning t = load_tuning(f, {"duration=2", "metrics.steady_after=1"});
  const Evaluation e = evaluate(t, t.evaluation, t.tunings[0], {3000.0}, sequential());
  EXPECT_TRUE(std::isfinite(e.objective));
  EXPECT_EQ(e.diverged, 3);
  EXPECT_GE(e.objective, kPenalty);
  EXPECT_LE(e.objective, 2 * kPenalty);
  for (const FlightOutcome& fo : e.flights) {
    EXPECT_EQ(fo.value, kPenalty * (1.0 + (2.0 - fo.diverged_at) / 2.0));
  }
  EXPECT_TRUE(std::isnan(e.parts[0]));  // no flight ran to the end
  // A finite but huge objective is capped below any divergence; NaN (0·∞ is skipped) never.
  Objective o{"itae_p", {{"chattering_u1", 1e30}}};
  EXPECT_EQ(score(o, true, 0.0, 2.0, {1.0, 1.0}).value, kPenalty);
  EXPECT_EQ(score(o, true, 0.0, 2.0, {std::numeric_limits<double>::quiet_NaN(), 1.0}).value,
            2 * kPenalty);
  EXPECT_EQ(score(Objective{"itae_p", {{"max_ep", 0.0}}}, true, 0.0, 2.0,
                  {0.5, std::numeric_limits<double>::infinity()})
                .value,
            0.5);
}

// f(x, y) = (x − 0.3)² + (log10 y − 0.5)²: the optimum x = 0.3, y = 10^0.5.
double synthetic(const std::vector<double>& v) {
  const double a = v[0] - 0.3, b = std::log10(v[1]) - 0.5;
  return a * a + b * b;
}

TEST(TuneOptimizer, EveryAlgorithmFindsTheSyntheticOptimum) {
  const std::vector<Parameter> ps = {param(-1.0, 2.0, false), param(0.1, 100.0, true)};
  for (const std::string& alg : algorithm_names()) {
    Optimizer o{alg, is_global(alg) ? 1500 : 200, 7};
    const OptimizationResult r = minimize(ps, {1.5, 50.0}, o, synthetic);
    ASSERT_FALSE(r.f.empty()) << alg;
    EXPECT_LE(r.f.size(), static_cast<std::size_t>(o.max_evaluations)) << alg;
    const double tol = is_global(alg) ? 0.03 : 1e-3;
    EXPECT_NEAR(r.x[r.best][0], 0.3, tol) << alg << " " << r.nlopt_status;
    EXPECT_NEAR(std::log10(r.x[r.best][1]), 0.5, tol) << alg;
    for (std::size_t i = 0; i < r.f.size(); ++i) EXPECT_LE(r.f[r.best], r.f[i]);
  }
}

TEST(TuneOptimizer, TheSameSeedGivesTheSameHistoryAndStopEndsIt) {
  const std::vector<Parameter> ps = {param(-1.0, 2.0, false), param(0.1, 100.0, true)};
  for (const std::string& alg : {std::string("crs2"), std::string("isres")}) {
    const OptimizationResult a = minimize(ps, {1.5, 50.0}, {alg, 60, 3}, synthetic);
    const OptimizationResult b = minimize(ps, {1.5, 50.0}, {alg, 60, 3}, synthetic);
    const OptimizationResult c = minimize(ps, {1.5, 50.0}, {alg, 60, 4}, synthetic);
    EXPECT_EQ(a.f.size(), 60u) << alg;  // the budget is exact even where NLopt overshoots
    EXPECT_EQ(a.x, b.x) << alg;
    EXPECT_EQ(a.f, b.f) << alg;
    EXPECT_NE(a.x, c.x) << alg;
  }
  int calls = 0;
  const OptimizationResult s =
      minimize(ps, {1.5, 50.0}, {"bobyqa", 100, 1}, synthetic, [&] { return ++calls > 5; });
  EXPECT_TRUE(s.stopped);
  EXPECT_EQ(s.f.size(), 5u);
}

TEST(TuneOptimizer, APidGainOnASetpointResponseMatchesAGridSearch) {
  const test::TempDir d("tune_pid");
  write(d / "step.yaml",
        "name: pid-step\nduration: 3\nreference: {type: setpoint, position: [1, 0, 1], yaw: "
        "{type: constant, value: 0}}\ndisturbance: []\ncontroller: {type: pid}\nmetrics: "
        "{steady_after: 1}\n");
  const std::string f = write(d / "t.yaml",
                              "tune:\n  base: step.yaml\n  parameters:\n"
                              "    controller.kd[0:3]: {bounds: [0.5, 20], log: true}\n"
                              "  objective: {metric: itae_p}\n"
                              "  optimizer: {algorithm: bobyqa, max_evaluations: 30}\n");
  const Tuning t = load_tuning(f, {});
  const ControllerTuning& ct = t.tunings[0];
  auto J = [&](double kd) { return evaluate(t, t.evaluation, ct, {kd}, sequential()).objective; };
  // Grid search in log space, then a finer one around its best point.
  double best_kd = 0, best = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= 30; ++i) {
    const double kd = to_value(ct.parameters[0], i / 30.0);
    if (const double j = J(kd); j < best) {
      best = j;
      best_kd = kd;
    }
  }
  const double y0 = to_unit(ct.parameters[0], best_kd);
  for (int i = -10; i <= 10; ++i) {
    const double kd = to_value(ct.parameters[0], std::clamp(y0 + i / 300.0, 0.0, 1.0));
    if (const double j = J(kd); j < best) {
      best = j;
      best_kd = kd;
    }
  }
  ASSERT_GT(best_kd, 0.5);  // an interior optimum
  ASSERT_LT(best_kd, 20.0);
  const OptimizationResult r =
      minimize(ct.parameters, base_values(ct), t.optimizer, [&](const auto& x) { return J(x[0]); });
  EXPECT_LE(r.f.size(), 30u);
  EXPECT_NEAR(std::log(r.x[r.best][0]), std::log(best_kd), 0.02) << best_kd;
  EXPECT_LE(r.f[r.best], best * (1 + 1e-4));
}

}  // namespace
}  // namespace quadtwist::tune
