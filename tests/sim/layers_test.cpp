// The realistic-world layers through the simulator (docs/model.md#discrete-time-execution,
// docs/realistic-world.md#wind, docs/realistic-world.md#rotors-and-motors,
// docs/realistic-world.md#sensors, docs/realistic-world.md#random-numbers): determinism, which
// columns a seed may change, independence of the noise sources, the layers-off world being the
// paper's bit for bit, ideal-like rotors matching ideal actuators, a replay of the step order from
// the logged rows, and the layer metrics.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

#include "cli/output_files.hpp"
#include "quadtwist/control/controller.hpp"
#include "quadtwist/io/results.hpp"
#include "quadtwist/io/scenario_io.hpp"
#include "quadtwist/sim/simulator.hpp"
#include "test_util.hpp"

namespace quadtwist {
namespace {

struct SimRun {
  std::vector<std::string> names;
  std::vector<std::vector<double>> cols;
  RunResult res;
  [[nodiscard]] bool has(const std::string& n) const {
    return std::find(names.begin(), names.end(), n) != names.end();
  }
  [[nodiscard]] const std::vector<double>& col(const std::string& n) const {
    const auto it = std::find(names.begin(), names.end(), n);
    EXPECT_NE(it, names.end()) << "no column " << n;
    if (it == names.end()) {
      static const std::vector<double> kEmpty;
      return kEmpty;
    }
    return cols[static_cast<std::size_t>(it - names.begin())];
  }
};

SimRun run(const Scenario& sc) {
  const auto ctrl = make_controller(sc.controller);
  ColumnRecorder rec(layers_of(sc), ctrl->has_surface(), ctrl->has_gains());
  SimRun r;
  r.res = simulate(sc, &rec);
  r.names = rec.names();
  r.cols = rec.columns();
  return r;
}

Scenario preset(const std::string& name, std::vector<std::string> sets) {
  return load_scenario(name, sets).scenario;
}

// Bit-identical (NaN equal to NaN: the columns a controller does not have).
bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

std::size_t rows_differing(const std::vector<double>& a, const std::vector<double>& b) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    n += std::memcmp(&a[i], &b[i], sizeof(double)) != 0;
  }
  return n;
}

const std::vector<std::string> kWindCols = {"wind_x", "wind_y", "wind_z"};
const std::vector<std::string> kStateCols = {"x",  "y",  "z",  "phi",  "theta",  "psi",
                                             "vx", "vy", "vz", "dphi", "dtheta", "dpsi"};
const char* const kU[] = {"u1", "u2", "u3", "u4"};
const char* const kUAct[] = {"u1_act", "u2_act", "u3_act", "u4_act"};
const char* const kUAlloc[] = {"u1_alloc", "u2_alloc", "u3_alloc", "u4_alloc"};
const char* const kF[] = {"f1", "f2", "f3", "f4"};
const std::vector<std::string> kDeterministicCols = {"t", "x_d", "y_d", "z_d", "psi_d"};

std::vector<std::string> measured_cols() {
  std::vector<std::string> c;
  for (const auto& s : kStateCols) c.push_back("y_" + s);
  return c;
}

TEST(LayersOf, FlagsFollowTheScenario) {
  const Scenario paper = preset("paper", {});
  const LayerRow off = layers_of(paper);
  EXPECT_FALSE(off.wind_on || off.rotors_on || off.sensors_on);
  const LayerRow wind = layers_of(preset("paper-wind", {}));
  EXPECT_TRUE(wind.wind_on);
  EXPECT_FALSE(wind.rotors_on || wind.sensors_on);
  const LayerRow all = layers_of(preset("paper-realistic", {}));
  EXPECT_TRUE(all.wind_on && all.rotors_on && all.sensors_on);
  // Columns: base, then wind, rotors, measured (docs/metrics.md#outputs-of-a-run).
  const auto cols = timeseries_columns(all);
  const auto base = timeseries_columns();
  ASSERT_EQ(cols.size(), base.size() + 3 + 12 + 12);
  EXPECT_EQ(cols[base.size()], "wind_x");
  EXPECT_EQ(cols[base.size() + 3], "f1");
  EXPECT_EQ(cols[base.size() + 7], "u1_alloc");
  EXPECT_EQ(cols[base.size() + 11], "u1_act");
  EXPECT_EQ(cols[base.size() + 15], "y_x");
  EXPECT_EQ(cols.back(), "y_dpsi");
  EXPECT_EQ(timeseries_columns(off), base);
}

