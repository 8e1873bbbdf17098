// `quadtwist campaign` with `sweep` end to end (docs/campaigns.md#envelopes): envelope.csv
// agrees with the rows of flights.csv and summary.json's margins with envelope.csv; the
// outputs do not depend on --jobs; a resumed sweep campaign gives the same outputs; worst/
// files re-run to their rows; named criteria get their columns.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <tuple>
#include <vector>

#include "cli/output_files.hpp"
#include "quadtwist/campaign/campaign.hpp"
#include "quadtwist/campaign/flight.hpp"
#include "test_util.hpp"

namespace quadtwist {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::q;

const std::string kSets = "--set duration=2 --set metrics.steady_after=1";
const std::vector<std::string> kSetsV = {"duration=2", "metrics.steady_after=1"};

std::string sweep_yaml() {
  return "campaign:\n  base: paper-deadband\n  flights: 4\n  seed: 21\n"
         "  controllers: [astsmc, pid]\n"
         "  vary:\n    vehicle.mass: {normal: [1.0, 0.05], min: 0.8}\n"
         "  success:\n    tight: {steady_rmse_p: 0.02, max_tilt_deg: 60}\n"
         "    loose: {steady_rmse_p: 0.5}\n"
         "  target: 0.5\n"
         "  sweep:\n    - {key: \"controller.kp[0]\", values: [6, 60, 3000]}\n"
         "    - {key: vehicle.inertia, scale: [1, 3]}\n";
}

std::map<std::string, std::string> tree(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file())
      out[fs::relative(e.path(), dir).generic_string()] = test::read_text(e.path());
  }
  return out;
}

