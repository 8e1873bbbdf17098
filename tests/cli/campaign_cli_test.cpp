// `quadtwist campaign` end to end (docs/campaigns.md): the outputs do not depend on --jobs
// (flights or figures, also in a folder whose name has a quote); flights.csv agrees with the
// library's draws, the success criteria and summary.json; worst/ files re-run to their rows.
#include <gtest/gtest.h>

#include "cli/campaign_cli_util.hpp"

namespace quadtwist::campaign_cli {
namespace {

TEST(CampaignCli, JobsOneAndTwoGiveByteIdenticalOutputs) {
  const test::TempDir dir("campaign_jobs");
  const fs::path file = dir / "c.yaml";
  test::write_text(file, campaign_yaml(24));
  const auto r1 =
      campaign(q(file) + " --out " + q(dir / "j1") + " --jobs 1 --no-plots --no-html " + kSets);
  ASSERT_EQ(r1.exit_code, 0) << r1.err;
  const auto r2 = campaign(q(file) + " --out " + q(dir / "j2") +
                           " --jobs 2 --quiet --no-plots --no-html " + kSets);
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  expect_same_outputs(dir / "j1", dir / "j2");
  // Complete: the record is gone, the worst files are there.
  EXPECT_FALSE(fs::exists(dir / "j1" / "flights.partial.jsonl"));
  EXPECT_EQ(test::list_dir(dir / "j1" / "worst"), (std::set<std::string>{"astsmc", "pid"}));
  EXPECT_EQ(test::list_dir(dir / "j1" / "worst" / "pid").size(), 5u);
  EXPECT_FALSE(fs::exists(dir / "j1" / "figures"));
  // Progress on stderr (done/total, rate, ETA) unless --quiet; a summary on stdout.
  EXPECT_TRUE(contains(r1.err, "48/48 flights")) << r1.err;
  EXPECT_TRUE(contains(r1.err, "flights/s")) << r1.err;
  EXPECT_TRUE(contains(r1.err, "ETA")) << r1.err;
  EXPECT_TRUE(contains(r1.out, "astsmc")) << r1.out;
  EXPECT_TRUE(contains(r1.out, "pid")) << r1.out;
  EXPECT_TRUE(r2.err.empty()) << r2.err;
}

TEST(CampaignCli, FiguresDoNotDependOnJobs) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "no gnuplot";
  const test::TempDir dir("campaign_figs");
  const fs::path file = dir / "c.yaml";
  // One varied key: few figures (gnuplot is the slow part).
  test::write_text(file,
                   "campaign:\n  base: paper-deadband\n  flights: 8\n  controllers: [astsmc, smc]\n"
                   "  vary:\n    vehicle.mass: {uniform: [0.8, 1.2]}\n");
  for (const char* j : {"1", "2"}) {
    const auto r = campaign(q(file) + " --out " + q(dir / (std::string("j") + j)) + " --jobs " + j +
                            " --quiet --no-html " + kSets);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  expect_same_outputs(dir / "j1", dir / "j2");
  const auto fa = tree(dir / "j1", true), fb = tree(dir / "j2", true);
  std::size_t dats = 0;
  for (const auto& [k, v] : fa) {
    if (!k.starts_with("figures/")) continue;
    ASSERT_TRUE(fb.count(k)) << k;
    if (k.ends_with(".dat")) {
      ++dats;
      EXPECT_TRUE(v == fb.at(k)) << k;
    }
  }
  EXPECT_GT(dats, 0u);
  for (const char* f : {"figures/cdf_steady_rmse.png", "figures/cdf_steady_rmse.svg",
                        "figures/box_steady_rmse.png", "figures/box_steady_rmse.svg",
                        "figures/scatter_vehicle_mass.png", "figures/scatter_vehicle_mass.svg",
                        "figures/success_vehicle_mass.png", "figures/success_vehicle_mass.svg"}) {
    EXPECT_TRUE(fa.count(f)) << f;
  }
  EXPECT_TRUE(contains(fa.at("report.md"), "figures/cdf_steady_rmse.png"));
}

/// A path as shell text: single-quoted, a quote inside written as '\''.
std::string shell_quote(const fs::path& p) {
  std::string s = "'";
  for (char ch : p.string()) s += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return s + "'";
}

TEST(CampaignCli, FiguresInAFolderWhoseNameHasAQuote) {
  // gnuplot used to be started through the shell with gnuplot-style quoting: a `'` in the
  // output folder's name broke the command and the campaign exited 0 with no figure.
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "no gnuplot";
  const test::TempDir dir("campaign_quote");
  const fs::path file = dir / "c.yaml";
  test::write_text(file,
                   "campaign:\n  base: paper-deadband\n  flights: 3\n  controllers: [astsmc]\n"
                   "  vary:\n    vehicle.mass: {uniform: [0.8, 1.2]}\n");
  const fs::path out = dir / "it's a dir";
  const auto r = campaign(q(file) + " --out " + shell_quote(out) +
                          " --quiet --no-html --set duration=1 --set metrics.steady_after=0.5");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(contains(r.err, "warning")) << r.err;
  // The figures a plain folder gets (3 flights of one controller: no box plot there either).
  EXPECT_FALSE(contains(r.err, "cdf_steady_rmse")) << r.err;
  for (const char* f : {"cdf_steady_rmse.png", "cdf_steady_rmse.svg", "scatter_vehicle_mass.png",
                        "success_vehicle_mass.svg"}) {
    EXPECT_TRUE(fs::is_regular_file(out / "figures" / f)) << f;
  }
}

// --- What the outputs say ------------------------------------------------------------------

TEST(CampaignCli, FlightsCsvAgreesWithTheDrawsTheCriteriaAndTheSummary) {
  const test::TempDir dir("campaign_csv");
  const fs::path file = dir / "c.yaml";
  test::write_text(file, campaign_yaml(20));
  const auto r =
      campaign(q(file) + " --out " + q(dir / "o") + " --quiet --no-plots --no-html " + kSets);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const test::Csv csv = test::read_csv(dir / "o" / "flights.csv");
  const campaign::Campaign c =
      campaign::parse_campaign(test::read_text(file), file.string(), kSetsV);
  const std::vector<std::string> drawn = campaign::drawn_columns(c);
  // Header: flight, controller, seed, the drawn columns, status, diverged_at, success, the
  // metrics by name, λ1 final and max.
  std::vector<std::string> header = {"flight", "controller", "seed"};
  header.insert(header.end(), drawn.begin(), drawn.end());
  for (const char* h : {"status", "diverged_at", "success"}) header.emplace_back(h);
  for (const std::string& m : metric_names()) header.push_back(m);
  for (const char* g : {"lambda1_final_", "lambda1_max_"})
    for (const char* ax : {"x", "y", "z", "phi", "theta", "psi"})
      header.push_back(std::string(g) + ax);
  EXPECT_EQ(csv.header, header);
  EXPECT_EQ(drawn,
            (std::vector<std::string>{"vehicle.mass", "vehicle.inertia[0]", "vehicle.inertia[1]",
                                      "vehicle.inertia[2]", "initial_state.position[0]",
                                      "initial_state.position[1]", "initial_state.position[2]",
                                      "controller.beta1[0]", "controller.kp[0]"}));
  ASSERT_EQ(csv.rows.size(), 40u);
  std::map<std::string, int> successes, diverged;
  std::map<std::string, std::vector<double>> rmse;
  for (std::size_t i = 0; i < csv.rows.size(); ++i) {
    ASSERT_EQ(csv.rows[i].size(), header.size()) << "row " << i;
    // Sorted by flight, then controller in the campaign's order.
    const auto flight = static_cast<std::int64_t>(i / 2);
    const std::string ctl = i % 2 == 0 ? "astsmc" : "pid";
    EXPECT_EQ(csv.rows[i][0], std::to_string(flight));
    EXPECT_EQ(csv.rows[i][1], ctl);
    // The library's draws, exactly (common random numbers: both controllers).
    const campaign::FlightDraw d = campaign::draw_flight(c, flight);
    EXPECT_EQ(csv.rows[i][2], std::to_string(d.seed));
    for (std::size_t k = 0; k < drawn.size(); ++k)
      EXPECT_EQ(cell(csv, i, drawn[k]), d.values[k]) << "row " << i << " " << drawn[k];
    // Success: status ok and every metric within its bound.
    const bool ok = csv.rows[i][csv.col("status")] == "ok";
    const double srm = cell(csv, i, "steady_rmse_p"), tilt = cell(csv, i, "max_tilt_deg");
    const bool expect_success = ok && srm <= 0.5 && tilt <= 25;
    EXPECT_EQ(csv.rows[i][csv.col("success")], expect_success ? "1" : "0") << "row " << i;
    if (ok) {
      EXPECT_TRUE(csv.rows[i][csv.col("diverged_at")].empty());
      rmse[ctl].push_back(srm);
    } else {
      EXPECT_EQ(csv.rows[i][csv.col("status")], "diverged");
      EXPECT_GT(cell(csv, i, "diverged_at"), 0.0);
      EXPECT_TRUE(csv.rows[i][csv.col("steady_rmse_p")].empty());  // no meaningful metric
      ++diverged[ctl];
    }
    successes[ctl] += expect_success ? 1 : 0;
  }
  EXPECT_GT(diverged["pid"], 0) << "the campaign should make pid diverge on some flights";
  EXPECT_GT(successes["astsmc"], 0);
  EXPECT_LT(successes["astsmc"], 20);

  const json s = test::read_json(dir / "o" / "summary.json");
  EXPECT_EQ(s.at("runs"), 40);
  EXPECT_EQ(s.at("campaign").at("flights"), 20);
  for (const std::string ctl : {"astsmc", "pid"}) {
    const json& j = s.at("controllers").at(ctl);
    EXPECT_EQ(j.at("flights"), 20);
    EXPECT_EQ(j.at("successes"), successes[ctl]);
    EXPECT_EQ(j.at("divergences"), diverged[ctl]);
    EXPECT_EQ(j.at("success_rate").get<double>(), successes[ctl] / 20.0);
    const campaign::Interval w = campaign::wilson_interval(successes[ctl], 20);
    EXPECT_EQ(j.at("wilson_95").at(0).get<double>(), w.low);
    EXPECT_EQ(j.at("wilson_95").at(1).get<double>(), w.high);
    std::vector<double> v = rmse[ctl];
    std::sort(v.begin(), v.end());
    const json& m = j.at("metrics").at("steady_rmse_p");
    EXPECT_EQ(m.at("n"), v.size());
    EXPECT_EQ(m.at("median").get<double>(), campaign::percentile_sorted(v, 0.5));
    EXPECT_EQ(m.at("p95").get<double>(), campaign::percentile_sorted(v, 0.95));
    EXPECT_EQ(m.at("max").get<double>(), v.back());
    // The worst five: diverged first (earliest first), then the largest steady RMSE.
    struct Rank {
      bool ok;
      double key;  // diverged_at, or −steady RMSE
      std::int64_t flight;
    };
    std::vector<Rank> order;
    for (std::size_t i = 0; i < csv.rows.size(); ++i) {
      if (csv.rows[i][1] != ctl) continue;
      const bool ok = csv.rows[i][csv.col("status")] == "ok";
      order.push_back({ok, ok ? -cell(csv, i, "steady_rmse_p") : cell(csv, i, "diverged_at"),
                       std::stoll(csv.rows[i][0])});
    }
    std::sort(order.begin(), order.end(), [](const Rank& a, const Rank& b) {
      if (a.ok != b.ok) return !a.ok;
      return a.key != b.key ? a.key < b.key : a.flight < b.flight;
    });
    const auto& wf = j.at("worst_flights");
    ASSERT_EQ(wf.size(), 5u);
    for (std::size_t k = 0; k < 5; ++k) {
      EXPECT_EQ(wf[k].get<std::int64_t>(), order[k].flight) << ctl << " worst #" << k;
      EXPECT_TRUE(fs::exists(dir / "o" / "worst" / ctl /
                             ("flight-" + std::to_string(wf[k].get<std::int64_t>()) + ".yaml")));
    }
    EXPECT_EQ(test::list_dir(dir / "o" / "worst" / ctl).size(), 5u);
  }
  // report.md names the campaign, the criteria and the worst flights.
  const std::string md = test::read_text(dir / "o" / "report.md");
  EXPECT_TRUE(contains(md, "steady_rmse_p ≤ 0.5")) << md;
  EXPECT_TRUE(contains(md, "Wilson")) << md;
  EXPECT_TRUE(contains(md, "worst/astsmc/flight-")) << md;
  EXPECT_TRUE(contains(md, "`vehicle.mass`")) << md;
}

TEST(CampaignCli, WorstFilesRerunToTheirRows) {
  const test::TempDir dir("campaign_worst");
  const fs::path file = dir / "c.yaml";
  test::write_text(file, campaign_yaml(12));
  const auto r =
      campaign(q(file) + " --out " + q(dir / "o") + " --quiet --no-plots --no-html " + kSets);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const test::Csv csv = test::read_csv(dir / "o" / "flights.csv");
  std::map<std::string, std::size_t> row;
  for (std::size_t i = 0; i < csv.rows.size(); ++i) row[row_key(csv, i)] = i;
  int checked = 0, diverged = 0;
  for (const std::string ctl : {"astsmc", "pid"}) {
    for (const auto& e : fs::directory_iterator(dir / "o" / "worst" / ctl)) {
      const std::string stem = e.path().stem().string();  // flight-<i>
      ASSERT_TRUE(stem.starts_with("flight-")) << stem;
      const std::string key = stem.substr(7) + "/" + ctl;
      ASSERT_TRUE(row.count(key)) << key;
      const std::size_t i = row[key];
      const fs::path out = dir / ("run-" + ctl + "-" + stem);
      const auto rr = test::run_cli("run " + q(e.path()) +
                                    " --no-timeseries --no-plots --no-html --out " + q(out));
      const json s = test::read_json(out / "summary.json");
      EXPECT_EQ(s.at("controller"), ctl);
      if (csv.rows[i][csv.col("status")] == "diverged") {
        ++diverged;
        EXPECT_EQ(rr.exit_code, 3) << rr.err;
        EXPECT_EQ(s.at("status"), "diverged");
        EXPECT_EQ(s.at("divergence").at("time").get<double>(), cell(csv, i, "diverged_at")) << key;
        ++checked;
        continue;
      }
      EXPECT_EQ(rr.exit_code, 0) << rr.err;
      EXPECT_EQ(s.at("status"), "ok");
      const json& m = s.at("metrics");
      const double x = m.at("axes").at("x").at("rmse_steady").get<double>();
      const double y = m.at("axes").at("y").at("rmse_steady").get<double>();
      const double z = m.at("axes").at("z").at("rmse_steady").get<double>();
      EXPECT_EQ(std::sqrt(x * x + y * y + z * z), cell(csv, i, "steady_rmse_p")) << key;
      EXPECT_EQ(m.at("max_tilt_deg").get<double>(), cell(csv, i, "max_tilt_deg")) << key;
      EXPECT_EQ(m.at("max_ep_steady").get<double>(), cell(csv, i, "max_ep")) << key;
      for (const char* u : {"u1", "u2", "u3", "u4"}) {
        EXPECT_EQ(m.at("chattering").at(u).get<double>(),
                  cell(csv, i, std::string("chattering_") + u))
            << key;
        EXPECT_EQ(m.at("energy").at(u).get<double>(), cell(csv, i, std::string("energy_") + u))
            << key;
      }
      ++checked;
    }
  }
  EXPECT_EQ(checked, 10);
  EXPECT_GT(diverged, 0);
}

// --- Kill, Ctrl-C and resume -----------------------------------------------------------

}  // namespace
}  // namespace quadtwist::campaign_cli