TEST(LayersDeterminism, SameScenarioTwiceIsBitIdentical) {
  const Scenario sc = preset("paper-realistic", {"duration=3"});
  const SimRun a = run(sc), b = run(sc);
  ASSERT_EQ(a.names, b.names);
  ASSERT_EQ(a.res.status, RunStatus::kOk) << a.res.reason;
  for (std::size_t i = 0; i < a.names.size(); ++i) {
    EXPECT_TRUE(same_bits(a.cols[i], b.cols[i])) << a.names[i];
  }
  EXPECT_EQ(a.res.final_state, b.res.final_state);
  EXPECT_EQ(a.res.metrics.max_tilt_deg, b.res.metrics.max_tilt_deg);
}

TEST(LayersDeterminism, SeedChangesTheTurbulenceAndWhatFollowsOnly) {
  // Turbulence on, sensors ideal: the seed changes the wind (nearly every row) and, through
  // the plant, the state; the reference and the time do not move.
  const SimRun a = run(preset("paper-wind", {"duration=2", "seed=1"}));
  const SimRun b = run(preset("paper-wind", {"duration=2", "seed=2"}));
  ASSERT_EQ(a.names, b.names);
  EXPECT_FALSE(a.has("y_x"));
  const std::size_t n = a.col("t").size();
  for (const auto& c : kWindCols) {
    EXPECT_GE(rows_differing(a.col(c), b.col(c)), n - 1) << c;
  }
  for (const auto& c : kDeterministicCols) EXPECT_TRUE(same_bits(a.col(c), b.col(c))) << c;
  EXPECT_GT(rows_differing(a.col("vx"), b.col("vx")), n / 2);
  EXPECT_GT(rows_differing(a.col("u1"), b.col("u1")), n / 2);
}

TEST(LayersDeterminism, SeedLeavesADeterministicWindAlone) {
  // Turbulence off (mean + gust), sensors noisy: another seed changes the measurements but
  // not the wind.
  const std::vector<std::string> common = {"duration=2", "wind.turbulence.model=none",
                                           "wind.gusts=[{t_start: 0.5, rise: 0.5, hold: 0.2, "
                                           "fall: 0.5, amplitude: [0, 3, 0]}]"};
  auto with_seed = [&](const char* s) {
    auto v = common;
    v.emplace_back(s);
    return preset("paper-realistic", v);
  };
  const SimRun a = run(with_seed("seed=1"));
  const SimRun b = run(with_seed("seed=2"));
  ASSERT_EQ(a.names, b.names);
  for (const auto& c : kWindCols) EXPECT_TRUE(same_bits(a.col(c), b.col(c))) << c;
  for (const auto& c : kDeterministicCols) EXPECT_TRUE(same_bits(a.col(c), b.col(c))) << c;
  const std::size_t n = a.col("t").size();
  for (const auto& c : measured_cols()) {
    EXPECT_GT(rows_differing(a.col(c), b.col(c)), n / 2) << c;
  }
  // The gust is really there: wind_y reaches mean + 3 during the hold.
  const auto& wy = a.col("wind_y");
  EXPECT_NEAR(*std::max_element(wy.begin(), wy.end()), 3.0, 1e-12);
}

TEST(LayersDeterminism, SensorNoiseAndRotorsDoNotChangeTheTurbulence) {
  // The wind is open-loop: its numbers are the same whatever the sensors or the rotors do.
  const SimRun wind = run(preset("paper-wind", {"duration=2"}));
  const SimRun noisy = run(preset("paper-wind", {"duration=2", "sensors.model=noisy"}));
  const SimRun rotors = run(preset("paper-wind", {"duration=2", "actuators.model=rotors"}));
  const SimRun both = run(preset("paper-realistic", {"duration=2"}));
  for (const auto& c : kWindCols) {
    EXPECT_TRUE(same_bits(wind.col(c), noisy.col(c))) << c << " (sensors)";
    EXPECT_TRUE(same_bits(wind.col(c), rotors.col(c))) << c << " (rotors)";
    EXPECT_TRUE(same_bits(wind.col(c), both.col(c))) << c << " (both)";
  }
  // ... while the sensors do change the flight.
  EXPECT_GT(rows_differing(wind.col("u2"), noisy.col("u2")), wind.col("t").size() / 2);
}