TEST(CampaignSweepCli, EnvelopeAgreesWithFlightsAndJobsDoNotMatter) {
  const test::TempDir dir("campaign_sweep");
  const fs::path file = dir / "c.yaml";
  test::write_text(file, sweep_yaml());
  const auto r1 = test::run_cli("campaign " + q(file) + " --out " + q(dir / "j1") +
                                " --jobs 1 --quiet --no-plots --no-html " + kSets);
  ASSERT_EQ(r1.exit_code, 0) << r1.err;
  const auto r2 = test::run_cli("campaign " + q(file) + " --out " + q(dir / "j2") +
                                " --jobs 2 --quiet --no-plots --no-html " + kSets);
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  const auto t1 = tree(dir / "j1"), t2 = tree(dir / "j2");
  EXPECT_EQ(t1.size(), t2.size());
  for (const auto& [k, v] : t1) {
    ASSERT_TRUE(t2.count(k)) << k;
    EXPECT_TRUE(v == t2.at(k)) << k << " differs between --jobs 1 and 2";
  }
  const test::Csv f = test::read_csv(dir / "j1" / "flights.csv");
  // (3 + 2) grid values × 4 flights × 2 controllers, sorted by sweep point, flight, controller.
  ASSERT_EQ(f.rows.size(), 40u);
  EXPECT_EQ(f.header[0], "sweep");
  EXPECT_EQ(f.header[1], "sweep_value");
  EXPECT_LT(f.col("success_tight"), f.header.size());
  EXPECT_LT(f.col("success_loose"), f.header.size());
  EXPECT_EQ(f.rows[0][f.col("sweep")], "controller.kp[0]");
  EXPECT_EQ(f.rows[39][f.col("sweep")], "vehicle.inertia");
  EXPECT_EQ(f.rows[39][f.col("sweep_value")], "3");
  // The headline success is the first criterion.
  for (const auto& row : f.rows) EXPECT_EQ(row[f.col("success")], row[f.col("success_tight")]);
  // Common random numbers: flight i's drawn mass and seed are the same in every sweep point.
  std::map<std::string, std::pair<std::string, std::string>> by_flight;
  for (const auto& row : f.rows) {
    const auto [it, fresh] =
        by_flight.try_emplace(row[f.col("flight")], row[f.col("vehicle.mass")], row[f.col("seed")]);
    if (!fresh) {
      EXPECT_EQ(it->second.first, row[f.col("vehicle.mass")]);
      EXPECT_EQ(it->second.second, row[f.col("seed")]);
    }
  }
  // envelope.csv from flights.csv by hand.
  std::map<std::tuple<std::string, std::string, std::string, std::string>, std::array<int, 3>>
      count;  // (sweep, value, criterion, controller) → flights, successes, diverged
  for (const auto& row : f.rows) {
    for (const std::string k : {"tight", "loose"}) {
      auto& c =
          count[{row[f.col("sweep")], row[f.col("sweep_value")], k, row[f.col("controller")]}];
      ++c[0];
      c[1] += row[f.col("success_" + k)] == "1" ? 1 : 0;
      c[2] += row[f.col("status")] == "diverged" ? 1 : 0;
    }
  }
  const test::Csv e = test::read_csv(dir / "j1" / "envelope.csv");
  ASSERT_EQ(e.rows.size(), count.size());
  int pid_diverged = 0;
  for (const auto& row : e.rows) {
    const auto key = std::make_tuple(row[e.col("sweep")], row[e.col("value")],
                                     row[e.col("criterion")], row[e.col("controller")]);
    ASSERT_TRUE(count.count(key)) << row[e.col("sweep")] << " " << row[e.col("value")];
    const auto& c = count.at(key);
    EXPECT_EQ(std::stoi(row[e.col("flights")]), c[0]);
    EXPECT_EQ(std::stoi(row[e.col("successes")]), c[1]);
    EXPECT_EQ(std::stoi(row[e.col("diverged")]), c[2]);
    const campaign::Interval w = campaign::wilson_interval(c[1], c[0]);
    EXPECT_EQ(std::stod(row[e.col("wilson_low")]), w.low);
    if (row[e.col("controller")] == "pid" && row[e.col("value")] == "3000") pid_diverged += c[2];
  }
  EXPECT_GT(pid_diverged, 0) << "kp[0] = 3000 should make pid diverge";
  // summary.json: margins recomputed from envelope.csv.
  const json s = test::read_json(dir / "j1" / "summary.json");
  ASSERT_EQ(s.at("envelope").size(), 2u);
  for (const json& sw : s.at("envelope")) {
    for (const std::string k : {"tight", "loose"}) {
      for (const std::string ctl : {"astsmc", "pid"}) {
        std::vector<double> low, rate;
        std::vector<std::string> vals;
        for (const auto& row : e.rows) {
          if (row[e.col("sweep")] != sw.at("sweep") || row[e.col("criterion")] != k ||
              row[e.col("controller")] != ctl)
            continue;
          low.push_back(std::stod(row[e.col("wilson_low")]));
          rate.push_back(std::stod(row[e.col("rate")]));
          vals.push_back(row[e.col("value")]);
        }
        const campaign::Margins m = campaign::margins(low, rate, 0.5);
        const json& cj = sw.at("criteria").at(k).at(ctl);
        auto text = [&](const json& v) {
          return v.is_string() ? v.get<std::string>() : fmt::format("{}", v.get<double>());
        };
        EXPECT_EQ(text(cj.at("margin")), m.margin < 0 ? "none" : vals[m.margin]);
        EXPECT_EQ(text(cj.at("point_margin")), m.point_margin < 0 ? "none" : vals[m.point_margin]);
        EXPECT_EQ(cj.at("curve").size(), vals.size());
        if (k == "tight") {
          EXPECT_EQ(sw.at("controllers").at(ctl), cj);
        }
      }
    }
  }
  EXPECT_EQ(s.at("criteria").at("loose").at("controllers").at("pid").at("flights"), 20);
  const std::string md = test::read_text(dir / "j1" / "report.md");
  EXPECT_TRUE(test::contains(md, "## Margins")) << md;
  EXPECT_LT(md.find("## Margins"), md.find("## Per controller"));
}

