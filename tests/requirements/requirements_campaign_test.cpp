// Requirements in campaigns (docs/requirements.md#outputs): flights.csv's rho_NAME columns are
// each flight's robustness, `success` may name requirements (alone or with metric bounds), a
// diverged flight holds nothing and its ρ is -inf, the statistics skip non-finite values and
// count them, flights with requirements give the same files with or without lanes, and a
// criterion naming an unknown requirement is exit 2 naming the key.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "cli/campaign_cli_util.hpp"
#include "quadtwist/campaign/campaign.hpp"
#include "quadtwist/campaign/flight.hpp"
#include "quadtwist/io/scenario_io.hpp"
#include "quadtwist/sim/simulator.hpp"

namespace quadtwist {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// 8 of the 16-s flights: the paper's own law diverges near 15.4 s (docs/cascade-finding.md).
constexpr const char* kCampaign = R"yaml(campaign:
  base: paper-deadband
  set: {duration: 16}
  requirements:
    near: "always[5, 16] (e_p <= 0.016)"
    calm: "always (tilt_deg <= 60)"
  flights: 4
  seed: 2
  controllers: [astsmc, {name: paper, set: {controller.adaptation: paper, controller.mu: 0}}]
  vary:
    controller.model.mass: {uniform: [0.5, 1.5]}
  success:
    tracks: {requirement: near, max_tilt_deg: 60}
    calm: {requirement: [calm]}
)yaml";

std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  for (const std::string& line : test::lines_of(text)) {
    std::vector<std::string> cells;
    std::string cell;
    for (char ch : line) {
      if (ch == ',') {
        cells.push_back(cell);
        cell.clear();
      } else {
        cell += ch;
      }
    }
    cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

TEST(RequirementsCampaign, FlightsCsvHoldsEachFlightsRobustnessAndSuccessUsesIt) {
  const fs::path dir = test::fresh_dir("req_campaign");
  test::write_text(dir / "c.yaml", kCampaign);
  const auto a = test::run_cli("campaign " + (dir / "c.yaml").string() + " --out " +
                               (dir / "a").string() + " -q --no-plots --no-html");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const auto rows = csv_rows(test::read_text(dir / "a" / "flights.csv"));
  ASSERT_EQ(rows.size(), 9u);
  const auto& h = rows[0];
  ASSERT_GE(h.size(), 2u);
  EXPECT_EQ(h[h.size() - 2], "rho_near");
  EXPECT_EQ(h.back(), "rho_calm");
  const auto col = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(h.begin(), h.end(), name) - h.begin());
  };
  const campaign::Campaign c = campaign::load_campaign((dir / "c.yaml").string(), {});
  ASSERT_EQ(c.requirements, (std::vector<std::string>{"near", "calm"}));
  int diverged = 0;
  std::map<std::string, int> paper_diverged, paper_calm;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto& r = rows[i];
    const std::int64_t flight = std::stoll(r[col("flight")]);
    const std::string ctl = r[col("controller")];
    const Scenario sc = campaign::flight_scenario(c, campaign::draw_flight(c, flight), ctl);
    const RunResult run = simulate(sc);
    ASSERT_EQ(run.requirements.size(), 2u);
    const bool ok = run.status == RunStatus::kOk;
    for (std::size_t q = 0; q < 2; ++q) {
      const std::string cell = r[col("rho_" + run.requirements[q].name)];
      if (ok) {
        EXPECT_EQ(std::stod(cell), run.requirements[q].robustness) << i;
      } else {
        EXPECT_EQ(cell, "-inf") << i;  // a diverged flight holds nothing
      }
    }
    diverged += ok ? 0 : 1;
    const bool near = ok && run.requirements[0].robustness >= 0.0;
    const bool calm = ok && run.requirements[1].robustness >= 0.0;
    paper_diverged[ctl] += ok ? 0 : 1;
    paper_calm[ctl] += calm ? 1 : 0;
    EXPECT_EQ(r[col("success_tracks")], near && run.metrics.max_tilt_deg <= 60 ? "1" : "0") << i;
    EXPECT_EQ(r[col("success_calm")], calm ? "1" : "0") << i;
  }
  EXPECT_GE(paper_diverged["paper"], 1) << "the paper's law diverges near 15.4 s";
  EXPECT_EQ(paper_diverged["astsmc"], 0);
  // Statistics: the diverged flights fail every requirement and are counted as non-finite.
  const json s = json::parse(test::read_text(dir / "a" / "summary.json"));
  const json& p = s["controllers"]["paper"]["requirements"]["calm"];
  EXPECT_EQ(p["holds"], paper_calm["paper"]);
  EXPECT_EQ(p["non_finite"], paper_diverged["paper"]);
  EXPECT_EQ(p["finite"], 4 - paper_diverged["paper"]);
  const json& d = s["controllers"]["astsmc"]["requirements"]["near"];
  EXPECT_EQ(d["flights"], 4);
  EXPECT_EQ(d["finite"], 4);
  EXPECT_NE(test::read_text(dir / "a" / "report.md").find("## Requirements"), std::string::npos);
  // Without lanes: the same files.
  const auto b = test::run_cli("campaign " + (dir / "c.yaml").string() + " --out " +
                               (dir / "b").string() + " -q --no-plots --no-html --no-lanes");
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(test::read_text(dir / "b" / "flights.csv"), test::read_text(dir / "a" / "flights.csv"));
  EXPECT_EQ(test::read_text(dir / "b" / "summary.json"),
            test::read_text(dir / "a" / "summary.json"));
}