TEST(LayersDeterminism, TurbulenceDoesNotChangeTheSensorNoise) {
  // Same true state is not guaranteed with and without turbulence, so compare Y − X at the
  // rates channel with zero delay and 1 kHz: it is bias + noise, independent of the wind.
  const std::vector<std::string> sets = {"duration=1", "sensors.model=noisy"};
  auto with = sets;
  with.emplace_back("wind.turbulence.model=none");
  const SimRun a = run(preset("paper-wind", sets));
  const SimRun b = run(preset("paper-wind", with));
  for (const char* s : {"dphi", "dtheta", "dpsi"}) {
    const auto& ya = a.col(std::string("y_") + s);
    const auto& xa = a.col(s);
    const auto& yb = b.col(std::string("y_") + s);
    const auto& xb = b.col(s);
    ASSERT_EQ(ya.size(), yb.size());
    for (std::size_t k = 0; k < ya.size(); ++k) {
      ASSERT_NEAR(ya[k] - xa[k], yb[k] - xb[k], 1e-12) << s << " row " << k;
    }
  }
}

TEST(LayersOff, EveryLayerAtItsDefaultIsThePaperBitForBit) {
  const Scenario paper = preset("paper", {"duration=3"});
  const Scenario off = parse_scenario(
      "duration: 3\nseed: 777\nwind: {mean: [0, 0, 0]}\nactuators: {model: ideal}\n"
      "sensors: {model: ideal}\n",
      "off.yaml");
  const SimRun a = run(paper), b = run(off);
  ASSERT_EQ(a.names, b.names);
  EXPECT_EQ(a.names, timeseries_columns());
  for (std::size_t i = 0; i < a.names.size(); ++i) {
    EXPECT_TRUE(same_bits(a.cols[i], b.cols[i])) << a.names[i];
  }
  EXPECT_EQ(a.res.final_state, b.res.final_state);
  for (int i = 0; i < kNumAxes; ++i) {
    const auto ii = static_cast<std::size_t>(i);
    EXPECT_EQ(a.res.metrics.axes[ii].rmse, b.res.metrics.axes[ii].rmse);
  }
  EXPECT_FALSE(b.res.metrics.saturation_share.has_value());
  EXPECT_FALSE(b.res.metrics.rotor_chattering.has_value());
}

TEST(LayersOff, AZeroWindThroughTheWindPathChangesNothing) {
  // A gust of zero amplitude turns the wind layer on (columns appear) but w ≡ 0, and
  // −k_f (v − 0) is −k_f v exactly: the flight is the paper's bit for bit.
  const SimRun a = run(preset("paper", {"duration=2"}));
  const SimRun b = run(preset(
      "paper", {"duration=2", "wind.gusts=[{t_start: 0.5, rise: 1, amplitude: [0, 0, 0]}]"}));
  ASSERT_TRUE(b.has("wind_x"));
  for (const auto& c : kWindCols) {
    for (double w : b.col(c)) ASSERT_EQ(w, 0.0);
  }
  for (const auto& n : a.names) EXPECT_TRUE(same_bits(a.col(n), b.col(n))) << n;
}

TEST(LayersOff, ZeroIntensityTurbulenceChangesNothing) {
  // Dryden with w20 = 0 and no mean: σ = 0, the turbulence is exactly 0 on every sample and
  // the flight is the paper's bit for bit, whatever the seed.
  const SimRun a = run(preset("paper", {"duration=2"}));
  const SimRun b =
      run(preset("paper", {"duration=2", "seed=99", "wind.turbulence={model: dryden, w20: 0}"}));
  ASSERT_TRUE(b.has("wind_z"));
  for (const auto& c : kWindCols) {
    for (double w : b.col(c)) ASSERT_EQ(w, 0.0) << c;
  }
  for (const auto& n : a.names) EXPECT_TRUE(same_bits(a.col(n), b.col(n))) << n;
}

