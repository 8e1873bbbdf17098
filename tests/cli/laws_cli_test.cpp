// The dual-layer and barrier laws, the anti-windup and metrics.limited_share through the
// CLI (docs/controller.md#dual-layer, #barrier, #anti-windup; docs/metrics.md): bad input is
// exit 2 with the key named and no result files; limited_share counts the saturated samples;
// `check` says no gain bound is needed; the resolved scenario.yaml round-trips.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/output_files.hpp"
#include "quadtwist/io/scenario_io.hpp"
#include "quadtwist/sim/simulator.hpp"
#include "test_util.hpp"

namespace quadtwist::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

TEST(LawsCli, BadInputIsExitTwoWithTheKeyAndNoResults) {
  struct Case {
    std::string sets;
    const char* key;
  };
  const std::string dl = "--set controller.adaptation=dual_layer ";
  const std::string br = "--set controller.adaptation=barrier ";
  const Case cases[] = {
      {dl + "--set controller.dual_layer.l_init=30", "controller.dual_layer.l_init[0]"},
      {dl + "--set controller.dual_layer.l_init=0.01", "controller.dual_layer.l_init[0]"},
      {dl + "--set controller.dual_layer.l_min=[1,1,1,1,1,500]", "controller.dual_layer.l_min[5]"},
      {dl + "--set controller.dual_layer.a0=0", "controller.dual_layer.a0[0]"},
      {dl + "--set controller.dual_layer.alpha=1", "controller.dual_layer.alpha"},
      {dl + "--set controller.dual_layer.alpha=0", "controller.dual_layer.alpha"},
      {dl + "--set controller.dual_layer.tau=0", "controller.dual_layer.tau"},
      {dl + "--set controller.dual_layer.r0=-1", "controller.dual_layer.r0[0]"},
      {dl + "--set controller.dual_layer.margin=-0.1", "controller.dual_layer.margin[0]"},
      {dl + "--set controller.dual_layer.r_max=-1", "controller.dual_layer.r_max[0]"},
      {dl + "--set controller.switching_form=literal", "controller.switching_form"},
      {br + "--set controller.switching_form=literal", "controller.switching_form"},
      {br + "--set controller.barrier.l_init=[1,1,1,20,20,500]", "controller.barrier.l_init[5]"},
      {br + "--set controller.barrier.l_floor=25", "controller.barrier.l_floor[0]"},
      {br + "--set controller.barrier.width=0", "controller.barrier.width[0]"},
      {br + "--set controller.barrier.k_reach=-2", "controller.barrier.k_reach[0]"},
      {br + "--set controller.barrier.a0=-1", "controller.barrier.a0[0]"},
      {"--set controller.anti_windup=hold", "controller.anti_windup"},
      {"--set controller.adaptation=dual", "controller.adaptation"},
  };
  const TempDir dir("laws_bad");
  int n = 0;
  for (const Case& c : cases) {
    const fs::path out = dir / ("out" + std::to_string(n++));
    const CommandResult r = run_cli("run paper-deadband " + c.sets + " --out " + q(out));
    EXPECT_EQ(r.exit_code, 2) << c.sets << ": " << r.err;
    EXPECT_EQ(count_char(r.err, '\n'), 1u) << r.err;
    EXPECT_TRUE(contains(r.err, std::string(c.key) + ":")) << c.sets << ": " << r.err;
    EXPECT_FALSE(fs::exists(out / "summary.json")) << c.sets;
  }
}

// An adaptation on another controller type is accepted (and unused), as are the keys of a
// law that is not selected; its relations are checked only when the file names the law.
TEST(LawsCli, OtherTypesAndUnselectedLawsAreAccepted) {
  EXPECT_NO_THROW(
      (void)parse_scenario("controller: {type: stsmc, adaptation: dual_layer}\n", "t.yaml"));
  EXPECT_NO_THROW((void)parse_scenario("controller: {type: pid, adaptation: barrier}\n", "t.yaml"));
  EXPECT_NO_THROW((void)parse_scenario(
      "controller: {adaptation: paper, dual_layer: {l_init: 1000}, barrier: {l_floor: 1000}}\n",
      "t.yaml"));
  EXPECT_NO_THROW((void)parse_scenario(
      "controller: {adaptation: shtessel, switching_form: literal, dual_layer: {alpha: 0.5}}\n",
      "t.yaml"));
}

