// Law names `TYPE[:ADAPTATION][+freeze]` wherever a controller is named
// (docs/controller.md#law-names): `run --controller`, `compare --controllers` and a
// campaign's `controllers`. Folder names replace every character outside [A-Za-z0-9_-];
// a campaign's worst/ files keep the law and re-run to their flights.csv row; an
// adaptation on another type, or an unknown word, is bad input naming what is allowed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/output_files.hpp"
#include "test_util.hpp"

namespace quadtwist::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

TEST(LawNamesCli, RunSetsTypeAdaptationAndFreeze) {
  const TempDir dir("lawnames_run");
  const CommandResult r = run_cli(
      "run paper-deadband --set duration=1 --controller astsmc:dual_layer+freeze "
      "--no-timeseries --no-plots --out " +
      q(dir / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json c = read_json(dir / "out" / "summary.json").at("scenario").at("controller");
  EXPECT_EQ(c.at("type"), "astsmc");
  EXPECT_EQ(c.at("adaptation"), "dual_layer");
  EXPECT_EQ(c.at("anti_windup"), "freeze");
  // `stsmc+freeze` keeps the base's adaptation key as it is (unused by stsmc).
  const CommandResult s = run_cli(
      "run paper-deadband --set duration=1 --controller stsmc+freeze --no-timeseries "
      "--no-plots --out " +
      q(dir / "st"));
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const json sc = read_json(dir / "st" / "summary.json").at("scenario").at("controller");
  EXPECT_EQ(sc.at("type"), "stsmc");
  EXPECT_EQ(sc.at("adaptation"), "shtessel");
  EXPECT_EQ(sc.at("anti_windup"), "freeze");
}

TEST(LawNamesCli, BadNamesAreExitTwoNamingTheAllowedWords) {
  const TempDir dir("lawnames_bad");
  struct Case {
    std::string name, says;
  };
  int i = 0;
  for (const Case& c :
       {Case{"pid:shtessel", "only astsmc takes an adaptation"}, Case{"astsmc:dual", "dual_layer"},
        Case{"astsmc+frieze", "+freeze"}, Case{"lqr", "astsmc, stsmc, smc, pid"}}) {
    const fs::path out = dir / ("o_" + std::to_string(i++));
    const CommandResult r = run_cli("run paper-deadband --set duration=1 --controller " + c.name +
                                    " --no-plots --out " + q(out));
    EXPECT_EQ(r.exit_code, 2) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.name << ": " << r.err;
    EXPECT_FALSE(fs::exists(out / "summary.json")) << c.name;
  }
}

TEST(LawNamesCli, CampaignWorstFilesUseSafeFolderNamesAndReRun) {
  const TempDir dir("lawnames_campaign");
  {
    std::ofstream f(dir / "c.yaml");
    f << "campaign:\n  base: paper-deadband\n  flights: 2\n  seed: 3\n"
         "  controllers: [\"astsmc:dual_layer+freeze\", stsmc]\n"
         "  vary:\n    initial_state.position: {uniform: [-0.3, 0.3]}\n"
         "  success: {steady_rmse_p: 0.05}\n";
  }
  const CommandResult r =
      run_cli("campaign " + q(dir / "c.yaml") + " --set duration=2 --jobs 1 --quiet --no-plots " +
              "--out " + q(dir / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path worst = dir / "out" / "worst" / "astsmc_dual_layer_freeze";
  ASSERT_TRUE(fs::is_directory(worst)) << "worst/ folders: the law name made safe";
  EXPECT_FALSE(fs::exists(dir / "out" / "worst" / "astsmc:dual_layer+freeze"));
  // report.md links the files where they are.
  std::ifstream md(dir / "out" / "report.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("(worst/astsmc_dual_layer_freeze/flight-"), std::string::npos);
  // flights.csv keeps the name as written.
  std::ifstream csv(dir / "out" / "flights.csv");
  const std::string rows((std::istreambuf_iterator<char>(csv)), std::istreambuf_iterator<char>());
  EXPECT_NE(rows.find(",astsmc:dual_layer+freeze,"), std::string::npos);
  // A worst file holds the law and re-runs.
  const fs::path file = worst / "flight-0.yaml";
  ASSERT_TRUE(fs::exists(file));
  const CommandResult again =
      run_cli("run " + q(file) + " --no-timeseries --no-plots --out " + q(dir / "again"));
  ASSERT_EQ(again.exit_code, 0) << again.err;
  const json c = read_json(dir / "again" / "summary.json").at("scenario").at("controller");
  EXPECT_EQ(c.at("adaptation"), "dual_layer");
  EXPECT_EQ(c.at("anti_windup"), "freeze");
}

}  // namespace
}  // namespace quadtwist::test
