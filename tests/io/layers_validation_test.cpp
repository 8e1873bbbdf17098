// Validation of the realistic-world keys `seed`, `wind`, `actuators`, `sensors`
// (docs/realistic-world.md#wind, docs/realistic-world.md#rotors-and-motors,
// docs/realistic-world.md#sensors, docs/realistic-world.md#random-numbers; exit code 2 of
// docs/metrics.md#outputs-of-a-run): every bad input throws InputError naming the key, and
// `quadtwist run` exits 2 with one line naming the file and the key, writing nothing. Also: the
// accepted boundary values, and `show paper-realistic` round-tripping.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <string>

#include "cli/output_files.hpp"
#include "quadtwist/io/results.hpp"
#include "quadtwist/io/scenario_io.hpp"
#include "quadtwist/sim/simulator.hpp"
#include "test_util.hpp"

namespace quadtwist {
namespace {

using test::contains;

struct LayerBadCase {
  const char* name;    ///< test name suffix
  const char* yaml;    ///< the scenario file
  const char* key;     ///< InputError::key()
  const char* reason;  ///< a phrase of InputError::reason()
};

void PrintTo(const LayerBadCase& c, std::ostream* os) { *os << c.name << ": " << c.yaml; }

// clang-format off
const LayerBadCase kLayerBadCases[] = {
    // seed: an unsigned 64-bit integer (docs/realistic-world.md#random-numbers).
    {"SeedNegative", "seed: -1\n", "seed", "non-negative integer"},
    {"SeedFraction", "seed: 1.5\n", "seed", "non-negative integer"},
    {"SeedWord", "seed: abc\n", "seed", "non-negative integer"},
    {"SeedQuotedWord", "seed: \"abc\"\n", "seed", "non-negative integer"},
    {"SeedTwoToThe64", "seed: 18446744073709551616\n", "seed", "2^64 - 1"},
    {"SeedExponent", "seed: 1e3\n", "seed", "non-negative integer"},
    {"SeedPlusSign", "seed: +5\n", "seed", "non-negative integer"},
    {"SeedHex", "seed: 0x10\n", "seed", "non-negative integer"},
    {"SeedList", "seed: [1]\n", "seed", "non-negative integer"},
    {"SeedNull", "seed: ~\n", "seed", "non-negative integer"},
    {"SeedBool", "seed: true\n", "seed", "non-negative integer"},
    // wind.
    {"WindNotAMap", "wind: 3\n", "wind", "map"},
    {"WindUnknownKey", "wind: {speed: 3}\n", "wind.speed", "unknown key"},
    {"WindMeanTwoValues", "wind: {mean: [1, 2]}\n", "wind.mean", "3 numbers"},
    {"WindMeanNan", "wind: {mean: [1, .nan, 0]}\n", "wind.mean[1]", "finite"},
    {"GustsNotAList", "wind: {gusts: {t_start: 1}}\n", "wind.gusts", "list"},
    {"GustRiseZero", "wind: {gusts: [{rise: 0}]}\n", "wind.gusts[0].rise", "positive"},
    {"GustRiseNegative", "wind: {gusts: [{rise: -1}]}\n", "wind.gusts[0].rise", "positive"},
    {"GustFallZero", "wind: {gusts: [{t_start: 1}, {fall: 0}]}\n", "wind.gusts[1].fall",
     "positive"},
    {"GustHoldNegative", "wind: {gusts: [{hold: -0.5}]}\n", "wind.gusts[0].hold",
     "non-negative"},
    {"GustUnknownKey", "wind: {gusts: [{duration: 2}]}\n", "wind.gusts[0].duration",
     "unknown key"},
    {"GustAmplitudeTwoValues", "wind: {gusts: [{amplitude: [1, 2]}]}\n",
     "wind.gusts[0].amplitude", "3 numbers"},
    {"TurbulenceUnknownModel", "wind: {turbulence: {model: von_karman}}\n",
     "wind.turbulence.model", "unknown"},
    {"TurbulenceUnknownKey", "wind: {turbulence: {intensity: 1}}\n",
     "wind.turbulence.intensity", "unknown key"},
    {"W20Negative", "wind: {turbulence: {model: dryden, w20: -1}}\n", "wind.turbulence.w20",
     "non-negative"},
    {"AltitudeNegative", "wind: {turbulence: {model: dryden, altitude: -3}}\n",
     "wind.turbulence.altitude", "non-negative"},
    {"AirspeedZero", "wind: {turbulence: {model: dryden, airspeed: 0}}\n",
     "wind.turbulence.airspeed", "positive"},
    {"AirspeedNegative", "wind: {turbulence: {airspeed: -2}}\n", "wind.turbulence.airspeed",
     "positive"},
    {"HeadingWord", "wind: {turbulence: {heading: north}}\n", "wind.turbulence.heading",
     "number"},
    // actuators.
    {"ActuatorsUnknownModel", "actuators: {model: motors}\n", "actuators.model", "unknown"},
    {"ActuatorsUnknownLayout", "actuators: {model: rotors, layout: h}\n", "actuators.layout",
     "unknown"},
    {"ActuatorsUnknownAllocation", "actuators: {model: rotors, allocation: pseudo_inverse}\n",
     "actuators.allocation", "unknown"},
    {"ActuatorsUnknownKey", "actuators: {model: rotors, kv: 900}\n", "actuators.kv",
     "unknown key"},
    {"TimeConstantNegative", "actuators: {model: rotors, time_constant: -0.01}\n",
     "actuators.time_constant", "non-negative"},
    {"SpeedMaxEqualsSpeedMin", "actuators: {model: rotors, speed_min: 500, speed_max: 500}\n",
     "actuators.speed_max", "speed_min"},
    {"SpeedMaxBelowSpeedMin", "actuators: {speed_min: 600, speed_max: 500}\n",
     "actuators.speed_max", "speed_min"},
    {"SpeedMinNegative", "actuators: {speed_min: -1}\n", "actuators.speed_min", "non-negative"},
    {"SpeedMaxZero", "actuators: {speed_max: 0}\n", "actuators.speed_max", "positive"},
    {"ArmZero", "actuators: {arm: 0}\n", "actuators.arm", "positive"},
    {"ThrustCoefficientNegative", "actuators: {thrust_coefficient: -5e-6}\n",
     "actuators.thrust_coefficient", "positive"},
    {"YawCoefficientZero", "actuators: {yaw_coefficient: 0}\n", "actuators.yaw_coefficient",
     "positive"},
    {"RotorsWithCouplingNone", "vehicle: {coupling: none}\nactuators: {model: rotors}\n",
     "actuators.model", "coupling"},
    // sensors.
    {"SensorsUnknownModel", "sensors: {model: perfect}\n", "sensors.model", "unknown"},
    {"SensorsUnknownChannel", "sensors: {model: noisy, gps: {std: 1}}\n", "sensors.gps",
     "unknown key"},
    {"SensorsUnknownChannelKey", "sensors: {model: noisy, position: {sigma: 1}}\n",
     "sensors.position.sigma", "unknown key"},
    {"StdNegative", "sensors: {model: noisy, attitude: {std: -0.001}}\n", "sensors.attitude.std",
     "non-negative"},
    {"BiasNegative", "sensors: {model: noisy, rates: {bias: -0.001}}\n", "sensors.rates.bias",
     "non-negative"},
    {"RateZero", "sensors: {model: noisy, velocity: {rate: 0}}\n", "sensors.velocity.rate",
     "positive"},
    {"DelayNegative", "sensors: {model: noisy, position: {delay: -0.005}}\n",
     "sensors.position.delay", "non-negative"},
    {"RateDoesNotDivide", "sensors: {model: noisy, position: {rate: 300}}\n",
     "sensors.position.rate", "does not divide"},
    {"RateAboveSampleRate", "sensors: {model: noisy, rates: {rate: 2000}}\n",
     "sensors.rates.rate", "does not divide"},
    // Found by the fuzz helper: a tiny rate made n_s overflow llround (held for 1 sample).
    {"RateTinyOverflowsHold", "sensors: {model: noisy, rates: {rate: 1e-300}}\n",
     "sensors.rates.rate", "does not divide"},
    {"DefaultRateWithSampleTime3ms", "sample_time: 0.003\nsensors: {model: noisy}\n",
     "sensors.position.rate", "does not divide"},
    {"DelayNotAMultiple", "sensors: {model: noisy, velocity: {delay: 0.0015}}\n",
     "sensors.velocity.delay", "multiple"},
    {"DefaultDelayWithSampleTime2ms",
     "sample_time: 0.002\nsensors: {model: noisy, position: {rate: 100}, velocity: {rate: 100},"
     " attitude: {rate: 100}, rates: {rate: 100}}\n",
     "sensors.position.delay", "multiple"},
};
// clang-format on

class LayerBadScenario : public ::testing::TestWithParam<LayerBadCase> {};

TEST_P(LayerBadScenario, ParseThrowsInputErrorNamingTheKey) {
  const LayerBadCase& c = GetParam();
  try {
    (void)parse_scenario(c.yaml, "case.yaml");
    ADD_FAILURE() << "accepted:\n" << c.yaml;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "case.yaml");
    EXPECT_EQ(e.key(), c.key) << e.what();
    EXPECT_TRUE(contains(e.reason(), c.reason)) << e.what();
    const std::string what = e.what();
    EXPECT_TRUE(contains(what, c.key)) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

TEST_P(LayerBadScenario, CliRunExitsTwoWithOneLineAndWritesNothing) {
  const LayerBadCase& c = GetParam();
  const test::TempDir dir(std::string("layer_bad_") + c.name);
  const auto file = dir / "case.yaml";
  const auto out = dir / "out";
  test::write_text(file, c.yaml);
  const test::CommandResult r = test::run_cli("run " + test::q(file) + " --out " + test::q(out));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(test::count_char(r.err, '\n'), 1u) << r.err;
  EXPECT_TRUE(contains(r.err, file.string())) << r.err;
  EXPECT_TRUE(contains(r.err, c.key)) << r.err;
  EXPECT_TRUE(test::list_dir(out).empty()) << "files written into --out on bad input";
}

INSTANTIATE_TEST_SUITE_P(Layers, LayerBadScenario, ::testing::ValuesIn(kLayerBadCases),
                         [](const ::testing::TestParamInfo<LayerBadCase>& info) {
                           return std::string(info.param.name);
                         });

TEST(LayersValidation, SeedBoundariesAreAccepted) {
  EXPECT_EQ(parse_scenario("seed: 0\n", "s.yaml").seed, 0u);
  EXPECT_EQ(parse_scenario("{}", "s.yaml").seed, 1u);  // default
  EXPECT_EQ(parse_scenario("seed: 18446744073709551615\n", "s.yaml").seed,
            std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(parse_scenario("seed: 1099511627779\n", "s.yaml").seed, (1ull << 40) + 3);
  // The printed YAML keeps every bit of a large seed.
  const Scenario big = parse_scenario("seed: 18446744073709551615\n", "s.yaml");
  EXPECT_EQ(parse_scenario(to_yaml(big), "again.yaml").seed, big.seed);
}

// docs/metrics.md#outputs-of-a-run: summary.json holds the fully resolved scenario, so a run can be
// repeated from it; docs/realistic-world.md#random-numbers: the seed is any unsigned 64-bit
// integer. Seeds ≥ 2^63 must not turn into doubles.
TEST(LayersValidation, SummaryJsonKeepsEveryBitOfTheSeed) {
  // Regression: yaml_to_json once read integers with std::stoll only, so a seed ≥ 2^63 fell
  // through to std::stod (summary.json printed 9.223372036854776e+18).
  for (const std::uint64_t seed :
       {std::uint64_t{1}, (std::uint64_t{1} << 53) + 1, (std::uint64_t{1} << 63) - 1,
        std::uint64_t{1} << 63, std::numeric_limits<std::uint64_t>::max()}) {
    Scenario sc = parse_scenario("duration: 0.01\n", "s.yaml");
    sc.seed = seed;
    const RunResult r = simulate(sc);
    const nlohmann::json j = nlohmann::json::parse(summary_json(sc, r, RunInfo{}));
    const nlohmann::json& js = j.at("scenario").at("seed");
    EXPECT_TRUE(js.is_number_integer()) << seed << " printed as " << js.dump();
    if (js.is_number_integer()) {
      EXPECT_EQ(js.get<std::uint64_t>(), seed) << js.dump();
    }
  }
}

TEST(LayersValidation, SeedFromTheCommandLine) {
  const test::CommandResult bad = test::run_cli("show paper --set seed=-1");
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  EXPECT_TRUE(contains(bad.err, "seed")) << bad.err;
  const test::CommandResult good = test::run_cli("show paper --set seed=12345678901234");
  EXPECT_EQ(good.exit_code, 0) << good.err;
  EXPECT_TRUE(contains(good.out, "seed: 12345678901234")) << good.out;
}

TEST(LayersValidation, BoundaryValuesAreAccepted) {
  // time_constant 0 (no lag), hold 0, w20 0, altitude 0 (clamped to 10 ft), std/bias 0,
  // delay 0, rate equal to the sample rate, speed_min just below speed_max.
  const Scenario sc = parse_scenario(
      "actuators: {model: rotors, time_constant: 0, speed_min: 999, speed_max: 1000}\n"
      "wind: {gusts: [{rise: 0.001, hold: 0, fall: 0.001}],\n"
      "       turbulence: {model: dryden, w20: 0, altitude: 0}}\n"
      "sensors: {model: noisy, position: {std: 0, bias: 0, rate: 1000, delay: 0},\n"
      "          rates: {rate: 1, delay: 2.5}}\n",
      "b.yaml");
  EXPECT_EQ(sc.actuators.time_constant, 0.0);
  EXPECT_EQ(sc.wind.gusts.at(0).hold, 0.0);
  EXPECT_EQ(sc.wind.turbulence.w20, 0.0);
  EXPECT_EQ(sc.sensors.rates.rate, 1.0);
  EXPECT_EQ(sc.sensors.rates.delay, 2.5);
}

TEST(LayersValidation, IdealSensorsIgnoreTheirRates) {
  // The rate/delay checks apply only with model: noisy (ideal sensors never use them), so a
  // coarse sample time stays valid with the default channels.
  EXPECT_NO_THROW((void)parse_scenario("sample_time: 0.003\n", "i.yaml"));
  EXPECT_NO_THROW((void)parse_scenario("sensors: {position: {rate: 300}}\n", "i.yaml"));
}

TEST(LayersValidation, RotorsNeedCouplingAttitudeEvenWhenSetLater) {
  // The cross-key rule holds whichever of the two keys comes from --set.
  EXPECT_THROW(
      (void)parse_scenario("actuators: {model: rotors}\n", "r.yaml", {"vehicle.coupling=none"}),
      InputError);
  EXPECT_THROW(
      (void)parse_scenario("vehicle: {coupling: none}\n", "r.yaml", {"actuators.model=rotors"}),
      InputError);
  EXPECT_THROW((void)load_scenario("paper-eq1", {"actuators.model=rotors"}), InputError);
  EXPECT_NO_THROW((void)load_scenario("paper-eq1", {"actuators.model=ideal"}));
}

TEST(LayersValidation, ShowPaperRealisticRoundTrips) {
  const test::CommandResult r = test::run_cli("show paper-realistic");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The printed YAML re-parses to a scenario that prints the same YAML.
  Scenario sc;
  ASSERT_NO_THROW(sc = parse_scenario(r.out, "shown.yaml")) << r.out;
  EXPECT_EQ(to_yaml(sc), r.out);
  EXPECT_EQ(sc.actuators.model, ActuatorModel::kRotors);
  EXPECT_EQ(sc.sensors.model, SensorModel::kNoisy);
  EXPECT_EQ(sc.wind.turbulence.model, TurbulenceModel::kDryden);
  EXPECT_EQ(sc.seed, 1u);
  // ... and through the CLI again, from a file.
  const test::TempDir dir("show_realistic_roundtrip");
  test::write_text(dir / "shown.yaml", r.out);
  const test::CommandResult again = test::run_cli("show " + test::q(dir / "shown.yaml"));
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(again.out, r.out);
  // The resolved scenario equals the preset's.
  const Scenario preset = load_scenario("paper-realistic").scenario;
  EXPECT_EQ(to_yaml(preset), r.out);
}

TEST(LayersValidation, EveryLayerKeyRoundTripsThroughToYaml) {
  const std::string text =
      "seed: 9007199254740993\n"
      "wind:\n"
      "  mean: [1.5, -0.25, 0.125]\n"
      "  gusts: [{t_start: 2, rise: 0.3, hold: 0.7, fall: 1.1, amplitude: [0, 2.5, -1]},\n"
      "          {t_start: 5, rise: 1, fall: 2, amplitude: [1, 0, 0]}]\n"
      "  turbulence: {model: dryden, w20: 23.15, altitude: 12.5, airspeed: 4.5, heading: -0.3}\n"
      "actuators: {model: rotors, layout: plus, arm: 0.2, thrust_coefficient: 6.1e-6,\n"
      "            yaw_coefficient: 0.015, speed_min: 50, speed_max: 1100,\n"
      "            time_constant: 0.03, allocation: clip}\n"
      "sensors: {model: noisy, position: {std: 0.002, bias: 0.01, rate: 100, delay: 0.01},\n"
      "          velocity: {std: 0.02, bias: 0.003, rate: 250, delay: 0.004},\n"
      "          attitude: {std: 0.001, bias: 0.002, rate: 500, delay: 0.002},\n"
      "          rates: {std: 0.003, bias: 0.0005, rate: 1000, delay: 0.001}}\n";
  const Scenario sc = parse_scenario(text, "all.yaml");
  const std::string y = to_yaml(sc);
  const Scenario back = parse_scenario(y, "back.yaml");
  EXPECT_EQ(to_yaml(back), y);
  EXPECT_EQ(back.seed, 9007199254740993ull);
  EXPECT_EQ(back.wind.mean, Vec3(1.5, -0.25, 0.125));
  ASSERT_EQ(back.wind.gusts.size(), 2u);
  EXPECT_EQ(back.wind.gusts[1].hold, 0.0);
  EXPECT_EQ(back.wind.gusts[0].amplitude, Vec3(0, 2.5, -1));
  EXPECT_EQ(back.wind.turbulence.airspeed.value_or(-1), 4.5);
  EXPECT_EQ(back.wind.turbulence.heading.value_or(-1), -0.3);
  EXPECT_EQ(back.actuators.layout, RotorLayout::kPlus);
  EXPECT_EQ(back.actuators.allocation, AllocationMethod::kClip);
  EXPECT_EQ(back.actuators.thrust_coefficient, 6.1e-6);
  EXPECT_EQ(back.sensors.velocity.rate, 250.0);
  EXPECT_EQ(back.sensors.rates.delay, 0.001);
  // Absent airspeed / heading print as null and stay absent.
  const Scenario d = parse_scenario("wind: {turbulence: {model: dryden}}\n", "d.yaml");
  const Scenario d2 = parse_scenario(to_yaml(d), "d2.yaml");
  EXPECT_FALSE(d2.wind.turbulence.airspeed.has_value());
  EXPECT_FALSE(d2.wind.turbulence.heading.has_value());
  // Setting a gust list to [] (or null) removes the gusts.
  const Scenario w = load_scenario("paper-wind", {"wind.gusts=[]"}).scenario;
  EXPECT_TRUE(w.wind.gusts.empty());
}

}  // namespace
}  // namespace quadtwist
