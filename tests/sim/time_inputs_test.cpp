// The tabulated time inputs (docs/performance.md#time-inputs): a run that reads the reference
// and the disturbance from a TimeInputs table gives the bits of the run that evaluates them,
// for every layer set, substeps, reference and disturbance type, and a run that diverges; a
// table is used only for the scenario it was made for; the cache makes a table on the second
// request and keeps its memory bounded.
#include "quadtwist/sim/time_inputs.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "quadtwist/io/presets.hpp"
#include "quadtwist/io/results.hpp"
#include "quadtwist/io/scenario_io.hpp"
#include "quadtwist/sim/simulator.hpp"

namespace quadtwist {
namespace {

Scenario preset(const std::string& name, const std::vector<std::string>& sets) {
  return parse_scenario(std::string(find_preset(name)->yaml), "preset " + name, sets);
}

/// Every sample's state and input, as raw doubles.
struct Recorder : RowSink {
  std::vector<double> values;
  void on_row(std::int64_t /*k*/, double t, const Vec12& x, const ControlOutput& c) override {
    values.push_back(t);
    values.insert(values.end(), x.data(), x.data() + 12);
    values.push_back(c.input.u1);
    values.insert(values.end(), c.input.torque.data(), c.input.torque.data() + 3);
    values.insert(values.end(), c.desired.data(), c.desired.data() + 6);
  }
};

struct Flown {
  std::vector<double> rows;
  std::string summary;
  std::int64_t samples = 0;
};

Flown fly(const Scenario& sc, const TimeInputs* table) {
  Recorder rec;
  const RunResult r = simulate(sc, nullptr, nullptr, &rec, table);
  return {rec.values, summary_json(sc, r, {"t", "s", "v"}), r.samples_run};
}

void expect_same_bits(const Flown& a, const Flown& b) {
  EXPECT_EQ(a.samples, b.samples);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  EXPECT_EQ(std::memcmp(a.rows.data(), b.rows.data(), a.rows.size() * sizeof(double)), 0);
  EXPECT_EQ(a.summary, b.summary);
}

TEST(TimeInputs, TabulatedRunsGiveTheBitsOfEvaluatedRuns) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {"paper-deadband", {"duration=3"}},
      {"paper-deadband", {"duration=2", "substeps=3", "controller.type=stsmc"}},
      {"paper-realistic", {"duration=2"}},  // wind, rotors, sensors
      {"paper-rotor-fault", {"duration=3"}},
      {"paper-deadband",
       {"duration=2", "reference.type=lemniscate",
        "reference.yaw={type: sine, amplitude: 0.3, "
        "omega: 2}"}},
      {"paper-deadband",
       {"duration=2", "reference.type=setpoint",
        "disturbance=[{type: step, offset: [0.5, 0, -0.2, 0.1, 0, 0], t_on: [0.5, 0, 1, 0.2, "
        "0, 0]}, {type: sine, amplitude: [0.2, 0, 0, 0, 0.1, 0], omega: [3, 0, 0, 0, 7, 0]}]"}},
      {"paper-deadband", {"duration=3", "controller.beta3=[1000, 1000, 1000, 100, 100, 100]"}},
  };
  for (const auto& [name, sets] : cases) {
    SCOPED_TRACE(name + " " + sets.back());
    const Scenario sc = preset(name, sets);
    const TimeInputs table(sc);
    ASSERT_TRUE(table.matches(sc));
    const Flown live = fly(sc, nullptr);
    const Flown tabulated = fly(sc, &table);
    expect_same_bits(live, tabulated);
    EXPECT_GT(live.samples, 0);
  }
  // The last case diverges (at 0.6 s) (the table must serve a run that stops early).
  const Scenario light = preset(
      "paper-deadband", {"duration=3", "controller.beta3=[1000, 1000, 1000, 100, 100, 100]"});
  EXPECT_LT(simulate(light).samples_run, light.samples());
}

TEST(TimeInputs, ATableServesOnlyRunsWithItsInputs) {
  const Scenario sc = preset("paper-deadband", {"duration=1"});
  const TimeInputs table(sc);
  // What the flights of a campaign vary does not change the time inputs.
  for (const char* same : {"vehicle.mass=1.2", "controller.type=pid",
                           "initial_state.position=[1, "
                           "0, 0]",
                           "seed=7"}) {
    EXPECT_TRUE(table.matches(preset("paper-deadband", {"duration=1", same}))) << same;
  }
  for (const char* other :
       {"duration=1.001", "sample_time=0.002", "substeps=2", "reference.radius=1.5",
        "reference.yaw.value=-0", "reference.type=lemniscate",
        "disturbance=[{type: sine, amplitude: [0.5, 0.5, 0.5, 0.5, 0.5, 0.5], "
        "omega: [0.5, 0.5, 0.5, 1, 1, 1.0000000000000002]}]"}) {
    const Scenario changed = preset("paper-deadband", {"duration=1", other});
    EXPECT_FALSE(table.matches(changed)) << other;
    // Handed the wrong table, simulate evaluates the inputs itself.
    if (changed.samples() == sc.samples()) {
      expect_same_bits(fly(changed, nullptr), fly(changed, &table));
    }
  }
}

TEST(TimeInputs, TheCacheTabulatesOnTheSecondRequestWithinItsBounds) {
  const Scenario a = preset("paper-deadband", {"duration=1"});
  const Scenario a2 = preset("paper-deadband", {"duration=1", "vehicle.mass=1.1"});
  const Scenario b = preset("paper-deadband", {"duration=1", "reference.radius=2"});
  TimeInputsCache cache(1, 1u << 20);
  EXPECT_EQ(cache.get(a), nullptr);  // first request: remembered only
  const auto t1 = cache.get(a2);     // the same inputs: tabulated
  ASSERT_NE(t1, nullptr);
  EXPECT_TRUE(t1->matches(a));
  EXPECT_EQ(cache.get(a), t1);       // and kept
  EXPECT_EQ(cache.get(b), nullptr);  // one entry: b evicts a
  EXPECT_EQ(cache.get(a), nullptr);
  // Too large for the cache's bound: never tabulated.
  const Scenario long_run = preset("paper-deadband", {"duration=20"});
  ASSERT_GT(TimeInputs::bytes(long_run), std::size_t{1} << 20);
  EXPECT_EQ(cache.get(long_run), nullptr);
  EXPECT_EQ(cache.get(long_run), nullptr);
}

}  // namespace
}  // namespace quadtwist
