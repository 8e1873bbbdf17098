// `quadtwist reproduce`: the report's numbers come from the runs, never from fixed text.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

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
  r.cli = run_cli("reproduce --no-plots " + sets + " --out '" + r.dir.string() + "'");
  r.report = read_text(r.dir / "report.md");
  return r;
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
