// Campaign sweeps (docs/campaigns.md#envelopes): grid, scale, several keys and vector values
// expand to the documented --set lines; flight i has the same draws and seed at every grid
// value (common random numbers); margins and point margins on hand-made curves; named
// success criteria; bad input names the key.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "quadtwist/campaign/campaign.hpp"
#include "quadtwist/io/scenario_io.hpp"

namespace quadtwist::campaign {
namespace {

/// A campaign over paper-wind with one varied mass; `more` goes under `campaign:`.
std::string text(const std::string& more,
                 const std::string& vary = "  vary:\n    vehicle.mass: {normal: [1.0, 0.05]}\n") {
  return "campaign:\n  base: paper-wind\n  flights: 6\n  seed: 9\n" + vary + more;
}

Campaign parse(const std::string& t, bool validate = false) {
  return parse_campaign(t, "sweep.yaml", {}, validate);
}

std::string error_key(const std::string& t) {
  try {
    (void)parse(t, true);
  } catch (const InputError& e) {
    return e.key();
  }
  return "<no error>";
}

TEST(CampaignSweep, GridHasStepsValuesWithBothEndsExact) {
  const Campaign c =
      parse(text("  sweep:\n    - {key: wind.turbulence.w20, grid: {from: 0, to: "
                 "0.3, steps: 4}}\n    - {key: vehicle.drag, grid: {from: 1, to: "
                 "2, steps: 2}}\n"));
  ASSERT_EQ(c.sweeps.size(), 2u);
  const auto& v = c.sweeps[0].values;
  ASSERT_EQ(v.size(), 4u);
  EXPECT_EQ(v[0][0], 0.0);
  EXPECT_EQ(v[1][0], 0.0 + 0.3 * 1.0 / 3.0);
  EXPECT_EQ(v[2][0], 0.0 + 0.3 * 2.0 / 3.0);
  EXPECT_EQ(v[3][0], 0.3);  // exact, not 0 + 0.3·3/3 rounded
  ASSERT_EQ(c.sweeps[1].values.size(), 2u);
  EXPECT_EQ(c.sweeps[1].values[0][0], 1.0);
  EXPECT_EQ(c.sweeps[1].values[1][0], 2.0);
  EXPECT_EQ(c.target, 0.9);  // the default
  const std::vector<SweepPoint> p = sweep_points(c);
  ASSERT_EQ(p.size(), 6u);
  EXPECT_EQ(p[4].sweep, 1);
  EXPECT_EQ(p[4].index, 0);
  EXPECT_EQ(sweep_sets(c, {0, 3}), std::vector<std::string>{"wind.turbulence.w20=0.3"});
}

TEST(CampaignSweep, ScaleMultipliesTheBaseValuePerElementAndKeysAllTakeTheValue) {
  const Campaign c = parse(
      text("  sweep:\n    - {key: vehicle.inertia, scale: [1, 2.5]}\n"
           "    - {keys: [sensors.position.delay, sensors.velocity.delay], values: [0, 0.02]}\n"
           "    - {key: vehicle.inertia, values: [0.01, [0.004, 0.005, 0.006]]}\n"
           "    - {key: \"vehicle.inertia[2]\", values: [0.02]}\n"));
  const Scenario base = parse_scenario(c.base_text, c.base_source, {});
  const Scenario s = flight_scenario(c, draw_flight(c, 2, {0, 1}), "astsmc");
  for (int j = 0; j < 3; ++j) EXPECT_EQ(s.vehicle.inertia[j], base.vehicle.inertia[j] * 2.5) << j;
  const Scenario d = flight_scenario(c, draw_flight(c, 2, {1, 1}), "astsmc");
  EXPECT_EQ(d.sensors.position.delay, 0.02);
  EXPECT_EQ(d.sensors.velocity.delay, 0.02);
  EXPECT_EQ(d.sensors.attitude.delay, base.sensors.attitude.delay);  // not swept
  EXPECT_EQ(c.sweeps[1].label, "sensors.position.delay+sensors.velocity.delay");
  // A vector key: a scalar for every element, or one number per element.
  const Scenario e = flight_scenario(c, draw_flight(c, 0, {2, 0}), "pid");
  for (int j = 0; j < 3; ++j) EXPECT_EQ(e.vehicle.inertia[j], 0.01) << j;
  const Scenario f = flight_scenario(c, draw_flight(c, 0, {2, 1}), "pid");
  EXPECT_EQ(f.vehicle.inertia[0], 0.004);
  EXPECT_EQ(f.vehicle.inertia[1], 0.005);
  EXPECT_EQ(f.vehicle.inertia[2], 0.006);
  EXPECT_EQ(sweep_value_text(c.sweeps[2], 1), "[0.004 0.005 0.006]");
  // One element: the others keep the base.
  const Scenario g = flight_scenario(c, draw_flight(c, 0, {3, 0}), "pid");
  EXPECT_EQ(g.vehicle.inertia[0], base.vehicle.inertia[0]);
  EXPECT_EQ(g.vehicle.inertia[2], 0.02);
}

TEST(CampaignSweep, KeysReachElementsOfListsOfMaps) {
  const Campaign c = parse(
      "campaign:\n  base: paper-rotor-fault\n  flights: 2\n"
      "  sweep:\n    - {key: \"faults[0].effectiveness\", values: [0.9, 0.5]}\n"
      "    - {key: \"faults[0].t_start\", scale: [0.5]}\n");
  EXPECT_EQ(flight_scenario(c, draw_flight(c, 1, {0, 1}), "astsmc").faults.at(0).effectiveness,
            0.5);
  EXPECT_EQ(flight_scenario(c, draw_flight(c, 1, {0, 0}), "astsmc").faults.at(0).effectiveness,
            0.9);
  EXPECT_EQ(flight_scenario(c, draw_flight(c, 0, {1, 0}), "astsmc").faults.at(0).t_start, 2.5);
  EXPECT_EQ(error_key("campaign:\n  base: paper-rotor-fault\n  flights: 2\n  sweep: [{key: "
                      "\"faults[1].effectiveness\", values: [0.5]}]\n"),
            "campaign.sweep[0].key");
}

TEST(CampaignSweep, FlightIHasTheSameDrawsAndSeedAtEveryGridValue) {
  const Campaign c =
      parse(text("  sweep:\n    - {key: wind.turbulence.w20, values: [0, 5, 10]}\n"
                 "    - {key: vehicle.drag, scale: [1, 3]}\n",
                 "  vary:\n    vehicle.mass: {normal: [1.0, 0.05]}\n"
                 "    initial_state.position: {uniform: [-0.3, 0.3]}\n"));
  for (std::int64_t i = 0; i < c.flights; ++i) {
    const FlightDraw plain = draw_flight(c, i);
    for (const SweepPoint p : sweep_points(c)) {
      const FlightDraw d = draw_flight(c, i, p);
      EXPECT_EQ(d.values, plain.values) << i;
      EXPECT_EQ(d.seed, plain.seed) << i;
      for (const std::string ctl : {"astsmc", "pid"}) {
        const Scenario s = flight_scenario(c, d, ctl);
        EXPECT_EQ(s.vehicle.mass, plain.values[0]);
        EXPECT_EQ(s.initial_state.position[1], plain.values[2]);
        EXPECT_EQ(s.seed, plain.seed);
      }
    }
  }
  // And the swept value does differ between grid values.
  EXPECT_EQ(flight_scenario(c, draw_flight(c, 1, {0, 2}), "pid").wind.turbulence.w20, 10.0);
  EXPECT_EQ(flight_scenario(c, draw_flight(c, 1, {0, 1}), "pid").wind.turbulence.w20, 5.0);
}

TEST(CampaignSweep, MarginNeedsEveryValueUpToItAndPointMarginIsTheLastPointEstimate) {
  // Wilson low: passes, passes, fails, passes → margin index 1 (the value after a failure does
  // not count); point estimate ≥ 0.9 at 0, 1, 3 → point margin 3.
  Margins m = margins({0.95, 0.91, 0.80, 0.93}, {1.0, 0.97, 0.92, 0.99}, 0.9);
  EXPECT_EQ(m.margin, 1);
  EXPECT_EQ(m.point_margin, 3);
  // The first value fails: none; no point estimate reaches the target: none.
  m = margins({0.85, 0.95}, {0.88, 0.99}, 0.9);
  EXPECT_EQ(m.margin, -1);
  EXPECT_EQ(m.point_margin, 1);
  m = margins({0.1, 0.2}, {0.5, 0.6}, 0.9);
  EXPECT_EQ(m.margin, -1);
  EXPECT_EQ(m.point_margin, -1);
  // Exactly at the target counts; every value passes: the last.
  m = margins({0.9, 0.9, 0.95}, {0.9, 0.95, 1.0}, 0.9);
  EXPECT_EQ(m.margin, 2);
  EXPECT_EQ(m.point_margin, 2);
  // With Wilson intervals of counts: 20/20 → low 0.8389, 19/20 → 0.7639.
  const double l20 = wilson_interval(20, 20).low, l19 = wilson_interval(19, 20).low;
  m = margins({l20, l20, l19}, {1.0, 1.0, 0.95}, 0.8);
  EXPECT_EQ(m.margin, 1);
  EXPECT_EQ(m.point_margin, 2);
}

TEST(CampaignSweep, NamedCriteria) {
  const Campaign c =
      parse(text("  success:\n    tracks: {steady_rmse_p: 0.05, max_tilt_deg: 60}\n"
                 "    flies: {steady_rmse_p: 0.5}\n  target: 0.8\n"));
  ASSERT_EQ(c.criteria.size(), 2u);
  EXPECT_EQ(c.criteria[0].name, "tracks");
  EXPECT_EQ(c.criteria[1].name, "flies");
  ASSERT_EQ(c.criteria[1].bounds.size(), 1u);
  EXPECT_EQ(c.criteria[1].bounds[0].second, 0.5);
  EXPECT_EQ(c.success, c.criteria[0].bounds);  // the first is the headline
  EXPECT_EQ(c.target, 0.8);
  const Campaign one = parse(text("  success: {steady_rmse_p: 0.05}\n"));
  EXPECT_TRUE(one.criteria.empty());
  EXPECT_EQ(one.success.size(), 1u);
}

TEST(CampaignSweep, ManifestCoversTheSweepAndTheTargetOnlyWhenGiven) {
  const Campaign a = parse(text(""));
  EXPECT_EQ(a.manifest.find("sweep"), std::string::npos);
  EXPECT_EQ(a.manifest.find("target"), std::string::npos);
  const Campaign b = parse(text("  sweep: [{key: vehicle.drag, values: [1, 2]}]\n"));
  const Campaign b2 = parse(text("  sweep: [{key: vehicle.drag, values: [1, 3]}]\n"));
  const Campaign t = parse(text("  sweep: [{key: vehicle.drag, values: [1, 2]}]\n  target: 0.8\n"));
  EXPECT_NE(b.manifest, b2.manifest);
  EXPECT_NE(b.manifest, t.manifest);
}

TEST(CampaignSweep, BadInputNamesTheKey) {
  auto sw = [](const std::string& items) { return text("  sweep:\n" + items); };
  EXPECT_EQ(error_key(sw("    - {key: vehicle.mass, values: [1, 2]}\n")), "campaign.sweep[0].key");
  EXPECT_EQ(error_key(sw("    - {key: vehicle.mas, values: [1, 2]}\n")), "campaign.sweep[0].key");
  EXPECT_EQ(error_key(sw("    - {key: controller.adaptation, values: [1]}\n")),
            "campaign.sweep[0].key");
  EXPECT_EQ(error_key(sw("    - {keys: [vehicle.drag, vehicle.mass], values: [1]}\n")),
            "campaign.sweep[0].keys[1]");
  EXPECT_EQ(error_key(sw("    - {key: vehicle.drag, values: []}\n")), "campaign.sweep[0].values");
  EXPECT_EQ(error_key(sw("    - {key: vehicle.drag, scale: []}\n")), "campaign.sweep[0].scale");
  EXPECT_EQ(error_key(sw("    - {key: vehicle.drag, grid: {from: 0, to: 1, steps: 1}}\n")),
            "campaign.sweep[0].grid.steps");
  EXPECT_EQ(error_key(sw("    - {key: vehicle.drag, grid: {from: 0, to: 1}}\n")),
            "campaign.sweep[0].grid.steps");
  EXPECT_EQ(error_key(sw("    - {key: vehicle.drag, grid: {from: 0, to: 1, step: 3}}\n")),
            "campaign.sweep[0].grid.step");
  EXPECT_EQ(error_key(sw("    - {key: vehicle.drag, value: [1]}\n")), "campaign.sweep[0].value");
  EXPECT_EQ(error_key(sw("    - {key: vehicle.drag, values: [1], scale: [2]}\n")),
            "campaign.sweep[0]");
  EXPECT_EQ(error_key(sw("    - {key: vehicle.drag}\n")), "campaign.sweep[0]");
  EXPECT_EQ(error_key(sw("    - {values: [1]}\n")), "campaign.sweep[0]");
  EXPECT_EQ(error_key(sw("    - {key: vehicle.drag, values: [1, [1, 2]]}\n")),
            "campaign.sweep[0].values[1]");
  EXPECT_EQ(error_key(sw("    - {key: vehicle.inertia, values: [[1, 2]]}\n")),
            "campaign.sweep[0].values[0]");
  EXPECT_EQ(error_key(sw("    - {key: vehicle.drag, values: [1, x]}\n")),
            "campaign.sweep[0].values[1]");
  EXPECT_EQ(error_key(sw("    - {key: controller.max_tilt, scale: [1, 2]}\n")),
            "campaign.sweep[0].scale");
  EXPECT_EQ(error_key(text("  sweep: []\n")), "campaign.sweep");
  // A swept value that fails scenario validation names the scenario key.
  EXPECT_EQ(error_key(sw("    - {key: vehicle.drag, values: [1, -5]}\n")), "vehicle.drag");
  EXPECT_EQ(error_key(text("  target: 1\n")), "campaign.target");
  EXPECT_EQ(error_key(text("  target: 0\n")), "campaign.target");
  EXPECT_EQ(error_key(text("  target: -0.5\n")), "campaign.target");
  EXPECT_EQ(error_key(text("  success: {tracks: {steady_rmse_p: 0.05}, max_tilt_deg: 60}\n")),
            "campaign.success.max_tilt_deg");
  EXPECT_EQ(error_key(text("  success: {tracks: {steady_rmse: 0.05}}\n")),
            "campaign.success.tracks.steady_rmse");
}

}  // namespace
}  // namespace quadtwist::campaign
