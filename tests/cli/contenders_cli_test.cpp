// Labelled contenders `{name: LABEL, set: {controller.KEY: VALUE}}` and the base's `set:` map
// in campaign and tuning files (docs/campaigns.md#contenders, #base-overrides,
// docs/tuning.md#contenders): tables and flights.csv use the label, folders its safe form;
// every worst/ file re-runs with `quadtwist run FILE` to its flights.csv row; the resume
// manifest holds the sets; bad input names the key.
#include <fmt/format.h>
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

const char* kCampaign =
    "campaign:\n"
    "  base: paper-deadband\n"
    "  set: {vehicle.drag: 0.1, actuators.model: rotors, faults: [{type: rotor, rotor: 2, "
    "effectiveness: 1.0, "
    "t_start: 0.5}]}\n"
    "  flights: 2\n"
    "  seed: 5\n"
    "  controllers:\n"
    "    - {name: dead band, set: {controller.type: astsmc, controller.adaptation: shtessel, "
    "controller.mu: 0.07}}\n"
    "    - {name: stsmc, set: {controller.lambda1: [4, 4, 4, 10, 10, 10]}}\n"
    "    - pid\n"
    "  vary:\n    initial_state.position: {uniform: [-0.3, 0.3]}\n"
    "  success: {tracks: {steady_rmse_p: 0.05}, flies: {steady_rmse_p: 0.5}}\n"
    "  sweep:\n    - {key: \"faults[0].effectiveness\", values: [1, 0.8]}\n";

TEST(ContendersCli, LabelsNameRowsFoldersAndWorstFilesReRunToTheirRow) {
  const TempDir dir("contenders_campaign");
  write_text(dir / "c.yaml", kCampaign);
  const CommandResult r =
      run_cli("campaign " + q(dir / "c.yaml") + " --set duration=1 --jobs 2 --quiet --no-plots " +
              "--no-html --out " + q(dir / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Csv csv = read_csv(dir / "out" / "flights.csv");
  const std::size_t ctl = csv.col("controller"), rmse = csv.col("max_tilt_deg"),
                    flight = csv.col("flight"), sv = csv.col("sweep_value");
  ASSERT_LT(ctl, csv.header.size());
  ASSERT_LT(rmse, csv.header.size());
  int labelled = 0;
  for (const auto& row : csv.rows) labelled += row[ctl] == "dead band" ? 1 : 0;
  EXPECT_EQ(labelled, 4) << "2 flights × 2 sweep values, under the label";
  // worst/: the label made safe; each file re-runs to its row.
  const fs::path worst = dir / "out" / "worst" / "dead_band";
  ASSERT_TRUE(fs::is_directory(worst));
  int checked = 0;
  for (const auto& e : fs::directory_iterator(worst)) {
    const std::string name = e.path().filename().string();  // flight-I-sweepS-K.yaml
    const int i = std::stoi(name.substr(7));
    const int k = std::stoi(name.substr(name.rfind('-') + 1));
    const fs::path again = dir / fmt::format("again_{}", checked);
    const CommandResult rr =
        run_cli("run " + q(e.path()) + " --no-timeseries --no-plots --out " + q(again));
    ASSERT_EQ(rr.exit_code, 0) << rr.err;
    const json s = read_json(again / "summary.json");
    const json c = s.at("scenario").at("controller");
    EXPECT_EQ(c.at("adaptation"), "shtessel");
    EXPECT_DOUBLE_EQ(c.at("mu")[0].get<double>(), 0.07) << "the contender's set";
    EXPECT_DOUBLE_EQ(s.at("scenario").at("vehicle").at("drag").get<double>(), 0.1)
        << "the base's set";
    const std::string want_value = k == 0 ? "1" : "0.8";
    bool found = false;
    for (const auto& row : csv.rows) {
      if (row[ctl] != "dead band" || std::stoi(row[flight]) != i || row[sv] != want_value) continue;
      found = true;
      double v = 0.0;
      ASSERT_TRUE(parse_double(row[rmse], v));
      EXPECT_DOUBLE_EQ(s.at("metrics").at("max_tilt_deg").get<double>(), v) << name;
    }
    EXPECT_TRUE(found) << name;
    ++checked;
  }
  EXPECT_GT(checked, 0);
  // The stsmc label sets one key over the law name's own overrides.
  const fs::path st = dir / "out" / "worst" / "stsmc";
  ASSERT_TRUE(fs::is_directory(st));
  const CommandResult rs = run_cli("run " + q(*fs::directory_iterator(st)) +
                                   " --no-timeseries --no-plots --out " + q(dir / "st"));
  ASSERT_EQ(rs.exit_code, 0) << rs.err;
  const json sc = read_json(dir / "st" / "summary.json").at("scenario").at("controller");
  EXPECT_EQ(sc.at("type"), "stsmc");
  EXPECT_DOUBLE_EQ(sc.at("lambda1")[0].get<double>(), 4.0);
  // report.md names the label; summary.json keys by it.
  EXPECT_TRUE(contains(read_text(dir / "out" / "report.md"), "dead band"));
  const json sum = read_json(dir / "out" / "summary.json");
  EXPECT_TRUE(sum.dump().find("\"dead band\"") != std::string::npos);
}

TEST(ContendersCli, ResumeWithAChangedContenderSetIsRefused) {
  const TempDir dir("contenders_resume");
  write_text(dir / "c.yaml", kCampaign);
  const std::string out =
      " --set duration=1 --jobs 1 --quiet --no-plots --no-html --out " + q(dir / "out");
  ASSERT_EQ(run_cli("campaign " + q(dir / "c.yaml") + out).exit_code, 0);
  std::string changed = kCampaign;
  changed.replace(changed.find("0.07"), 4, "0.08");
  write_text(dir / "c.yaml", changed);
  const CommandResult r = run_cli("campaign " + q(dir / "c.yaml") + out + " --resume");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "contender_sets")) << r.err;
}

