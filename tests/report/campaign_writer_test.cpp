// The campaign's files written in process (include/quadtwist/report/campaign.hpp): one row of
// flights.csv per record in the records' order, summary.json's counts equal to the records',
// worst/ files that re-run to their record, the envelope of a sweep (study/envelope.hpp)
// counting the records that passed, no warning without figures.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "quadtwist/io/scenario_io.hpp"
#include "quadtwist/metrics/named.hpp"
#include "quadtwist/report/campaign.hpp"
#include "quadtwist/sim/simulator.hpp"
#include "quadtwist/study/campaign_run.hpp"
#include "quadtwist/study/envelope.hpp"
#include "test_util.hpp"

namespace quadtwist::report {
namespace {

TEST(CampaignWriter, FilesHoldTheRecords) {
  const campaign::Campaign c = campaign::parse_campaign(
      "campaign:\n  base: paper-deadband\n  flights: 3\n  seed: 9\n"
      "  controllers: [astsmc, pid]\n  vary:\n    vehicle.mass: {uniform: [0.9, 1.1]}\n"
      "  sweep:\n    - {key: vehicle.drag, values: [0, 0.5]}\n  success: {rmse_p: 0.05}\n",
      "w.yaml", {"duration=0.3"});
  const auto recs = study::run_campaign_in_memory(c, 2);
  const auto dir = test::fresh_dir("campaign_writer");
  std::ostringstream log;
  write_campaign_outputs(dir, c, recs, /*plots=*/false, &log);
  EXPECT_EQ(log.str(), "");
  std::istringstream csv(test::read_text(dir / "flights.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("sweep,sweep_value,flight,controller,seed,vehicle.mass,", 0), 0u) << line;
  for (const campaign::FlightRecord& r : recs) {
    ASSERT_TRUE(std::getline(csv, line));
    const std::string lead =
        "vehicle.drag," + campaign::sweep_value_text(c.sweeps[0], r.sweep_index) + "," +
        std::to_string(r.flight) + "," + r.controller + "," + std::to_string(r.seed) + ",";
    EXPECT_EQ(line.rfind(lead, 0), 0u) << line;
  }
  EXPECT_FALSE(std::getline(csv, line));
  const auto s = nlohmann::json::parse(test::read_text(dir / "summary.json"));
  EXPECT_EQ(s["runs"], recs.size());
  const study::Envelope e = study::envelope(c, recs);
  for (const std::string& ctl : c.controllers) {
    std::int64_t ok = 0, n = 0;
    for (const campaign::FlightRecord& r : recs) {
      if (r.controller != ctl) continue;
      ++n;
      ok += r.success ? 1 : 0;
    }
    EXPECT_EQ(s["controllers"][ctl]["flights"], n);
    EXPECT_EQ(s["controllers"][ctl]["successes"], ok);
    std::int64_t curve_ok = 0;
    for (const study::EnvelopeCurve& cv : e.curves) {
      if (cv.controller != ctl) continue;
      for (std::int64_t k : cv.successes) curve_ok += k;
    }
    EXPECT_EQ(curve_ok, ok) << ctl;
  }
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / "envelope.csv"));
  // Every worst file re-runs to its record's numbers (docs/campaigns.md#outputs).
  const auto& names = metric_names();
  const auto k =
      static_cast<std::size_t>(std::find(names.begin(), names.end(), "rmse_p") - names.begin());
  bool found = false;
  for (const auto& f : std::filesystem::directory_iterator(dir / "worst" / "pid")) {
    const RunResult res = simulate(load_scenario(f.path().string()).scenario);
    for (const campaign::FlightRecord& r : recs) {
      const std::string name = "flight-" + std::to_string(r.flight) + "-sweep0-" +
                               std::to_string(r.sweep_index) + ".yaml";
      if (r.controller != "pid" || f.path().filename() != name) continue;
      EXPECT_EQ(res.status == RunStatus::kOk, r.ok);
      EXPECT_EQ(metric_value(res, "rmse_p", c.duration), r.metrics[k]) << name;
      found = true;
    }
  }
  EXPECT_TRUE(found);
}

}  // namespace
}  // namespace quadtwist::report
