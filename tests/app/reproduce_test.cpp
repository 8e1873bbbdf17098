// `quadtwist reproduce`: the report's numbers come from the runs, never from fixed text.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "cli/output_files.hpp"
#include "test_util.hpp"

namespace quadtwist::test {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

struct Reproduction {
  CommandResult cli;
  std::string report;
  fs::path dir;
};

Reproduction reproduce(const std::string& name, const std::string& sets) {
  const fs::path d = fresh_dir(name);
  Reproduction r;
  r.dir = d / "rep";
  // A small robustness campaign (claim 6) keeps the suite fast; the default is 200 flights.
  // A small tuning budget too (section 8, tuned against tuned); the default is 20.
  // Section 9 (which law survives) only where a test asks for it: its default is 40 flights
  // at each of 35 sweep points × 9 contenders.
  std::string survival =
      sets.find("--survival-flights") == std::string::npos ? "--survival-flights 0 " : "";
  // Section 9.2 (on a Crazyflie) likewise: 40 flights at 29 points × 5 contenders by default.
  if (sets.find("--crazyflie-flights") == std::string::npos) survival += "--crazyflie-flights 0 ";
  r.cli = run_cli("reproduce --no-plots --no-html --flights 12 --tune-budget 4 " + survival + sets +
                  " --out '" + r.dir.string() + "'");
  r.report = read_text(r.dir / "report.md");
  return r;
}

TEST(Reproduce, SectionNinePointTwoFliesTheCrazyflieStudyFile) {
  // 2 flights per point and 2-s flights (steady window from 1 s): small, but every output.
  const Reproduction r = reproduce(
      "reproduce_crazyflie", "--crazyflie-flights 2 --set duration=2 --set metrics.steady_after=1");
  ASSERT_EQ(r.cli.exit_code, 0) << r.cli.err;
  const fs::path dir = r.dir / "crazyflie";
  for (const char* f : {"flights.csv", "envelope.csv", "summary.json", "report.md"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  EXPECT_NE(r.report.find("### 9.2 Which law survives on a Crazyflie"), std::string::npos);
  EXPECT_NE(r.report.find("campaigns/envelope-crazyflie.yaml"), std::string::npos);
  EXPECT_NE(r.report.find("| dual-layer |"), std::string::npos);
  EXPECT_NE(r.report.find("At the preset's own point:"), std::string::npos);
  EXPECT_NE(r.cli.out.find("section 9.2 on a Crazyflie (2 flights/point)"), std::string::npos)
      << r.cli.out;
  // The flights are the crazyflie preset's: a 27-g vehicle (drawn × U(0.9, 1.1)).
  const std::string flights = read_text(dir / "flights.csv");
  EXPECT_NE(flights.find("vehicle.mass"), std::string::npos);
  const json s = read_json(dir / "summary.json");
  EXPECT_FALSE(s.at("envelope").empty());
  // Skipped with 0, and said so.
  const Reproduction skip = reproduce("reproduce_crazyflie_skip", "--set duration=2");
  EXPECT_NE(skip.report.find("Skipped (`--crazyflie-flights 0`)."), std::string::npos);
  EXPECT_FALSE(fs::exists(skip.dir / "crazyflie"));
}

TEST(Reproduce, SectionNineFliesTheStudyFileAndStatesItsVerdictsFromItsOwnEnvelope) {
  // 2 flights per point and 2-s flights (steady window from 1 s): small, but every output.
  const Reproduction r = reproduce(
      "reproduce_survival", "--survival-flights 2 --set duration=2 --set metrics.steady_after=1");
  ASSERT_EQ(r.cli.exit_code, 0) << r.cli.err;
  const fs::path dir = r.dir / "survival";
  for (const char* f : {"flights.csv", "envelope.csv", "summary.json", "report.md"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  EXPECT_NE(r.report.find("## 9. Which law survives"), std::string::npos);
  EXPECT_NE(r.report.find("campaigns/envelope-laws.yaml"), std::string::npos);
  EXPECT_NE(r.report.find("Does any adaptive law beat every fixed-gain law"), std::string::npos);
  EXPECT_NE(r.report.find("Claim 6 relatively"), std::string::npos);
  EXPECT_NE(r.report.find("| dead band |"), std::string::npos);
  EXPECT_NE(r.report.find("**Tuned at the base point.**"), std::string::npos);
  EXPECT_NE(r.cli.out.find("section 9 which law survives (2 flights/point)"), std::string::npos)
      << r.cli.out;
  // The report's margins are the campaign's own (summary.json envelope): dual-layer's tracks
  // margin on the first axis, as text.
  const json env = read_json(dir / "summary.json").at("envelope");
  EXPECT_FALSE(env.empty());
  // Labels everywhere: flights.csv rows and worst/ folders.
  EXPECT_NE(read_text(dir / "flights.csv").find(",dead band,"), std::string::npos);
  EXPECT_TRUE(fs::is_directory(dir / "worst" / "dead_band"));
  EXPECT_TRUE(fs::exists(dir / "tuned" / "dual-layer_freeze" / "tuned.yaml"));
  // Common random numbers: the base point of every sweep flies the same flights, so each
  // contender's rows there are identical whichever sweep they belong to.
  const Csv csv = read_csv(dir / "flights.csv");
  const std::size_t sw = csv.col("sweep"), sv = csv.col("sweep_value"), ctl = csv.col("controller"),
                    fl = csv.col("flight"), rm = csv.col("steady_rmse_p");
  std::map<std::pair<std::string, std::string>, std::set<std::string>> at_base;
  for (const auto& row : csv.rows) {
    const bool base = (row[sw] == "actuators.time_constant" && row[sv] == "0.02") ||
                      (row[sw] == "wind.turbulence.w20" && row[sv] == "7.72") ||
                      (row[sw] == "vehicle.drag" && row[sv] == "0.4");
    if (base) at_base[{row[ctl], row[fl]}].insert(row[rm]);
  }
  EXPECT_EQ(at_base.size(), 18u) << "9 contenders × 2 flights";
  for (const auto& [k, v] : at_base) EXPECT_EQ(v.size(), 1u) << k.first << " flight " << k.second;

  // Section 10: each contender with a tracks margin searched over its own margin box.
  EXPECT_EQ(r.report.rfind("## Verdicts at a glance", 0), 0u) << r.report.substr(0, 200);
  const auto s10 = r.report.find("## 10. The worst world for each law");
  ASSERT_NE(s10, std::string::npos);
  EXPECT_NE(r.report.find("**Verdict.**", s10), std::string::npos);
  EXPECT_NE(r.cli.out.find("worst world (section 10):"), std::string::npos) << r.cli.out;
  // With 2 flights per point no margin clears the 90 % Wilson bound: nobody is searched here
  // (study/reproduce_worst_test.cpp builds the boxes from given margins).
  EXPECT_NE(r.report.find("Not searched (no margin): paper, dead band", s10), std::string::npos);
  if (!fs::exists(r.dir / "worst-world")) return;
  for (const auto& e : fs::directory_iterator(r.dir / "worst-world")) {
    const json fs_summary = read_json(e.path() / "summary.json");
    EXPECT_EQ(fs_summary.at("requirement"), "tracks");
    EXPECT_EQ(fs_summary.at("algorithm"), "auto");
    const json& c = fs_summary.at("controllers").begin().value();
    const std::string label = fs_summary.at("controllers").begin().key();
    EXPECT_NE(r.report.find("| " + label + " | `", s10), std::string::npos) << label;
    // The counterexample re-runs to the same robustness, bit for bit.
    const fs::path yaml = e.path() / c.at("worst").at("counterexample").get<std::string>();
    const CommandResult rr = run_cli("run '" + yaml.string() + "' --out '" +
                                     (r.dir / "rerun").string() + "' --no-plots --no-timeseries");
    ASSERT_LE(rr.exit_code, 3) << rr.err;
    EXPECT_EQ(read_json(r.dir / "rerun" / "summary.json")["requirements"]["tracks"]["robustness"],
              c.at("worst").at("robustness"))
        << label;
  }
}

TEST(Reproduce, ReportStatesAVerdictForEachClaimWithTheRunsNumbers) {
  const Reproduction r = reproduce("reproduce_full", "");
  ASSERT_EQ(r.cli.exit_code, 0) << r.cli.err;
  for (int c = 1; c <= 5; ++c) {
    EXPECT_NE(r.report.find(fmt::format("### Claim {}", c)), std::string::npos) << c;
  }
  EXPECT_GE(std::count(r.report.begin(), r.report.end(), 'V'), 5);
  // Numbers in the report are those of the summaries.
  const json paper = json::parse(read_text(r.dir / "runs/paper/astsmc/summary.json"));
  ASSERT_EQ(paper["status"], "diverged");
  const double t_div = paper["divergence"]["time"];
  EXPECT_NE(r.report.find(fmt::format("diverged** at {:.3f} s", t_div)), std::string::npos);
  const json fix = json::parse(read_text(r.dir / "runs/paper-deadband/astsmc/summary.json"));
  const double settle = fix["metrics"]["settling_time"];
  EXPECT_NE(r.report.find(fmt::format("{:.3f} s", settle)), std::string::npos);
  const json eq1 = json::parse(read_text(r.dir / "runs/paper-eq1/astsmc/summary.json"));
  EXPECT_EQ(eq1["status"], "ok");
  EXPECT_NE(r.report.find(fmt::format("{:.4g}", eq1["metrics"]["chattering"]["u1"].get<double>())),
            std::string::npos);
  // The divergence of the paper's law is explained with its gain drift.
  EXPECT_NE(r.report.find("Why the paper's law diverges"), std::string::npos);
  EXPECT_NE(r.report.find("Errata"), std::string::npos);
  EXPECT_TRUE(fs::exists(r.dir / "comparison.md"));
  // Section 7: every controller on paper-wind and paper-realistic, with the runs' numbers.
  EXPECT_NE(r.report.find("## 7. The realistic world"), std::string::npos);
  // Section 8: every controller tuned with the same budget, verdicts on the validation flights.
  EXPECT_NE(r.report.find("## 8. Tuned against tuned"), std::string::npos);
  for (const char* c : {"astsmc", "stsmc", "smc", "pid"}) {
    const json ts = json::parse(read_text(r.dir / "tuned" / c / "summary.json"));
    EXPECT_EQ(ts["evaluations"].get<int>(), 4) << c;
    const double obj = ts["validation"]["tuned"]["objective"];
    EXPECT_NE(r.report.find(fmt::format("| {} | tuned | {:.4g} |", c, obj)), std::string::npos)
        << c;
  }
  for (const char* claim : {"- Claim 2, faster", "- Claim 3", "- Claim 4", "- Claim 6"}) {
    EXPECT_NE(r.report.find(claim), std::string::npos) << claim;
  }
  EXPECT_TRUE(fs::exists(r.dir / "tuned" / "validation" / "flights.csv"));
  for (const char* preset : {"paper-wind", "paper-realistic"}) {
    for (const char* c : {"astsmc-paper", "astsmc-deadband", "stsmc", "smc", "pid"}) {
      const fs::path f = r.dir / "runs" / preset / c / "summary.json";
      ASSERT_TRUE(fs::exists(f)) << f;
      const json s = json::parse(read_text(f));
      const double tilt = s["metrics"]["max_tilt_deg"];
      EXPECT_NE(r.report.find(fmt::format("| {:.1f} |", tilt)), std::string::npos) << f;
      if (s["status"] == "diverged") {
        EXPECT_NE(r.report.find(
                      fmt::format("diverged at {:.3f} s", s["divergence"]["time"].get<double>())),
                  std::string::npos)
            << f;
      }
    }
  }
  const json rd =
      json::parse(read_text(r.dir / "runs/paper-realistic/astsmc-deadband/summary.json"));
  EXPECT_EQ(rd["scenario"]["actuators"]["model"], "rotors");
  EXPECT_EQ(rd["scenario"]["sensors"]["model"], "noisy");
  EXPECT_FALSE(rd["metrics"]["saturation_share"].is_null());
  // The ablation tables exist, one run per cell.
  EXPECT_NE(r.report.find("**Removed from paper-realistic:**"), std::string::npos);
  EXPECT_TRUE(fs::exists(r.dir / "runs/realistic-without/lag/astsmc-deadband/summary.json"));
  EXPECT_TRUE(fs::exists(r.dir / "runs/ideal-plus/sensors/stsmc/summary.json"));
  // Claim 6: a campaign of every controller, its numbers from its flights.csv.
  EXPECT_NE(r.report.find("### Claim 6"), std::string::npos);
  const std::string flights = read_text(r.dir / "campaign/others/flights.csv");
  EXPECT_EQ(std::count(flights.begin(), flights.end(), '\n'), 1 + 12 * 4);
  const json cs = json::parse(read_text(r.dir / "campaign/others/summary.json"));
  const auto& st = cs["controllers"]["stsmc"];
  EXPECT_NE(r.report.find(fmt::format("| stsmc | {}/12 ", st["successes"].get<int>())),
            std::string::npos);
  EXPECT_TRUE(fs::exists(r.dir / "campaign/paper-law/flights.csv"));
}

// The time series are written thinned (every 100th row by default, or as --timeseries-every
// says); the metrics are those of the full-rate run; --full keeps all. Without --full only the
// PNG figures are written (no SVG, no data files), and they are those of the full-rate run.
TEST(Reproduce, TimeSeriesAreThinnedButMetricsAreNot) {
  const Reproduction a = reproduce("reproduce_thin", "--set duration=2 --timeseries-every 20");
  const Reproduction b = reproduce("reproduce_full_rate", "--set duration=2 --full");
  const Reproduction c = reproduce("reproduce_default_thin", "--set duration=2");
  ASSERT_EQ(c.cli.exit_code, 0) << c.cli.err;
  ASSERT_EQ(a.cli.exit_code, 0) << a.cli.err;
  ASSERT_EQ(b.cli.exit_code, 0) << b.cli.err;
  auto rows = [](const fs::path& p) {
    const std::string t = read_text(p);
    return std::count(t.begin(), t.end(), '\n') - 1;
  };
  const fs::path run = "runs/paper-deadband/astsmc";
  EXPECT_EQ(rows(b.dir / run / "timeseries.csv"), 2000);
  EXPECT_EQ(rows(a.dir / run / "timeseries.csv"), 100);
  EXPECT_EQ(rows(a.dir / "runs/paper-realistic/pid/timeseries.csv"), 100);
  EXPECT_EQ(rows(c.dir / run / "timeseries.csv"), 20);
  // Every 20th row of the full series, byte for byte.
  const std::string full = read_text(b.dir / run / "timeseries.csv");
  const std::string thin = read_text(a.dir / run / "timeseries.csv");
  std::istringstream fs_(full), ts_(thin);
  std::string fl, tl;
  std::getline(fs_, fl);
  std::getline(ts_, tl);
  EXPECT_EQ(fl, tl);
  for (int i = 0; std::getline(fs_, fl); ++i) {
    if (i % 20 == 0) {
      ASSERT_TRUE(std::getline(ts_, tl));
      ASSERT_EQ(fl, tl) << i;
    }
  }
  const json sa = json::parse(read_text(a.dir / run / "summary.json"));
  const json sb = json::parse(read_text(b.dir / run / "summary.json"));
  EXPECT_EQ(sa["metrics"], sb["metrics"]);
  EXPECT_NE(a.report.find("holds every 20th sample"), std::string::npos);
  EXPECT_NE(a.report.find("never written"), std::string::npos);
  // The figures saw every sample: the thinned run's PNGs are the full-rate run's, byte for
  // byte; only --full keeps the SVGs and the data files.
  for (const char* f : {"position.png", "errors.png", "inputs.png"}) {
    const fs::path fa = a.dir / run / "figures" / f, fb = b.dir / run / "figures" / f;
    if (!fs::exists(fb)) continue;  // no gnuplot: no figures at all
    ASSERT_TRUE(fs::exists(fa)) << f;
    EXPECT_EQ(read_text(fa), read_text(fb)) << f;
  }
  if (fs::exists(b.dir / run / "figures" / "position.png")) {
    EXPECT_TRUE(fs::exists(b.dir / run / "figures" / "position.svg"));
    EXPECT_FALSE(fs::exists(a.dir / run / "figures" / "position.svg"));
    EXPECT_FALSE(fs::exists(a.dir / run / "figures" / "plot_data.csv"));
  }
  EXPECT_NE(b.report.find("Everything is kept"), std::string::npos);
}

TEST(Reproduce, ChangingAScenarioValueChangesTheReport) {
  const Reproduction a = reproduce("reproduce_a", "--set duration=6");
  const Reproduction b = reproduce("reproduce_b", "--set duration=6 --set controller.omega1=3");
  ASSERT_EQ(a.cli.exit_code, 0) << a.cli.err;
  ASSERT_EQ(b.cli.exit_code, 0) << b.cli.err;
  ASSERT_NE(a.report, b.report);
  // λ1 grows at ω1·√(γ1/2): 5/s by default, 3/s with the override, and the report says so.
  EXPECT_NE(a.report.find("ω1√(γ1/2) = 5 per second"), std::string::npos);
  EXPECT_NE(b.report.find("ω1√(γ1/2) = 3 per second"), std::string::npos);
  // The duration reaches the setup table and the window table.
  EXPECT_NE(a.report.find("| duration | not given | 6 s"), std::string::npos);
  EXPECT_EQ(a.report.find("| 6–7 |"), std::string::npos);
  const json sa = json::parse(read_text(a.dir / "runs/paper-deadband/astsmc/summary.json"));
  EXPECT_DOUBLE_EQ(sa["scenario"]["duration"].get<double>(), 6.0);
}

// The windowed analysis sees every sample: thinning the CSV does not change the report's
// gain and chattering tables.
TEST(Reproduce, WindowTablesDoNotDependOnDecimation) {
  const Reproduction a = reproduce("reproduce_dec1", "--set duration=6");
  const Reproduction b =
      reproduce("reproduce_dec50", "--set duration=6 --set output.decimation=50");
  ASSERT_EQ(a.cli.exit_code, 0) << a.cli.err;
  ASSERT_EQ(b.cli.exit_code, 0) << b.cli.err;
  auto section = [](const std::string& r, const std::string& from, const std::string& to) {
    const auto i = r.find(from), j = r.find(to, i);
    return i == std::string::npos ? std::string() : r.substr(i, j - i);
  };
  const std::string wa = section(a.report, "Window by window", "**The fix**");
  ASSERT_FALSE(wa.empty());
  EXPECT_EQ(wa, section(b.report, "Window by window", "**The fix**"));
  EXPECT_EQ(section(a.report, "### Claim 5", "## 4."), section(b.report, "### Claim 5", "## 4."));
}

TEST(Reproduce, BadOverrideIsBadInput) {
  const Reproduction r = reproduce("reproduce_bad", "--set controller.alpha1=2");
  EXPECT_EQ(r.cli.exit_code, 2);
  EXPECT_NE(r.cli.err.find("controller.alpha1"), std::string::npos) << r.cli.err;
  EXPECT_TRUE(r.report.empty());
}

}  // namespace
}  // namespace quadtwist::test