TEST(ContendersCli, BadContendersAreExitTwoNamingTheKey) {
  const TempDir dir("contenders_bad");
  struct Case {
    std::string controllers, key, says;
  };
  const Case cases[] = {
      {"[{name: a, set: {vehicle.mass: 2}}]", "campaign.controllers[0].set.vehicle.mass",
       "only controller keys"},
      {"[{name: '', set: {controller.mu: 0}}]", "campaign.controllers[0].name", "empty"},
      {"[{name: a b}, {name: a_b}]", "campaign.controllers[1]", "same file name"},
      {"[{name: x}, {name: x}]", "campaign.controllers[1]", "listed twice"},
      {"[{name: x, set: {controller.mu: -1}}]", "campaign.controllers[0].set.controller.mu",
       "non-negative"},
      {"[{name: x, set: {controller.nope: 1}}]", "campaign.controllers[0].set.controller.nope",
       "unknown key"},
      {"[{label: x}]", "campaign.controllers[0].label", "unknown key"},
  };
  int i = 0;
  for (const Case& c : cases) {
    const fs::path f = dir / fmt::format("c{}.yaml", i);
    write_text(f, "campaign:\n  base: paper-deadband\n  flights: 1\n  controllers: " +
                      c.controllers + "\n");
    const fs::path out = dir / fmt::format("o{}", i++);
    const CommandResult r = run_cli("campaign " + q(f) + " --quiet --no-plots --out " + q(out));
    EXPECT_EQ(r.exit_code, 2) << c.controllers << ": " << r.err;
    EXPECT_TRUE(contains(r.err, c.key)) << c.controllers << ": " << r.err;
    EXPECT_TRUE(contains(r.err, c.says)) << c.controllers << ": " << r.err;
    EXPECT_EQ(count_char(r.err, '\n'), 1u) << r.err;
    EXPECT_FALSE(fs::exists(out / "flights.csv"));
  }
  // The base's set map: a bad value names campaign.set.KEY.
  write_text(dir / "s.yaml",
             "campaign:\n  base: paper-deadband\n  set: {vehicle.mass: -1}\n  flights: 1\n");
  const CommandResult s =
      run_cli("campaign " + q(dir / "s.yaml") + " --quiet --out " + q(dir / "os"));
  EXPECT_EQ(s.exit_code, 2) << s.err;
  EXPECT_TRUE(contains(s.err, "campaign.set.vehicle.mass")) << s.err;
}

TEST(ContendersCli, TuneLabelsTuneTheirLawsBuiltInParametersIntoSafeFolders) {
  const TempDir dir("contenders_tune");
  write_text(dir / "t.yaml",
             "tune:\n  base: paper-deadband\n  set: {vehicle.drag: 0.1}\n"
             "  controllers:\n"
             "    - {name: dual-layer+freeze, set: {controller.type: astsmc, "
             "controller.adaptation: dual_layer, controller.anti_windup: freeze}}\n"
             "    - {name: the barrier, set: {controller.type: astsmc, controller.adaptation: "
             "barrier}}\n"
             "  objective: {metric: itae_p}\n"
             "  optimizer: {algorithm: bobyqa, max_evaluations: 2, seed: 1}\n");
  const CommandResult r =
      run_cli("tune " + q(dir / "t.yaml") +
              " --set duration=1 --jobs 2 --quiet --no-plots --no-html --out " + q(dir / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Csv dl = read_csv(dir / "out" / "dual-layer_freeze" / "history.csv");
  EXPECT_LT(dl.col("controller.dual_layer.alpha"), dl.header.size());
  EXPECT_LT(dl.col("controller.dual_layer.tau"), dl.header.size());
  const Csv br = read_csv(dir / "out" / "the_barrier" / "history.csv");
  EXPECT_LT(br.col("controller.barrier.width[0:3]"), br.header.size());
  // tuned.yaml re-runs as the labelled law over the moved base.
  const CommandResult t = run_cli("run " + q(dir / "out" / "dual-layer_freeze" / "tuned.yaml") +
                                  " --no-timeseries --no-plots --out " + q(dir / "run"));
  ASSERT_EQ(t.exit_code, 0) << t.err;
  const json s = read_json(dir / "run" / "summary.json").at("scenario");
  EXPECT_EQ(s.at("controller").at("adaptation"), "dual_layer");
  EXPECT_EQ(s.at("controller").at("anti_windup"), "freeze");
  EXPECT_DOUBLE_EQ(s.at("vehicle").at("drag").get<double>(), 0.1);
  // --controllers picks a label of the file.
  const CommandResult one = run_cli("tune " + q(dir / "t.yaml") +
                                    " --controllers 'the barrier' --budget 1 --set duration=1 "
                                    "--quiet --no-plots --no-html --out " +
                                    q(dir / "one"));
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_TRUE(fs::exists(dir / "one" / "the_barrier" / "tuned.yaml"));
}

}  // namespace
}  // namespace quadtwist::test