TEST(CampaignSweepCli, WorstFilesRerunToTheirRowsAndResumeGivesTheSameOutputs) {
  const test::TempDir dir("campaign_sweep_resume");
  const fs::path file = dir / "c.yaml";
  test::write_text(file, sweep_yaml());
  const auto r = test::run_cli("campaign " + q(file) + " --out " + q(dir / "ref") +
                               " --jobs 1 --quiet --no-plots --no-html " + kSets);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // worst/: flight-I-sweepS-V.yaml re-runs to the row of (sweep S value V, flight I).
  const test::Csv f = test::read_csv(dir / "ref" / "flights.csv");
  const campaign::Campaign c =
      campaign::parse_campaign(test::read_text(file), file.string(), kSetsV, false);
  int checked = 0;
  for (const auto& e : fs::directory_iterator(dir / "ref" / "worst" / "astsmc")) {
    int i = -1, s = -1, v = -1;
    ASSERT_EQ(std::sscanf(e.path().filename().c_str(), "flight-%d-sweep%d-%d.yaml", &i, &s, &v), 3);
    const std::string label = c.sweeps[static_cast<std::size_t>(s)].label;
    const std::string value = campaign::sweep_value_text(c.sweeps[static_cast<std::size_t>(s)], v);
    std::size_t row = f.rows.size();
    for (std::size_t k = 0; k < f.rows.size(); ++k) {
      if (f.rows[k][f.col("sweep")] == label && f.rows[k][f.col("sweep_value")] == value &&
          f.rows[k][f.col("flight")] == std::to_string(i) &&
          f.rows[k][f.col("controller")] == "astsmc")
        row = k;
    }
    ASSERT_LT(row, f.rows.size()) << e.path();
    const fs::path out = dir / ("run-" + e.path().stem().string());
    (void)test::run_cli("run " + q(e.path()) + " --no-timeseries --no-plots --no-html --out " +
                        q(out));
    const json js = test::read_json(out / "summary.json");
    if (f.rows[row][f.col("status")] == "ok") {
      const json& a = js.at("metrics").at("axes");
      double sum = 0;
      for (const char* ax : {"x", "y", "z"}) {
        const double x = a.at(ax).at("rmse_steady").get<double>();
        sum += x * x;
      }
      EXPECT_EQ(fmt::format("{}", std::sqrt(sum)), f.rows[row][f.col("steady_rmse_p")]) << e.path();
    } else {
      EXPECT_EQ(js.at("status"), "diverged") << e.path();
    }
    ++checked;
  }
  EXPECT_EQ(checked, 5);
  // Resume: a record of some finished (point, flight, controller) written as the runner writes
  // it, then --resume flies only the rest and the outputs equal the uninterrupted run's.
  const fs::path out = dir / "out";
  fs::create_directories(out);
  test::write_text(out / "campaign.manifest.json", c.manifest);
  std::string part;
  int kept = 0;
  for (const campaign::SweepPoint p : campaign::sweep_points(c)) {
    for (std::int64_t i = 0; i < c.flights; i += 2) {  // every other flight, astsmc only
      part +=
          campaign::record_json(campaign::fly(c, campaign::draw_flight(c, i, p), "astsmc")) + "\n";
      ++kept;
    }
  }
  test::write_text(out / "flights.partial.jsonl", part);
  const auto rr = test::run_cli("campaign " + q(file) + " --out " + q(out) +
                                " --resume --jobs 2 --no-plots --no-html " + kSets);
  ASSERT_EQ(rr.exit_code, 0) << rr.err;
  EXPECT_TRUE(test::contains(rr.err, "(" + std::to_string(kept) + " already done)")) << rr.err;
  const auto ta = tree(dir / "ref"), tb = tree(out);
  EXPECT_EQ(ta.size(), tb.size());
  for (const auto& [k, v] : ta) {
    ASSERT_TRUE(tb.count(k)) << k;
    EXPECT_TRUE(v == tb.at(k)) << k << " differs after --resume";
  }
}

TEST(CampaignSweepCli, BadSweepIsOneLineNamingTheKeyBeforeAnyFlight) {
  const test::TempDir dir("campaign_sweep_bad");
  const std::string head =
      "campaign:\n  base: paper-deadband\n  flights: 3\n  vary:\n    vehicle.mass: {normal: [1, "
      "0.05]}\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {head + "  sweep: [{key: vehicle.mass, values: [1, 2]}]\n", "campaign.sweep[0].key"},
      {head + "  sweep: [{key: vehicle.mas, values: [1, 2]}]\n", "campaign.sweep[0].key"},
      {head + "  sweep: [{key: controller.adaptation, values: [1]}]\n", "campaign.sweep[0].key"},
      {head + "  sweep: [{key: vehicle.drag, values: []}]\n", "campaign.sweep[0].values"},
      {head + "  sweep: [{key: vehicle.drag, grid: {from: 0, to: 1, steps: 1}}]\n",
       "campaign.sweep[0].grid.steps"},
      {head + "  sweep: [{key: vehicle.drag, values: [1], extra: 2}]\n", "campaign.sweep[0].extra"},
      {head + "  target: 1.5\n", "campaign.target"},
      {head + "  success: {a: {steady_rmse_p: 1}, max_tilt_deg: 60}\n",
       "campaign.success.max_tilt_deg"},
      {head + "  sweep: [{key: vehicle.drag, values: [1, -3]}]\n", "vehicle.drag"},
  };
  for (const auto& [yaml, key] : cases) {
    const fs::path f = dir / "bad.yaml", out = dir / "out";
    test::write_text(f, yaml);
    const auto r = test::run_cli("campaign " + q(f) + " --out " + q(out) +
                                 " --quiet --no-plots --no-html " + kSets);
    EXPECT_EQ(r.exit_code, 2) << yaml << r.err;
    EXPECT_EQ(test::count_char(r.err, '\n'), 1u) << r.err;
    EXPECT_TRUE(test::contains(r.err, key)) << key << " in " << r.err;
    EXPECT_FALSE(fs::exists(out)) << yaml;
  }
}

}  // namespace
}  // namespace quadtwist
