// to_yaml round trip (scenario_io.hpp: "re-runnable as is, doubles round-trip exactly"):
// parse(to_yaml(sc)) prints the same YAML again and holds the same doubles, and re-running
// the DIR/scenario.yaml written by `quadtwist run` reproduces the summary's metrics exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "cli/output_files.hpp"
#include "quadtwist/io/scenario_io.hpp"
#include "test_util.hpp"

namespace quadtwist {
namespace {

struct RoundTripCase {
  const char* name;
  const char* spec;  ///< a preset name, or YAML text when it contains ':'
};

void PrintTo(const RoundTripCase& c, std::ostream* os) { *os << c.name; }

// clang-format off
const RoundTripCase kCases[] = {
    {"Paper", "paper"},
    {"PaperEq1", "paper-eq1"},
    {"PaperDeadband", "paper-deadband"},
    {"LemniscateYawSine",
     "name: fig8\n"
     "duration: 3\n"
     "reference: {type: lemniscate, center: [0.25, -1.5], amplitude: 1.75, omega: 0.7, z0: 2,\n"
     "            yaw: {type: sine, offset: 0.1, amplitude: 0.3, omega: 0.9}}\n"},
    {"SetpointPid",
     "duration: 3\n"
     "initial_state: {position: [0.1, 0.2, 0.3], velocity: [0, 0, 0.5], attitude: [0.01, -0.02, 0.3],"
     " rates: [0, 0.1, 0]}\n"
     "reference: {type: setpoint, position: [1, 2, 3], yaw: {type: constant, value: -0.3}}\n"
     "controller: {type: pid, kp: [5, 6, 7, 80, 90, 100], ki: 0.5, kd: [3, 3, 3, 15, 15, 15]}\n"},
    {"StepAndSineStsmc",
     "duration: 3\n"
     "disturbance:\n"
     "  - {type: step, offset: [0.1, 0, -0.2, 0, 0.01, 0], t_on: 0.5, t_off: [1, 1.5, 2, 2.5, 2.75, 2.9]}\n"
     "  - {type: step, offset: 0.05, t_on: 2}\n"
     "  - {type: sine, amplitude: 0.1, omega: 3.3, phase: [0, 0.1, 0.2, 0.3, 0.4, 0.5], offset: 0.01}\n"
     "controller: {type: stsmc, lambda1: [3, 3, 3, 12, 12, 12], lambda2: 1.5}\n"},
    {"SmcBoundaryLayerEverything",
     "name: 'odd \"name\" with \\ and: colon # hash'\n"
     "description: \"two\\nlines\"\n"
     "duration: 2.5\n"
     "sample_time: 0.002\n"
     "substeps: 3\n"
     "vehicle: {mass: 1.3, drag: 0.1, inertia: [0.006, 0.007, 0.012], gravity: 9.80665, coupling: none}\n"
     "controller: {type: smc, k: [1.1, 2, 3, 4, 5, 6], boundary_layer: 0.01, max_tilt: 0.7,\n"
     "             thrust_floor: 0.3333333333333333, alpha1: 0.6,\n"
     "             model: {mass: 1.1, rot_drag: 0.05},\n"
     "             command_filter: {omega_n: 40, zeta: 0.7}}\n"
     "metrics: {steady_after: 1.1, settle_band: 0.07}\n"
     "output: {decimation: 3}\n"},
    {"AstsmcLiteralShtessel",
     "duration: 2\n"
     "disturbance: []\n"
     "controller: {switching_form: literal, adaptation: shtessel, mu: [0.05, 0.05, 0.05, 0.01, 0.01, 0.01],\n"
     "             lambda1_min: 0.02, eta: 0.2, lambda1_init: [1, 1, 1, 2, 2, 2], epsilon: 6, chi: 1.5,\n"
     "             gamma1: 3, omega1: 4}\n"},
    {"AwkwardDoubles",
     "duration: 1.0000000000000002\n"
     "sample_time: 0.0009999999999999998\n"
     "vehicle: {mass: 0.30000000000000004, drag: 1e-300, inertia: [1e-7, 2.5e-5, 123456789.125]}\n"
     "initial_state: {position: [-0.0, 1e300, -1.7976931348623157e308]}\n"
     "controller: {beta1: [0.1, 0.2, 0.30000000000000004, 5e-324, 1, 2]}\n"},
};
// clang-format on

Scenario load_case(const RoundTripCase& c) {
  const std::string spec = c.spec;
  if (spec.find(':') == std::string::npos) return load_scenario(spec).scenario;
  return parse_scenario(spec, std::string(c.name) + ".yaml");
}

class YamlRoundTrip : public ::testing::TestWithParam<RoundTripCase> {};

TEST_P(YamlRoundTrip, ParseOfToYamlPrintsTheSameYaml) {
  const Scenario sc = load_case(GetParam());
  const std::string y1 = to_yaml(sc);
  const Scenario back = parse_scenario(y1, "printed.yaml");
  const std::string y2 = to_yaml(back);
  EXPECT_EQ(y1, y2);
  // And the values themselves survive exactly (a lossy printer would also be stable on the
  // second pass, so check the first pass against the original).
  EXPECT_EQ(back.duration, sc.duration);
  EXPECT_EQ(back.sample_time, sc.sample_time);
  EXPECT_EQ(back.samples(), sc.samples());
  EXPECT_EQ(back.substeps, sc.substeps);
  EXPECT_EQ(back.name, sc.name);
  EXPECT_EQ(back.description, sc.description);
  EXPECT_EQ(back.vehicle.mass, sc.vehicle.mass);
  EXPECT_EQ(back.vehicle.drag, sc.vehicle.drag);
  EXPECT_EQ(back.vehicle.rot_drag, sc.vehicle.rot_drag);
  EXPECT_EQ(back.vehicle.inertia, sc.vehicle.inertia);
  EXPECT_EQ(back.vehicle.gravity, sc.vehicle.gravity);
  EXPECT_EQ(back.coupling, sc.coupling);
  EXPECT_EQ(back.initial_state.state(), sc.initial_state.state());
  EXPECT_EQ(back.reference.type, sc.reference.type);
  for (double t : {0.0, 0.37, 2.0}) {
    const ReferenceSample a = evaluate_reference(sc.reference, t);
    const ReferenceSample b = evaluate_reference(back.reference, t);
    EXPECT_EQ(a.pos, b.pos);
    EXPECT_EQ(a.vel, b.vel);
    EXPECT_EQ(a.acc, b.acc);
    EXPECT_EQ(a.psi, b.psi);
    EXPECT_EQ(a.dpsi, b.dpsi);
  }
  ASSERT_EQ(back.disturbance.size(), sc.disturbance.size());
  for (std::size_t i = 0; i < sc.disturbance.size(); ++i) {
    const DisturbanceTerm &a = sc.disturbance[i], &b = back.disturbance[i];
    EXPECT_EQ(a.type, b.type);
    EXPECT_EQ(a.amplitude, b.amplitude);
    EXPECT_EQ(a.omega, b.omega);
    EXPECT_EQ(a.phase, b.phase);
    EXPECT_EQ(a.offset, b.offset);
    EXPECT_EQ(a.t_on, b.t_on);
    EXPECT_EQ(a.t_off, b.t_off);
  }
  const ControllerParams &c = sc.controller, &d = back.controller;
  EXPECT_EQ(c.type, d.type);
  EXPECT_EQ(c.model.mass, d.model.mass);
  EXPECT_EQ(c.model.drag, d.model.drag);
  EXPECT_EQ(c.model.rot_drag, d.model.rot_drag);
  EXPECT_EQ(c.model.inertia, d.model.inertia);
  EXPECT_EQ(c.model.gravity, d.model.gravity);
  if (c.type != ControllerType::kPid) {
    EXPECT_EQ(c.alpha1, d.alpha1);
    EXPECT_EQ(c.beta1, d.beta1);
    EXPECT_EQ(c.beta2, d.beta2);
    EXPECT_EQ(c.beta3, d.beta3);
  }
  switch (c.type) {
    case ControllerType::kAstsmc:
      EXPECT_EQ(c.omega1, d.omega1);
      EXPECT_EQ(c.gamma1, d.gamma1);
      EXPECT_EQ(c.chi, d.chi);
      EXPECT_EQ(c.epsilon, d.epsilon);
      EXPECT_EQ(c.lambda1_init, d.lambda1_init);
      EXPECT_EQ(c.mu, d.mu);
      EXPECT_EQ(c.adaptation, d.adaptation);
      EXPECT_EQ(c.lambda1_min, d.lambda1_min);
      EXPECT_EQ(c.eta, d.eta);
      EXPECT_EQ(c.switching_form, d.switching_form);
      break;
    case ControllerType::kStsmc:
      EXPECT_EQ(c.lambda1, d.lambda1);
      EXPECT_EQ(c.lambda2, d.lambda2);
      break;
    case ControllerType::kSmc:
      EXPECT_EQ(c.k, d.k);
      EXPECT_EQ(c.boundary_layer, d.boundary_layer);
      break;
    case ControllerType::kPid:
      EXPECT_EQ(c.kp, d.kp);
      EXPECT_EQ(c.ki, d.ki);
      EXPECT_EQ(c.kd, d.kd);
      break;
  }
  EXPECT_EQ(c.command_filter.omega_n, d.command_filter.omega_n);
  EXPECT_EQ(c.command_filter.zeta, d.command_filter.zeta);
  EXPECT_EQ(c.thrust_floor, d.thrust_floor);
  EXPECT_EQ(c.max_tilt, d.max_tilt);
  EXPECT_EQ(back.metrics.steady_after, sc.metrics.steady_after);
  EXPECT_EQ(back.metrics.settle_band, sc.metrics.settle_band);
  EXPECT_EQ(back.decimation, sc.decimation);
}

// The printed scenario is fully resolved: it does not depend on the defaults it was merged
// over, so every default the run used is written out (a changed default cannot silently
// change what a saved scenario.yaml means).
TEST_P(YamlRoundTrip, PrintedYamlNamesEveryUsedSection) {
  const std::string y = to_yaml(load_case(GetParam()));
  for (const char* key : {"duration:", "sample_time:", "substeps:", "vehicle:", "initial_state:",
                          "reference:", "yaw:", "disturbance:", "controller:", "model:",
                          "command_filter:", "thrust_floor:", "max_tilt:", "metrics:", "output:"}) {
    EXPECT_TRUE(test::contains(y, key)) << key << " missing from\n" << y;
  }
}

INSTANTIATE_TEST_SUITE_P(Scenarios, YamlRoundTrip, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<RoundTripCase>& info) {
                           return std::string(info.param.name);
                         });

TEST(YamlRoundTripValues, AwkwardDoublesAreExact) {
  const Scenario sc = load_case(kCases[8]);
  const Scenario back = parse_scenario(to_yaml(sc), "printed.yaml");
  EXPECT_EQ(back.vehicle.mass, 0.1 + 0.2);
  EXPECT_EQ(back.duration, 1.0000000000000002);
  EXPECT_EQ(back.controller.beta1[3], 5e-324);
  EXPECT_EQ(back.initial_state.position[2], -1.7976931348623157e308);
  EXPECT_TRUE(std::signbit(back.initial_state.position[0]));  // -0.0 stays -0.0
  EXPECT_EQ(back.controller.thrust_floor, 0.1 * 0.30000000000000004 * 9.81);
}

TEST(YamlRoundTripValues, NameAndDescriptionSurviveQuoting) {
  const Scenario sc = load_case(kCases[6]);
  EXPECT_EQ(sc.name, "odd \"name\" with \\ and: colon # hash");
  EXPECT_EQ(sc.description, "two\nlines");
  const Scenario back = parse_scenario(to_yaml(sc), "printed.yaml");
  EXPECT_EQ(back.name, sc.name);
  EXPECT_EQ(back.description, sc.description);
}

// CLI: run, then re-run DIR/scenario.yaml; the summaries agree exactly.
struct RerunCase {
  const char* name;
  const char* args;  ///< the first run's scenario and options
};

void PrintTo(const RerunCase& c, std::ostream* os) { *os << c.name << ": " << c.args; }

const RerunCase kReruns[] = {
    {"Paper", "paper"},
    {"PaperEq1", "paper-eq1"},
    {"PaperDeadband", "paper-deadband"},
    {"LemniscateStsmc",
     "paper --set duration=4 --set 'reference={type: lemniscate, amplitude: 0.8, yaw: {type: "
     "sine, amplitude: 0.2, omega: 1.5}}' --controller stsmc"},
    {"SetpointPid",
     "paper --set duration=4 --set 'reference={type: setpoint, position: [0.5, -0.5, 1.5]}' "
     "--controller pid"},
    {"StepSineSmc",
     "paper --set duration=4 --set 'disturbance=[{type: step, offset: 0.1, t_on: 1, t_off: 2}, "
     "{type: sine, amplitude: 0.2, omega: 2}]' --set controller.boundary_layer=0.05 --controller "
     "smc"},
    {"ModelMismatchSubsteps",
     "paper-deadband --set duration=4 --set controller.model.mass=1.2 --set substeps=2 "
     "--set output.decimation=5"},
};

class Rerun : public ::testing::TestWithParam<RerunCase> {};

TEST_P(Rerun, RerunningScenarioYamlGivesIdenticalMetrics) {
  const RerunCase& c = GetParam();
  const test::TempDir dir(std::string("rerun_") + c.name);
  const auto first = dir / "first", second = dir / "second";
  const test::CommandResult r1 =
      test::run_cli(std::string("run ") + c.args + " --no-timeseries --out " + test::q(first));
  ASSERT_TRUE(r1.exit_code == 0 || r1.exit_code == 3) << r1.err;
  const test::CommandResult r2 = test::run_cli("run " + test::q(first / "scenario.yaml") +
                                               " --no-timeseries --out " + test::q(second));
  EXPECT_EQ(r2.exit_code, r1.exit_code) << r2.err;
  const nlohmann::json a = test::read_json(first / "summary.json");
  const nlohmann::json b = test::read_json(second / "summary.json");
  for (const char* key : {"metrics", "events", "final_state", "status", "divergence", "controller",
                          "samples", "samples_run", "final_time", "scenario"}) {
    EXPECT_EQ(a.at(key), b.at(key)) << key;
  }
  // The scenario.yaml written by the second run is the same text.
  EXPECT_EQ(test::read_text(first / "scenario.yaml"), test::read_text(second / "scenario.yaml"));
}

INSTANTIATE_TEST_SUITE_P(Scenarios, Rerun, ::testing::ValuesIn(kReruns),
                         [](const ::testing::TestParamInfo<RerunCase>& info) {
                           return std::string(info.param.name);
                         });

}  // namespace
}  // namespace quadtwist