TEST(LayersRotors, WithoutLimitsOrLagTheyMatchIdealActuators) {
  // Rotors that can deliver anything (speed_max 10^5 rad/s → 5·10^4 N) with no lag:
  // U_act = B k_η (√(f/k_η))² with f = B⁻¹U, equal to U to rounding. The vehicle starts on
  // the reference (no violent first second), so no rotor is asked for a negative thrust.
  const std::vector<std::string> base = {
      "duration=4",
      "initial_state={position: [1, 0, 1], velocity: [0, 0.5, 0.1], attitude: [0, 0, 0.5]}"};
  const SimRun ideal = run(preset("paper-deadband", base));
  for (const char* layout : {"x", "plus"}) {
    for (const char* alloc : {"clip", "px4"}) {
      auto sets = base;
      sets.emplace_back("actuators={model: rotors, time_constant: 0, speed_max: 100000, layout: " +
                        std::string(layout) + ", allocation: " + alloc + "}");
      const Scenario sc = preset("paper-deadband", sets);
      const SimRun r = run(sc);
      ASSERT_TRUE(r.res.metrics.saturation_share.has_value());
      // With f_min = 0 a rotor could still be asked for a negative thrust: check there is none.
      ASSERT_EQ(*r.res.metrics.saturation_share, 0.0) << layout << " " << alloc;
      for (const auto& c : kStateCols) {
        const auto& a = ideal.col(c);
        const auto& b = r.col(c);
        ASSERT_EQ(a.size(), b.size());
        double diff = 0;
        for (std::size_t k = 0; k < a.size(); ++k) diff = std::max(diff, std::abs(a[k] - b[k]));
        EXPECT_LT(diff, 1e-9) << c << " " << layout << " " << alloc;
      }
      for (std::size_t i = 0; i < 4; ++i) {
        const char* u = kU[i];
        const auto& cmd = r.col(u);
        const auto& act = r.col(kUAct[i]);
        const auto& al = r.col(kUAlloc[i]);
        // The actual wrench logged at t_k is the motors' state before they advance on the
        // sample: with τ = 0 that is the previous sample's allocation (the first row's is
        // its own: no spin-up transient).
        for (std::size_t k = 0; k < cmd.size(); ++k) {
          ASSERT_NEAR(al[k], cmd[k], 1e-12 * (1 + std::abs(cmd[k]))) << u << " row " << k;
          const double prev = al[k == 0 ? 0 : k - 1];
          ASSERT_NEAR(act[k], prev, 1e-12 * (1 + std::abs(prev))) << u << " row " << k;
        }
      }
    }
  }
}

// The wind and measured columns are the layer objects' own numbers at (seed, k, t_k).
TEST(LayersWiring, WindColumnsAreTheWindFieldAtEachSample) {
  const Scenario sc = preset("paper-wind", {"duration=2", "seed=123456789012"});
  const SimRun r = run(sc);
  WindField field(sc.wind, sc.sample_time, sc.seed);
  const auto& t = r.col("t");
  for (std::size_t k = 0; k < t.size(); ++k) {
    const Vec3 w =
        field.sample(static_cast<std::int64_t>(k), static_cast<double>(k) * sc.sample_time);
    ASSERT_EQ(t[k], static_cast<double>(k) * sc.sample_time);
    ASSERT_EQ(r.col("wind_x")[k], w[0]) << k;
    ASSERT_EQ(r.col("wind_y")[k], w[1]) << k;
    ASSERT_EQ(r.col("wind_z")[k], w[2]) << k;
  }
}

TEST(LayersWiring, MeasuredColumnsAreTheSensorsOfTheTrueState) {
  const Scenario sc = preset("paper-realistic", {"duration=2", "seed=42"});
  const SimRun r = run(sc);
  Sensors sens(sc.sensors, sc.sample_time, sc.seed);
  const std::size_t n = r.col("t").size();
  const auto ym = measured_cols();
  Vec12 y;
  for (std::size_t k = 0; k < n; ++k) {
    Vec12 x;
    for (int i = 0; i < 12; ++i) x[i] = r.col(kStateCols[static_cast<std::size_t>(i)])[k];
    sens.measure(static_cast<std::int64_t>(k), x, y);
    for (int i = 0; i < 12; ++i) {
      ASSERT_EQ(r.col(ym[static_cast<std::size_t>(i)])[k], y[i])
          << ym[static_cast<std::size_t>(i)] << " row " << k;
    }
  }
}

// Replays docs/model.md#discrete-time-execution with the layers from the logged rows: allocate U_k,
// advance the motors on each substep, integrate with U_act and w_k held; the next logged state must
// follow bit for bit. (Two substeps, so the motors advance twice per sample.)
TEST(LayersWiring, ReplayOfTheStepOrderReproducesTheNextState) {
  const Scenario sc = preset("paper-realistic", {"duration=1.5", "substeps=2"});
  const SimRun r = run(sc);
  ASSERT_EQ(r.res.status, RunStatus::kOk);
  const std::size_t n = r.col("t").size();
  const double ts = sc.sample_time, h = ts / 2.0;
  const DisturbanceModel dist(sc.disturbance);
  Rotors rotors(sc.actuators);
  auto state_at = [&](std::size_t k) {
    Vec12 x;
    for (int i = 0; i < 12; ++i) x[i] = r.col(kStateCols[static_cast<std::size_t>(i)])[k];
    return x;
  };
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const Vec4 u(r.col("u1")[k], r.col("u2")[k], r.col("u3")[k], r.col("u4")[k]);
    const Allocation& a = rotors.command(u);
    for (std::size_t i = 0; i < 4; ++i) {
      const auto ii = static_cast<Eigen::Index>(i);
      ASSERT_EQ(r.col(kF[i])[k], rotors.thrust()[ii]) << kF[i] << " row " << k;
      ASSERT_EQ(r.col(kUAlloc[i])[k], a.wrench[ii]) << kUAlloc[i] << " row " << k;
      ASSERT_EQ(r.col(kUAct[i])[k], rotors.wrench()[ii]) << kUAct[i] << " row " << k;
    }
    const Vec3 w(r.col("wind_x")[k], r.col("wind_y")[k], r.col("wind_z")[k]);
    Vec12 x = state_at(k);
    const double t = static_cast<double>(k) * ts;
    for (int j = 0; j < 2; ++j) {
      const Vec4& ua = rotors.advance(h);
      PlantInput pin;
      pin.u1 = ua[0];
      pin.torque = ua.tail<3>();
      x = rk4_step(sc.vehicle, sc.coupling, x, pin, t + j * h, h, dist, w);
    }
    ASSERT_EQ(x, state_at(k + 1)) << "row " << k + 1;
  }
}