TEST(RequirementsCampaign, ComparisonCsvEndsWithEachRunsRobustness) {
  const fs::path dir = test::fresh_dir("req_compare");
  const auto r = test::run_cli("compare " + std::string(QUADTWIST_SOURCE_DIR) +
                               "/scenarios/requirements-helix.yaml --controllers astsmc,pid "
                               "--set duration=6 --no-plots --no-html --no-timeseries --out " +
                               (dir / "o").string());
  ASSERT_LE(r.exit_code, 3) << r.err;
  const auto rows = csv_rows(test::read_text(dir / "o" / "comparison.csv"));
  ASSERT_EQ(rows.size(), 3u);
  const std::vector<std::string> tail(rows[0].end() - 4, rows[0].end());
  EXPECT_EQ(tail,
            (std::vector<std::string>{"rho_tracks", "rho_settles", "rho_level", "rho_gentle"}));
  const auto ctl = static_cast<std::size_t>(
      std::find(rows[0].begin(), rows[0].end(), "controller") - rows[0].begin());
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const std::string c = rows[i][ctl];
    const json s = json::parse(test::read_text(dir / "o" / c / "summary.json"));
    for (std::size_t q = 0; q < 4; ++q) {
      const json& rho = s["requirements"][tail[q].substr(4)]["robustness"];
      const std::string cell = rows[i][rows[0].size() - 4 + q];
      if (rho.is_number()) {
        EXPECT_EQ(std::stod(cell), rho.get<double>()) << c << " " << tail[q];
      } else {
        EXPECT_EQ(cell, rho.get<std::string>()) << c << " " << tail[q];
      }
    }
  }
}

TEST(RequirementsCampaign, ACriterionNamingAnUnknownRequirementIsBadInput) {
  std::string text = kCampaign;
  text.replace(text.find("requirement: near"), 17, "requirement: nera");
  try {
    (void)campaign::parse_campaign(text, "c.yaml", {}, false);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "campaign.success.tracks.requirement");
    EXPECT_NE(e.reason().find("did you mean 'near'"), std::string::npos) << e.what();
  }
  std::string flat = kCampaign;
  flat.replace(flat.find("  success:"), std::string::npos, "  success: {requirement: [near, x]}\n");
  try {
    (void)campaign::parse_campaign(flat, "c.yaml", {}, false);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "campaign.success.requirement[1]");
  }
  std::string bad_formula = kCampaign;
  bad_formula.replace(bad_formula.find("e_p <="), 6, "e_q <=");
  try {
    (void)campaign::parse_campaign(bad_formula, "c.yaml", {}, false);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "campaign.requirements.near");
    EXPECT_NE(e.reason().find("^"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace quadtwist

namespace quadtwist {
namespace {

constexpr const char* kTuning = R"yaml(tune:
  base: paper-deadband
  set: {duration: 8}
  requirements:
    near: "always[5, 8] (e_p <= 0.016)"
  parameters:
    controller.model.mass: [0.5, 1.5]
  objective: {maximize: rho_near}
  evaluate_on: nominal
  validate_on: {flights: 2}
  optimizer: {algorithm: bobyqa, max_evaluations: 8}
)yaml";

TEST(RequirementsTuning, MaximizingARobustnessMinimizesItsNegative) {
  const fs::path dir = test::fresh_dir("req_tune");
  test::write_text(dir / "t.yaml", kTuning);
  const auto r = test::run_cli("tune " + (dir / "t.yaml").string() + " --out " +
                               (dir / "o").string() + " -q --no-plots --no-html --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Every evaluation's objective is −ρ of its flight.
  const auto rows = csv_rows(test::read_text(dir / "o" / "history.csv"));
  ASSERT_GE(rows.size(), 3u);
  const auto& h = rows[0];
  const auto col = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(h.begin(), h.end(), name) - h.begin());
  };
  ASSERT_LT(col("controller.model.mass"), h.size());
  ASSERT_LT(col("objective"), h.size());
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const double mass = std::stod(rows[i][col("controller.model.mass")]);
    const double f = std::stod(rows[i][col("objective")]);
    best = std::min(best, f);
    if (i > 3) continue;  // three re-runs are enough
    LoadedScenario ls = load_scenario(
        "paper-deadband", {"duration=8", fmt::format("controller.model.mass={}", mass)});
    ls.scenario.requirements = {{"near", "always[5, 8] (e_p <= 0.016)"}};
    const RunResult rr = simulate(ls.scenario);
    ASSERT_EQ(rr.requirements.size(), 1u);
    EXPECT_EQ(f, -rr.requirements[0].robustness) << i;
  }
  // The tuned scenario flies to the best objective, and the mass estimate moved off the base.
  const auto t = test::run_cli("run " + (dir / "o" / "tuned.yaml").string() + " --out " +
                               (dir / "rerun").string() + " --no-plots --no-timeseries");
  ASSERT_EQ(t.exit_code, 0) << t.err;
  const json s = json::parse(test::read_text(dir / "rerun" / "summary.json"));
  EXPECT_EQ(-s["requirements"]["near"]["robustness"].get<double>(), best);
}

TEST(RequirementsTuning, MaximizingAnUnknownRobustnessIsBadInput) {
  std::string text = kTuning;
  text.replace(text.find("rho_near"), 8, "rho_nera");
  const fs::path dir = test::fresh_dir("req_tune_bad");
  test::write_text(dir / "t.yaml", text);
  const auto r =
      test::run_cli("tune " + (dir / "t.yaml").string() + " --out " + (dir / "o").string() + " -q");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("tune.objective.maximize"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("did you mean 'rho_near'"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace quadtwist