namespace quadtwist {
namespace {

// Nothing is lost: the resolved file keeps the keys of the controller types not in use, so
// `--controller OTHER` on it runs with the same gains as on the original.
TEST(YamlResolved, KeepsTheKeysOfOtherControllerTypes) {
  const Scenario sc =
      parse_scenario("controller: {type: astsmc, kp: 3, lambda1: 4, k: 5}\n", "t.yaml");
  const Scenario again = parse_scenario(to_yaml(sc), "resolved.yaml", {"controller.type=pid"});
  EXPECT_EQ(again.controller.type, ControllerType::kPid);
  EXPECT_EQ(again.controller.kp, Vec6::Constant(3.0));
  EXPECT_EQ(again.controller.lambda1, Vec6::Constant(4.0));
  EXPECT_EQ(again.controller.k, Vec6::Constant(5.0));
}

TEST(YamlResolved, StepNeverOffPerAxisRoundTrips) {
  const Scenario sc = parse_scenario(
      "disturbance: [{type: step, offset: 1, t_on: 0.5, t_off: [2, null, 3, null, null, 1]}]\n",
      "t.yaml");
  ASSERT_EQ(sc.disturbance.size(), 1u);
  EXPECT_EQ(sc.disturbance[0].t_off[0], 2.0);
  EXPECT_TRUE(std::isinf(sc.disturbance[0].t_off[1]));
  const DisturbanceModel d(sc.disturbance);
  EXPECT_EQ(d.at(2.5)[0], 0.0);  // x switched off at 2 s
  EXPECT_EQ(d.at(2.5)[1], 1.0);  // y never switches off
  const Scenario again = parse_scenario(to_yaml(sc), "resolved.yaml");
  EXPECT_EQ(to_yaml(again), to_yaml(sc));
  EXPECT_TRUE(std::isinf(again.disturbance[0].t_off[3]));
}

}  // namespace
}  // namespace quadtwist
