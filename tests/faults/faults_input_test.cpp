// The `faults` key (docs/realistic-world.md#faults) as input and output: every bad-input
// case names its key, `--set` and campaign `vary` reach list elements by index (faults and
// gusts alike), the printed scenario round-trips, and summary.json reports when each fault
// was active.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "quadtwist/campaign/campaign.hpp"
#include "quadtwist/io/presets.hpp"
#include "quadtwist/io/results.hpp"
#include "quadtwist/io/scenario_io.hpp"
#include "quadtwist/sim/simulator.hpp"
#include "quadtwist/tune/tune.hpp"
#include "test_util.hpp"

namespace quadtwist {
namespace {

namespace fs = std::filesystem;

const std::string kRotors = "actuators: {model: rotors}\n";

/// The key and reason of the InputError `yaml` (+ sets) raises; "" when it is valid.
std::pair<std::string, std::string> error_of(const std::string& yaml,
                                             const std::vector<std::string>& sets = {}) {
  try {
    (void)parse_scenario(yaml, "f.yaml", sets);
  } catch (const InputError& e) {
    return {e.key(), e.reason()};
  }
  return {"", ""};
}

TEST(FaultInput, EveryBadInputNamesItsKey) {
  struct Case {
    std::string faults, key, reason_part;
    bool rotors = true;
  };
  const std::vector<Case> cases = {
      {"[{type: motor}]", "faults[0].type", "unknown fault type 'motor'"},
      {"[{rotor: 1}]", "faults[0].type", "missing"},
      {"[{type: sensor_dropout, channel: gps}]", "faults[0].channel",
       "unknown sensor channel 'gps'"},
      {"[{type: thrust_limit, scale: 1}, {type: rotor, rotor: 5, effectiveness: 1}]",
       "faults[1].rotor", "must lie in [1, 4], got 5"},
      {"[{type: rotor, rotor: 0, effectiveness: 1}]", "faults[0].rotor",
       "must lie in [1, 4], got 0"},
      {"[{type: rotor, rotor: 1.5, effectiveness: 1}]", "faults[0].rotor", "must be an integer"},
      {"[{type: rotor, rotor: 1, effectiveness: 1.5}]", "faults[0].effectiveness",
       "must lie in [0, 1], got 1.5"},
      {"[{type: rotor, rotor: 1, effectiveness: -0.1}]", "faults[0].effectiveness",
       "must lie in [0, 1]"},
      {"[{type: thrust_limit, scale: 0}]", "faults[0].scale", "must lie in (0, 1], got 0"},
      {"[{type: thrust_limit, scale: 1.01}]", "faults[0].scale", "must lie in (0, 1]"},
      {"[{type: thrust_limit, scale: 0.5, t_start: 3, t_end: 3}]", "faults[0].t_end",
       "must be greater than t_start"},
      {"[{type: sensor_dropout, channel: rates, t_start: 3, t_end: 2}]", "faults[0].t_end",
       "must be greater than t_start"},
      {"[{type: rotor, rotor: 1, effectiveness: 0.5}]", "faults[0].type",
       "needs actuators.model: rotors", false},
      {"[{type: thrust_limit, scale: 0.5}]", "faults[0].type", "needs actuators.model: rotors",
       false},
      {"[{type: rotor, effectiveness: 0.5}]", "faults[0].rotor", "missing"},
      {"[{type: rotor, rotor: 2}]", "faults[0].effectiveness", "missing"},
      {"[{type: thrust_limit}]", "faults[0].scale", "missing"},
      {"[{type: sensor_dropout}]", "faults[0].channel", "missing"},
      {"[{type: rotor, rotor: 2, effectiveness: 0.5, scale: 0.5}]", "faults[0].scale",
       "unknown key for a rotor fault"},
      {"[{type: sensor_dropout, channel: position, when: 3}]", "faults[0].when", "unknown key"},
      {"{type: rotor}", "faults", "expected a list"},
      {"[3]", "faults[0]", "expected a map"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.faults);
    const auto [key, reason] = error_of((c.rotors ? kRotors : "") + "faults: " + c.faults + "\n");
    EXPECT_EQ(key, c.key) << reason;
    EXPECT_NE(reason.find(c.reason_part), std::string::npos) << reason;
  }
  // A dropout needs no rotors.
  EXPECT_EQ(error_of("faults: [{type: sensor_dropout, channel: rates}]\n").first, "");
}

TEST(FaultInput, BadInputExitsWithTwoAndWritesNoResults) {
  const fs::path dir = test::fresh_dir("faults_bad_input");
  const fs::path file = dir / "bad.yaml";
  {
    std::ofstream f(file);
    f << kRotors << "faults: [{type: rotor, rotor: 1, effectiveness: 0.5}, "
      << "{type: rotor, rotor: 7, effectiveness: 0.5}]\n";
  }
  const auto r =
      test::run_cli(fmt::format("run '{}' --out '{}'", file.string(), (dir / "out").string()));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("faults[1].rotor"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out" / "summary.json"));
  const auto s = test::run_cli("show paper-rotor-fault --set 'faults[0].effectiveness=2'");
  EXPECT_EQ(s.exit_code, 2);
  EXPECT_NE(s.err.find("--set faults[0].effectiveness=2"), std::string::npos) << s.err;
  EXPECT_NE(s.err.find("faults[0].effectiveness: must lie in [0, 1], got 2"), std::string::npos)
      << s.err;
}

TEST(FaultInput, SetReachesListElementsByIndex) {
  const std::string base = kRotors + "faults: [{type: rotor, rotor: 2, effectiveness: 0.7}]\n";
  Scenario sc = parse_scenario(base, "f.yaml", {"faults[0].effectiveness=0.5"});
  ASSERT_EQ(sc.faults.size(), 1u);
  EXPECT_EQ(sc.faults[0].effectiveness, 0.5);
  EXPECT_EQ(sc.faults[0].rotor, 2);
  // The next index appends an element; a whole element replaces one.
  sc = parse_scenario(base, "f.yaml",
                      {"faults[1].type=sensor_dropout", "faults[1].channel=attitude",
                       "faults[1].t_end=4", "faults[0]={type: thrust_limit, scale: 0.8}"});
  ASSERT_EQ(sc.faults.size(), 2u);
  EXPECT_EQ(sc.faults[0].type, FaultType::kThrustLimit);
  EXPECT_EQ(sc.faults[0].scale, 0.8);
  EXPECT_EQ(sc.faults[1].channel, FaultChannel::kAttitude);
  EXPECT_EQ(*sc.faults[1].t_end, 4.0);
  const auto [key, reason] = error_of(base, {"faults[3].scale=0.5"});
  EXPECT_EQ(key, "faults[3].scale");
  EXPECT_NE(reason.find("index 3 is out of range: 'faults' has 1 element"), std::string::npos)
      << reason;
  EXPECT_EQ(error_of(base, {"faults[0].colour=1"}).first, "faults[0].colour");
  // Gusts and disturbance terms alike; a list the file does not give starts from the default.
  const Preset wind = *find_preset("paper-wind");
  sc = parse_scenario(std::string(wind.yaml), "w.yaml", {"wind.gusts[0].amplitude=[1, 2, 3]"});
  ASSERT_EQ(sc.wind.gusts.size(), 1u);
  EXPECT_EQ(sc.wind.gusts[0].amplitude, Vec3(1, 2, 3));
  EXPECT_EQ(sc.wind.gusts[0].t_start, 8.0);
  sc = parse_scenario("{}", "p.yaml", {"disturbance[0].amplitude=0.1"});
  ASSERT_EQ(sc.disturbance.size(), 1u);
  EXPECT_EQ(sc.disturbance[0].amplitude, Vec6::Constant(0.1));
  EXPECT_EQ(sc.disturbance[0].omega, paper_disturbance()[0].omega);
}

TEST(FaultInput, PrintedScenarioRoundTrips) {
  const std::string yaml =
      kRotors +
      "faults: [{type: rotor, rotor: 3, effectiveness: 0.25, t_start: 1.5, t_end: 2.5},"
      " {type: thrust_limit, scale: 0.6, t_start: 3}, {type: sensor_dropout, channel: velocity}]\n";
  const Scenario a = parse_scenario(yaml, "f.yaml");
  const std::string printed = to_yaml(a);
  EXPECT_NE(printed.find("faults:\n  - {type: rotor, rotor: 3, effectiveness: 0.25, t_start: "
                         "1.5, t_end: 2.5}\n"),
            std::string::npos)
      << printed;
  const Scenario b = parse_scenario(printed, "printed.yaml");
  EXPECT_EQ(to_yaml(b), printed);
  ASSERT_EQ(b.faults.size(), 3u);
  EXPECT_EQ(b.faults[1].scale, 0.6);
  EXPECT_FALSE(b.faults[1].t_end.has_value());
  EXPECT_EQ(b.faults[2].channel, FaultChannel::kVelocity);
  EXPECT_NE(to_yaml(parse_scenario("{}", "p.yaml")).find("faults: []\n"), std::string::npos);
}

TEST(FaultOutput, SummaryListsEachFaultWithItsActivationTimes) {
  const Scenario sc = parse_scenario(
      "duration: 0.2\n" + kRotors +
          "faults: [{type: rotor, rotor: 1, effectiveness: 0.9, t_start: 0.0505, t_end: 0.1},"
          " {type: sensor_dropout, channel: position, t_start: 0.15, t_end: 0.4},"
          " {type: thrust_limit, scale: 0.9, t_start: 5}]\n",
      "f.yaml");
  const RunResult r = simulate(sc);
  const auto j = nlohmann::json::parse(summary_json(sc, r, {"f", "f.yaml", "test"}));
  const auto& f = j.at("faults");
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(f[0].at("type"), "rotor");
  EXPECT_EQ(f[0].at("rotor"), 1);
  EXPECT_EQ(f[0].at("effectiveness"), 0.9);
  EXPECT_EQ(f[0].at("active_from").get<double>(), 51 * 0.001);  // the first t_k ≥ t_start
  EXPECT_EQ(f[0].at("active_until").get<double>(), 0.1);
  EXPECT_EQ(f[1].at("channel"), "position");
  EXPECT_EQ(f[1].at("active_from").get<double>(), 0.15);
  EXPECT_TRUE(f[1].at("active_until").is_null());  // still active when the run ends
  EXPECT_EQ(f[2].at("scale"), 0.9);
  EXPECT_TRUE(f[2].at("active_from").is_null());  // never active
  EXPECT_TRUE(f[2].at("active_until").is_null());
  EXPECT_TRUE(f[2].at("t_end").is_null());
  const auto none = nlohmann::json::parse(
      summary_json(parse_scenario("duration: 0.01", "p.yaml"),
                   simulate(parse_scenario("duration: 0.01", "p.yaml")), {"p", "p.yaml", "test"}));
  EXPECT_EQ(none.at("faults"), nlohmann::json::array());
}

TEST(FaultInput, CampaignVaryReachesAFaultField) {
  const std::string text =
      "campaign:\n"
      "  base: paper-rotor-fault\n"
      "  flights: 3\n"
      "  seed: 5\n"
      "  vary:\n"
      "    faults[0].effectiveness: {uniform: [0.2, 0.9]}\n"
      "    wind.gusts[0].hold: {uniform: [0, 1]}\n";
  const campaign::Campaign c = campaign::parse_campaign(text, "c.yaml", {});
  ASSERT_EQ(c.vary.size(), 2u);
  EXPECT_EQ(c.vary[0].base_path, "faults[0].effectiveness");
  EXPECT_EQ(c.vary[0].base, std::vector<double>{0.7});
  for (std::int64_t i = 0; i < 3; ++i) {
    const campaign::FlightDraw d = campaign::draw_flight(c, i);
    const Scenario sc = campaign::flight_scenario(c, d, "stsmc");
    ASSERT_EQ(sc.faults.size(), 1u);
    EXPECT_EQ(sc.faults[0].effectiveness, d.values[0]);
    EXPECT_GE(d.values[0], 0.2);
    EXPECT_LE(d.values[0], 0.9);
    EXPECT_EQ(sc.faults[0].rotor, 2);  // the rest of the element is the base's
    EXPECT_EQ(sc.wind.gusts[0].hold, d.values[1]);
  }
  auto vary_error = [](const std::string& path) {
    try {
      (void)campaign::parse_campaign("campaign: {base: paper-rotor-fault, flights: 1, vary: {'" +
                                         path + "': {choice: [1]}}}\n",
                                     "c.yaml", {}, false);
    } catch (const InputError& e) {
      return e.reason();
    }
    return std::string();
  };
  EXPECT_NE(vary_error("faults[1].effectiveness").find("no element faults[1]"), std::string::npos)
      << vary_error("faults[1].effectiveness");
  EXPECT_NE(vary_error("faults[0].scale").find("does not apply"), std::string::npos)
      << vary_error("faults[0].scale");
}

TEST(FaultInput, TuningParametersReachListElements) {
  const tune::Tuning t = tune::parse_tuning(
      "tune:\n  base: paper-rotor-fault\n  controller: stsmc\n  parameters:\n"
      "    faults[0].effectiveness: [0.3, 1]\n"
      "    wind.gusts[0].amplitude[1]: [0, 5]\n"
      "    controller.beta1[0:3]: [0.1, 20]\n"
      "  objective: {metric: itae_p}\n",
      "t.yaml", {"duration=1"});
  ASSERT_EQ(t.tunings.size(), 1u);
  const tune::ControllerTuning& ct = t.tunings[0];
  ASSERT_EQ(ct.parameters.size(), 3u);
  EXPECT_EQ(ct.parameters[0].key, "faults[0].effectiveness");
  EXPECT_EQ(ct.parameters[0].base, 0.7);
  EXPECT_EQ(ct.parameters[1].key, "wind.gusts[0].amplitude");
  EXPECT_EQ(ct.parameters[1].begin, 1);
  const Scenario sc = tune::tuned_scenario(t, ct, {0.45, 2.5, 3.0});
  ASSERT_EQ(sc.faults.size(), 1u);
  EXPECT_EQ(sc.faults[0].effectiveness, 0.45);
  EXPECT_EQ(sc.wind.gusts[0].amplitude, Vec3(0, 2.5, 0));
  EXPECT_EQ(sc.controller.beta1[0], 3.0);
}

}  // namespace
}  // namespace quadtwist
