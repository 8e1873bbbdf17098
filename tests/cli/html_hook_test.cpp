// report.html written at the end of every output-producing command (docs/report-html.md):
// by default, not with --no-html, also after a divergence, never on bad input; a missing
// plotting library or a failed write is one warning line and leaves the exit code alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <string>

#include "cli/output_files.hpp"
#include "test_util.hpp"

namespace quadtwist::test {
namespace {

namespace fs = std::filesystem;

std::size_t count_of(const std::string& hay, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t p = hay.find(needle); p != std::string::npos; p = hay.find(needle, p + 1)) ++n;
  return n;
}

/// A folder holding a small stand-in for the plotting library, so the tests copy a few bytes
/// instead of the real 4.6 MB file.
class StandInAssets {
 public:
  StandInAssets() : dir_("html_hook_assets") {
    write_text(dir_ / "plotly.min.js", "/* stand-in */");
  }
  [[nodiscard]] std::string env() const { return "QUADTWIST_ASSETS=" + q(dir_.path()); }

 private:
  TempDir dir_;
};

TEST(HtmlHook, RunWritesReportHtmlByDefaultAndNoneWithNoHtml) {
  const StandInAssets assets;
  const TempDir dir("html_hook_run");
  const CommandResult r = run_cli(
      "run paper-deadband --set duration=0.5 --no-plots --out " + q(dir / "a"), "", assets.env());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(list_dir(dir / "a"), (std::set<std::string>{"assets", "report.html", "scenario.yaml",
                                                        "summary.json", "timeseries.csv"}));
  EXPECT_EQ(read_text(dir / "a" / "assets" / "plotly.min.js"), "/* stand-in */");
  const std::string html = read_text(dir / "a" / "report.html");
  EXPECT_NE(html.find("<script src=\"assets/plotly.min.js\"></script>"), std::string::npos);
  EXPECT_NE(r.out.find("report.html     " + (dir / "a" / "report.html").string()),
            std::string::npos)
      << r.out;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;

  const CommandResult n =
      run_cli("run paper-deadband --set duration=0.5 --no-plots --no-html --out " + q(dir / "b"),
              "", assets.env());
  ASSERT_EQ(n.exit_code, 0) << n.err;
  EXPECT_EQ(list_dir(dir / "b"),
            (std::set<std::string>{"scenario.yaml", "summary.json", "timeseries.csv"}));
  EXPECT_EQ(n.out.find("report.html"), std::string::npos) << n.out;
}

TEST(HtmlHook, DivergedRunStillGetsItsPage) {
  const StandInAssets assets;
  const TempDir dir("html_hook_div");
  // The paper's law without the dead band diverges (docs/controller.md); exit 3, outputs kept.
  const CommandResult r = run_cli("run paper --no-plots --out " + q(dir / "d"), "", assets.env());
  ASSERT_EQ(r.exit_code, 3) << r.err;
  EXPECT_TRUE(fs::is_regular_file(dir / "d" / "report.html"));
  EXPECT_TRUE(fs::is_regular_file(dir / "d" / "summary.json"));
}

TEST(HtmlHook, BadInputWritesNothing) {
  const StandInAssets assets;
  const TempDir dir("html_hook_bad");
  const CommandResult r =
      run_cli("run paper-deadband --set vehicle.mass=0 --out " + q(dir / "bad"), "", assets.env());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(count_of(r.err, "\n"), 1u) << r.err;
  EXPECT_TRUE(list_dir(dir / "bad").empty());
}

TEST(HtmlHook, MissingLibraryIsOneWarningAndTheExitCodeStays) {
  const TempDir empty("html_hook_nolib");
  const TempDir dir("html_hook_cmp");
  const CommandResult r = run_cli(
      "compare paper-deadband --controllers smc,pid --no-plots "
      "--no-timeseries --set duration=0.5 -j 1 --out " +
          q(dir / "c"),
      "", "QUADTWIST_ASSETS=" + q(empty.path()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::is_regular_file(dir / "c" / "report.html"));
  EXPECT_TRUE(fs::is_regular_file(dir / "c" / "comparison.md"));
  EXPECT_EQ(count_of(r.err, "warning"), 1u) << r.err;
  EXPECT_NE(r.err.find("warning: report.html"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("report.html"), std::string::npos) << r.out;
}

TEST(HtmlHook, AFailedPageIsAWarningNotALostResult) {
  const StandInAssets assets;
  const TempDir dir("html_hook_fail");
  // A non-empty directory where the page should go: the page cannot be renamed into place.
  fs::create_directories(dir / "f" / "report.html" / "x");
  const CommandResult r = run_cli(
      "run paper-deadband --set duration=0.5 --no-plots --out " + q(dir / "f"), "", assets.env());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::is_regular_file(dir / "f" / "summary.json"));
  EXPECT_TRUE(fs::is_regular_file(dir / "f" / "timeseries.csv"));
  EXPECT_EQ(count_of(r.err, "warning: no report.html in"), 1u) << r.err;
  const auto names = list_dir(dir / "f");
  EXPECT_TRUE(std::none_of(names.begin(), names.end(), [](const std::string& n) {
    return n.find(".tmp") != std::string::npos;
  })) << "a temporary page was left behind";
}

TEST(HtmlHook, CampaignAndTuneWriteTheirPage) {
  const StandInAssets assets;
  const TempDir dir("html_hook_campaign");
  const std::string data = std::string(QUADTWIST_SOURCE_DIR) + "/tests/html/data/";
  const CommandResult c = run_cli("campaign " + q(data + "tiny-campaign.yaml") +
                                      " --set duration=0.5 -q --no-plots -j 1 "
                                      "--out " +
                                      q(dir / "camp"),
                                  "", assets.env());
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_TRUE(fs::is_regular_file(dir / "camp" / "report.html"));
  EXPECT_TRUE(fs::is_regular_file(dir / "camp" / "flights.csv"));
  const CommandResult t =
      run_cli("tune " + q(data + "tiny-tune.yaml") +
                  " --set duration=0.5 --budget 2 -q --no-plots -j 1 --out " + q(dir / "tune"),
              "", assets.env());
  ASSERT_EQ(t.exit_code, 0) << t.err;
  EXPECT_TRUE(fs::is_regular_file(dir / "tune" / "report.html"));
  EXPECT_NE(t.out.find("report.html"), std::string::npos) << t.out;
}

}  // namespace
}  // namespace quadtwist::test
