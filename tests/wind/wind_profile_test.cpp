// The wind profile (docs/realistic-world.md#wind-profile): held outside its knots, linear in
// between, added to the mean before the gusts; a profile alone turns the wind layer on; bad
// input names the key.
#include <gtest/gtest.h>

#include <cmath>

#include "quadtwist/campaign/campaign.hpp"
#include "quadtwist/io/scenario_io.hpp"
#include "quadtwist/io/schema.hpp"
#include "quadtwist/sim/simulator.hpp"
#include "quadtwist/wind/wind.hpp"

namespace quadtwist {
namespace {

TEST(WindProfile, HeldOutsideLinearBetweenExactAtTheKnots) {
  WindParams w;
  w.profile_times = {1.0, 2.0, 4.0};
  w.profile_values = {Vec3(0, 1, 2), Vec3(2, -1, 2), Vec3(4, 3, -2)};
  EXPECT_EQ(w.profile(-5.0), Vec3(0, 1, 2));
  EXPECT_EQ(w.profile(1.0), Vec3(0, 1, 2));
  EXPECT_EQ(w.profile(2.0), Vec3(2, -1, 2));  // a knot: its value exactly
  EXPECT_EQ(w.profile(4.0), Vec3(4, 3, -2));
  EXPECT_EQ(w.profile(9.0), Vec3(4, 3, -2));
  const Vec3 mid = w.profile(1.5), late = w.profile(3.0);
  EXPECT_DOUBLE_EQ(mid[0], 1.0);
  EXPECT_DOUBLE_EQ(mid[1], 0.0);
  EXPECT_DOUBLE_EQ(mid[2], 2.0);
  EXPECT_DOUBLE_EQ(late[0], 3.0);
  EXPECT_DOUBLE_EQ(late[1], 1.0);
  EXPECT_DOUBLE_EQ(late[2], 0.0);
  EXPECT_TRUE(w.active());
  // A one-knot profile is a constant.
  WindParams c;
  c.profile_times = {3.0};
  c.profile_values = {Vec3(1, 2, 3)};
  EXPECT_EQ(c.profile(0.0), Vec3(1, 2, 3));
  EXPECT_EQ(c.profile(7.0), Vec3(1, 2, 3));
}

TEST(WindProfile, AddsToTheMeanAndAloneTurnsTheWindColumnsOn) {
  const LoadedScenario ls = load_scenario(
      "paper-deadband", {"duration=2", "wind.mean=[0.5, 0, 0]",
                         "wind.profile={times: [0.25, 1.25], values: [[0, 0, 0], [2, -1, 0.5]]}"});
  const WindParams& w = ls.scenario.wind;
  ASSERT_EQ(w.profile_times.size(), 2u);
  WindField field(w, ls.scenario.sample_time, ls.scenario.seed);
  for (std::int64_t k = 0; k < 2000; k += 37) {
    const double t = static_cast<double>(k) * 0.001;
    const Vec3 got = field.sample(k, t);
    const Vec3 want = w.mean + w.profile(t);
    EXPECT_EQ(got, want) << t;
  }
  // Alone: the layer is on (its columns are written), and the scenario round-trips.
  const LoadedScenario alone = load_scenario(
      "paper-deadband", {"duration=1", "wind.profile={times: [0], values: [[1, 0, 0]]}"});
  EXPECT_TRUE(alone.scenario.wind.active());
  const std::string yaml = to_yaml(alone.scenario);
  EXPECT_NE(yaml.find("profile:"), std::string::npos);
  const Scenario again = parse_scenario(yaml, "resolved", {});
  EXPECT_EQ(again.wind.profile_times, alone.scenario.wind.profile_times);
  EXPECT_EQ(again.wind.profile_values, alone.scenario.wind.profile_values);
  // Without one nothing is printed: every other scenario resolves as before.
  EXPECT_EQ(to_yaml(load_scenario("paper-deadband").scenario).find("profile"), std::string::npos);
}

TEST(WindProfile, ItsValuesAreKeysForSetVaryAndTune) {
  const LoadedScenario ls = load_scenario(
      "paper-deadband", {"wind.profile={times: [0, 1], values: [[0, 0, 0], [1, 2, 0]]}",
                         "wind.profile.values[1]=[3, -2, 0.5]"});
  EXPECT_EQ(ls.scenario.wind.profile_values[1], Vec3(3, -2, 0.5));
  EXPECT_EQ(ls.scenario.wind.profile_values[0], Vec3(0, 0, 0));
  const KeyInfo* k = find_key("wind.profile.values[1]");
  ASSERT_NE(k, nullptr);
  EXPECT_EQ(k->type, KeyType::kVector);
  EXPECT_EQ(find_key("vehicle.inertia[1]"), nullptr);  // a vector element is still no key
  // A campaign varies a component and sweeps another; each flight flies its drawn values.
  const campaign::Campaign c = campaign::parse_campaign(R"yaml(campaign:
  base: paper-deadband
  set: {duration: 1, wind.profile: {times: [0, 1], values: [[0, 0, 0], [1, 2, 0]]}}
  flights: 3
  controllers: [astsmc]
  vary:
    "wind.profile.values[1][0]": {uniform: [-2, 2]}
  sweep:
    - {key: "wind.profile.values[0][1]", values: [0, 1.5]}
)yaml",
                                                        "c.yaml", {});
  for (std::int64_t i = 0; i < 3; ++i) {
    const campaign::FlightDraw d = campaign::draw_flight(c, i, campaign::SweepPoint{0, 1});
    const Scenario sc = campaign::flight_scenario(c, d, "astsmc");
    EXPECT_EQ(sc.wind.profile_values[1][0], d.values[0]) << i;
    EXPECT_EQ(sc.wind.profile_values[0][1], 1.5) << i;
    EXPECT_EQ(sc.wind.profile_values[1][1], 2.0) << i;
  }
}

TEST(WindProfile, BadInputNamesTheKey) {
  const struct {
    const char* set;
    const char* key;
  } cases[] = {
      {"wind.profile={times: [0, 1], values: [[0, 0, 0]]}", "wind.profile.values"},
      {"wind.profile={times: [0, 0], values: [[0, 0, 0], [1, 1, 1]]}", "wind.profile.times[1]"},
      {"wind.profile={times: [], values: []}", "wind.profile.times"},
      {"wind.profile={times: [0], values: [[0, 0]]}", "wind.profile.values[0]"},
      {"wind.profile={times: [0], values: [[0, 0, .nan]]}", "wind.profile.values[0][2]"},
      {"wind.profile={times: [0], vals: [[0, 0, 0]]}", "wind.profile.vals"},
      // The schema's placeholder is not an element: one line naming it, not a crash.
      {"wind.profile.values[i]=[1, 2, 3]", "wind.profile.values[i]"},
      {"faults[i].type=rotor", "faults[i].type"},
  };
  for (const auto& c : cases) {
    try {
      (void)load_scenario("paper-deadband", {c.set});
      ADD_FAILURE() << c.set << ": accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), c.key) << c.set << ": " << e.what();
    }
  }
}

}  // namespace
}  // namespace quadtwist