TEST(LayersMetrics, MaxTiltSaturationShareAndRotorChattering) {
  // paper-realistic saturates its allocation on most samples (the 50 ms motor lag drives the
  // cascade into a limit cycle, docs/realistic-world.md), but not all.
  const Scenario sc = preset("paper-realistic", {"duration=3"});
  const SimRun r = run(sc);
  ASSERT_EQ(r.res.status, RunStatus::kOk) << r.res.reason;
  const std::size_t n = r.col("t").size();
  ASSERT_EQ(static_cast<std::int64_t>(n), sc.samples());
  // max over k of acos(cos φ cos θ), in degrees, on the true state.
  double tilt = 0;
  for (std::size_t k = 0; k < n; ++k) {
    tilt = std::max(tilt, std::acos(std::cos(r.col("phi")[k]) * std::cos(r.col("theta")[k])));
  }
  EXPECT_NEAR(r.res.metrics.max_tilt_deg, tilt * 180.0 / std::numbers::pi, 1e-9);
  EXPECT_GT(r.res.metrics.max_tilt_deg, 0.0);
  // Share of samples whose unconstrained B⁻¹U leaves [f_min, f_max].
  const Mixer b(sc.actuators.layout, sc.actuators.arm, sc.actuators.yaw_coefficient);
  const double fmin = sc.actuators.thrust_min(), fmax = sc.actuators.thrust_max();
  double sat = 0;
  Vec4 tv = Vec4::Zero();
  for (std::size_t k = 0; k < n; ++k) {
    const Vec4 u(r.col("u1")[k], r.col("u2")[k], r.col("u3")[k], r.col("u4")[k]);
    const Vec4 raw = b.thrusts(u);
    sat += (raw.minCoeff() < fmin || raw.maxCoeff() > fmax) ? 1.0 : 0.0;
    if (k > 0) {
      for (std::size_t i = 0; i < 4; ++i) {
        const auto& f = r.col(kF[i]);
        tv[static_cast<Eigen::Index>(i)] += std::abs(f[k] - f[k - 1]);
      }
    }
  }
  ASSERT_TRUE(r.res.metrics.saturation_share.has_value());
  EXPECT_GT(sat, 0.0) << "the scenario should saturate some samples";
  EXPECT_LT(sat, static_cast<double>(n));
  EXPECT_DOUBLE_EQ(*r.res.metrics.saturation_share, sat / static_cast<double>(n));
  ASSERT_TRUE(r.res.metrics.rotor_chattering.has_value());
  const double time = static_cast<double>(n) * sc.sample_time;
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR((*r.res.metrics.rotor_chattering)[i], tv[i] / time, 1e-9 * (1 + tv[i] / time))
        << "rotor " << i + 1;
  }
}

TEST(LayersCli, PaperRealisticTwiceGivesIdenticalTimeseries) {
  const test::TempDir dir("layers_cli_twice");
  for (const char* o : {"a", "b"}) {
    const auto r = test::run_cli(
        "run paper-realistic --set duration=1 --no-plots --no-html --out " + test::q(dir / o));
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const std::string a = test::read_text(dir / "a" / "timeseries.csv");
  const std::string b = test::read_text(dir / "b" / "timeseries.csv");
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, b);
  const test::Csv csv = test::read_csv(dir / "a" / "timeseries.csv");
  for (const char* c : {"wind_x", "f1", "u4_alloc", "u4_act", "y_dpsi"}) {
    EXPECT_LT(csv.col(c), csv.header.size()) << c;
  }
}

}  // namespace
}  // namespace quadtwist
