// The campaign runner (include/quadtwist/study/campaign_run.hpp): records in (sweep point,
// flight, controller) order whatever the thread count, a resumed run (skip set) equal to an
// uninterrupted one, the stop flag, the unit of a record, and the first bad flight found
// before any flight on any thread count.
#include "quadtwist/study/campaign_run.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <map>
#include <string>
#include <vector>

#include "quadtwist/campaign/flight.hpp"
#include "quadtwist/io/scenario_io.hpp"

namespace quadtwist::study {
namespace {

const char* kSwept =
    "campaign:\n"
    "  base: paper-deadband\n"
    "  flights: 3\n"
    "  seed: 5\n"
    "  controllers: [astsmc, pid]\n"
    "  vary:\n"
    "    vehicle.mass: {uniform: [0.9, 1.1]}\n"
    "  sweep:\n"
    "    - {key: wind.turbulence.w20, values: [0, 5]}\n"
    "  success: {rmse_p: 0.5}\n";

campaign::Campaign swept() {
  return campaign::parse_campaign(kSwept, "swept.yaml", {"duration=0.3"});
}

TEST(CampaignRun, RecordsInUnitOrderOnAnyThreadCount) {
  const campaign::Campaign c = swept();
  const CampaignPlan plan(c);
  ASSERT_EQ(plan.units(), 6);  // 2 sweep values × 3 flights
  std::size_t calls = 0, last_total = 0;
  const auto one = run_campaign_in_memory(c, 1, [&](std::size_t done, std::size_t total) {
    EXPECT_EQ(done, ++calls);
    last_total = total;
  });
  EXPECT_EQ(calls, 12u);
  EXPECT_EQ(last_total, 12u);
  const auto three = run_campaign_in_memory(c, 3);
  ASSERT_EQ(one.size(), 12u);
  ASSERT_EQ(three.size(), 12u);
  for (std::size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(campaign::record_json(one[i]), campaign::record_json(three[i])) << i;
    EXPECT_EQ(plan.unit_of(one[i]), static_cast<std::int64_t>(i / 2)) << i;
    EXPECT_EQ(one[i].controller, c.controllers[i % 2]);
    // Unit u is flight u mod flights at sweep value u div flights.
    EXPECT_EQ(one[i].flight, static_cast<std::int64_t>((i / 2) % 3));
    EXPECT_EQ(one[i].sweep_index, static_cast<int>(i / 6));
  }
}

TEST(CampaignRun, LanesGiveTheRecordsOfFlightsFlownAlone) {
  // 7 flights (groups of 4 and 3, or 2, 2, 2, 1), a sweep point in the ideal world (lanes) and
  // one with wind (alone), a law that flies in lanes, one that adapts L (alone) and pid.
  const campaign::Campaign c = campaign::parse_campaign(
      "campaign:\n"
      "  base: paper-deadband\n"
      "  flights: 7\n"
      "  seed: 8\n"
      "  controllers: [astsmc, astsmc:barrier, pid]\n"
      "  vary:\n"
      "    vehicle.mass: {uniform: [0.8, 1.2]}\n"
      "    initial_state.position: {uniform: [-0.5, 0.5]}\n"
      "  sweep:\n"
      "    - {key: wind.turbulence.w20, values: [0, 5]}\n"
      "  success: {rmse_p: 0.5}\n",
      "lanes.yaml", {"duration=0.4"});
  const CampaignPlan plan(c);
  std::map<std::pair<std::int64_t, std::string>, std::string> alone;
  for (std::int64_t u = 0; u < plan.units(); ++u) {
    for (const std::string& ctl : c.controllers) {
      alone[{u, ctl}] = campaign::record_json(campaign::fly(c, plan.draw(u), ctl));
    }
  }
  std::vector<std::int64_t> units;
  for (std::int64_t u = 0; u < plan.units(); ++u) units.push_back(u);
  for (const bool lanes : {true, false}) {
    SCOPED_TRACE(lanes ? "lanes" : "no lanes");
    std::map<std::pair<std::int64_t, std::string>, std::string> got;
    fly_units(plan, units, {2, nullptr, nullptr, lanes}, [&](const campaign::FlightRecord& r) {
      got[{plan.unit_of(r), r.controller}] = campaign::record_json(r);
    });
    EXPECT_EQ(got, alone);
  }
  const auto in_memory = run_campaign_in_memory(c, 2);
  ASSERT_EQ(in_memory.size(), alone.size());
  for (const campaign::FlightRecord& r : in_memory) {
    EXPECT_EQ(campaign::record_json(r), (alone[{plan.unit_of(r), r.controller}]));
  }
}

TEST(CampaignRun, ResumedRunEqualsTheWholeRunAndStopEndsIt) {
  const campaign::Campaign c = swept();
  const CampaignPlan plan(c);
  const auto all = run_campaign_in_memory(c, 2);
  // Unit 1 fully done and unit 4's astsmc done: only the rest is flown.
  const DoneSet done = {{1, "astsmc"}, {1, "pid"}, {4, "astsmc"}};
  std::map<std::pair<std::int64_t, std::string>, std::string> got;
  fly_units(plan, {0, 1, 2, 3, 4, 5}, {2, &done, nullptr}, [&](const campaign::FlightRecord& r) {
    got[{plan.unit_of(r), r.controller}] = campaign::record_json(r);
  });
  EXPECT_EQ(got.size(), 12u - done.size());
  for (const campaign::FlightRecord& r : all) {
    const std::pair<std::int64_t, std::string> key{plan.unit_of(r), r.controller};
    if (done.count(key) > 0) {
      EXPECT_EQ(got.count(key), 0u);
    } else {
      EXPECT_EQ(got.at(key), campaign::record_json(r));
    }
  }
  const std::atomic<bool> stop{true};
  std::size_t flown = 0;
  fly_units(plan, {0, 1, 2}, {2, nullptr, &stop}, [&](const campaign::FlightRecord&) { ++flown; });
  EXPECT_EQ(flown, 0u);
}

TEST(CampaignRun, UnitOfAStaleRecordIsMinusOne) {
  const campaign::Campaign c = swept();
  const CampaignPlan plan(c);
  campaign::FlightRecord r;
  r.flight = 2;
  r.sweep = 0;
  r.sweep_index = 1;
  EXPECT_EQ(plan.unit_of(r), 5);
  r.flight = 3;  // beyond the campaign's flights
  EXPECT_EQ(plan.unit_of(r), -1);
  r.flight = 0;
  r.sweep_index = 2;  // beyond the sweep's values
  EXPECT_EQ(plan.unit_of(r), -1);
  r.sweep = -1;  // a record without sweep in a swept campaign
  EXPECT_EQ(plan.unit_of(r), -1);
}

TEST(CampaignRun, ValidationReportsTheFirstBadFlightOnAnyThreadCount) {
  // Half the masses are negative: the first bad flight by index is reported.
  const campaign::Campaign c = campaign::parse_campaign(
      "campaign:\n  base: paper\n  flights: 40\n  seed: 1\n  controllers: [pid]\n"
      "  vary:\n    vehicle.mass: {uniform: [-1, 1]}\n  success: {rmse_p: 1}\n",
      "bad.yaml", {}, /*validate_flights=*/false);
  const CampaignPlan plan(c);
  std::string first;
  for (std::int64_t i = 0; i < plan.units() && first.empty(); ++i) {
    try {
      (void)campaign::flight_scenario(c, plan.draw(i), "pid");
    } catch (const InputError& e) {
      first = e.what();
    }
  }
  ASSERT_FALSE(first.empty());
  for (int jobs : {1, 4}) {
    try {
      validate_units(plan, jobs);
      ADD_FAILURE() << "no error on " << jobs << " threads";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), first) << jobs;
    }
  }
}

}  // namespace
}  // namespace quadtwist::study