// limited_share = saturated samples / samples. A setpoint 100 m below the start asks for
// negative thrust on every sample of a short run: the floor engages N times out of N.
// Nothing guards a hover at the setpoint: 0. With rotors and no eq. (2) guard it is the
// allocation's saturation_share.
TEST(LawsCli, LimitedShareCountsSaturatedSamples) {
  {
    Scenario sc = parse_scenario(
        "duration: 0.3\nreference: {type: setpoint, position: [0, 0, -100]}\n"
        "initial_state: {position: [0, 0, 0]}\ndisturbance: []\n",
        "t.yaml");
    const RunResult r = simulate(sc);
    ASSERT_EQ(r.metrics.samples, 300);
    EXPECT_EQ(r.events.thrust_floor, 300);
    EXPECT_EQ(r.metrics.limited_share, 1.0);
  }
  {
    // The floor for the first samples only: the count of floor events over N.
    Scenario sc = parse_scenario(
        "duration: 2.0\nreference: {type: setpoint, position: [0, 0, 0]}\n"
        "initial_state: {position: [0, 0, 10]}\ndisturbance: []\n",
        "t.yaml");
    const RunResult r = simulate(sc);
    EXPECT_EQ(r.events.asin_clamp + r.events.max_tilt_phi + r.events.max_tilt_theta, 0);
    EXPECT_GT(r.events.thrust_floor, 0);
    EXPECT_LT(r.events.thrust_floor, 2000);
    EXPECT_DOUBLE_EQ(r.metrics.limited_share, static_cast<double>(r.events.thrust_floor) / 2000.0);
  }
  {
    Scenario sc = parse_scenario(
        "duration: 0.2\nreference: {type: setpoint, position: [0, 0, 1]}\n"
        "initial_state: {position: [0, 0, 1]}\ndisturbance: []\n",
        "t.yaml");
    EXPECT_EQ(simulate(sc).metrics.limited_share, 0.0);
  }
  {
    Scenario sc = parse_scenario(
        "duration: 2.0\nactuators: {model: rotors, speed_max: 750}\ncontroller: {type: stsmc}\n",
        "t.yaml");
    const RunResult r = simulate(sc);
    ASSERT_TRUE(r.metrics.saturation_share.has_value());
    EXPECT_GT(*r.metrics.saturation_share, 0.0);
    if (r.events.thrust_floor + r.events.asin_clamp == 0) {
      EXPECT_EQ(r.metrics.limited_share, *r.metrics.saturation_share);
    } else {
      EXPECT_GE(r.metrics.limited_share, *r.metrics.saturation_share);
    }
  }
}

TEST(LawsCli, SummaryHasLimitedShareAndFinalGainsOfTheLaw) {
  const TempDir dir("laws_summary");
  const CommandResult r = run_cli(
      "run paper-deadband --set duration=2 --set controller.adaptation=dual_layer "
      "--set controller.anti_windup=freeze --no-timeseries --no-plots --no-html --out " +
      q(dir / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json s = read_json(dir / "out" / "summary.json");
  const json& m = s.at("metrics");
  ASSERT_TRUE(m.at("limited_share").is_number());
  const json& l1 = m.at("lambda1").at("final");
  const json& l2 = m.at("lambda2").at("final");
  for (const char* ax : {"x", "y", "z", "phi", "theta", "psi"}) {
    EXPECT_NEAR(l1.at(ax).get<double>(), 2.0 * std::sqrt(l2.at(ax).get<double>()), 1e-12) << ax;
  }
  EXPECT_EQ(s.at("scenario").at("controller").at("adaptation"), "dual_layer");
  EXPECT_EQ(s.at("scenario").at("controller").at("anti_windup"), "freeze");
  // The resolved scenario re-runs to the same numbers.
  const CommandResult again =
      run_cli("run " + q(dir / "out" / "scenario.yaml") +
              " --no-timeseries --no-plots --no-html --out " + q(dir / "again"));
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(read_json(dir / "again" / "summary.json").at("metrics"), m);
}

TEST(LawsCli, CheckSaysNoGainBoundIsNeeded) {
  for (const char* law : {"dual_layer", "barrier"}) {
    const CommandResult r = run_cli(std::string("check paper-deadband --set duration=1 --set ") +
                                    "controller.adaptation=" + law);
    EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
    EXPECT_TRUE(contains(r.out, "no gain bound is needed")) << r.out;
    EXPECT_FALSE(contains(r.out, "epsilon > 4")) << r.out;
    EXPECT_TRUE(contains(r.out, std::string(law) + ".")) << r.out;
  }
}

}  // namespace
}  // namespace quadtwist::test
