// Requirements of a scenario over its run (docs/requirements.md): the robustness a run reports,
// recomputed from the run's timeseries.csv; the decimation, a diverged run, the resolved
// scenario's round trip; bad input through the CLI.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "quadtwist/io/scenario_io.hpp"
#include "quadtwist/io/series.hpp"
#include "quadtwist/requirements/robustness.hpp"
#include "quadtwist/sim/simulator.hpp"
#include "test_util.hpp"

namespace quadtwist {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const char* kScenario = R"yaml(name: req-test
duration: 6.0
controller: {type: astsmc, adaptation: shtessel, mu: 0.05}
requirements:
  tracks: "always[3, 6] (e_p <= 0.05) and always (tilt_deg <= 60)"
  settles: "eventually[0, 3] always[0, 1] (e_p <= 0.02)"
  level: "always[1.5, inf] (abs(z - z_d) <= 0.01)"
  climbs: "(vz >= -0.5) until[0.5, 4] (norm(e_x, e_y) <= 0.01 and u1 >= 9)"
  late: "eventually[7, 9] (e_p <= 1)"
)yaml";

fs::path write_scenario(const fs::path& dir, const std::string& text, const std::string& name) {
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p;
}

double rho_of(const json& j) {
  if (j.is_number()) return j.get<double>();
  const std::string s = j.get<std::string>();
  if (s == "inf") return std::numeric_limits<double>::infinity();
  if (s == "-inf") return -std::numeric_limits<double>::infinity();
  return std::numeric_limits<double>::quiet_NaN();
}

/// The requirement's robustness from the run's timeseries.csv (round-trip precision), the
/// derived signals computed from its columns.
double rho_from_csv(const SeriesColumns& ts, const std::string& formula, double sample_time) {
  const requirements::ParsedFormula f = requirements::parse_formula(formula);
  auto col = [&](const std::string& n) -> const std::vector<double>& {
    for (std::size_t i = 0; i < ts.names.size(); ++i) {
      if (ts.names[i] == n) return ts.values[i];
    }
    throw std::runtime_error("no column " + n);
  };
  const std::size_t rows = ts.rows();
  std::vector<std::vector<double>> derived;
  requirements::SignalValues s;
  s.samples = rows;
  s.sample_time = sample_time;
  derived.reserve(f.signals.size());
  for (const std::string& n : f.signals) {
    std::vector<double> v(rows);
    for (std::size_t k = 0; k < rows; ++k) {
      const double ex = col("x")[k] - col("x_d")[k], ey = col("y")[k] - col("y_d")[k],
                   ez = col("z")[k] - col("z_d")[k];
      if (n == "e_x") {
        v[k] = ex;
      } else if (n == "e_y") {
        v[k] = ey;
      } else if (n == "e_z") {
        v[k] = ez;
      } else {  // e_p and tilt_deg are columns: requirements read the logged values
        v[k] = col(n)[k];
      }
    }
    derived.push_back(std::move(v));
  }
  for (const auto& v : derived) s.columns.emplace_back(v);
  return requirements::robustness(f, s);
}

TEST(Requirements, RunRobustnessIsTheTimeSeriesRobustness) {
  const fs::path dir = test::fresh_dir("req_run");
  const fs::path sc = write_scenario(dir, kScenario, "req.yaml");
  const auto r =
      test::run_cli("run '" + sc.string() + "' --out '" + (dir / "out").string() + "' --no-plots");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("requirement     tracks: ρ = "), std::string::npos) << r.out;
  const json j = json::parse(test::read_text(dir / "out" / "summary.json"));
  ASSERT_TRUE(j.contains("requirements"));
  const json& q = j["requirements"];
  ASSERT_EQ(q.size(), 5u);
  const SeriesColumns ts = read_series(dir / "out" / "timeseries.csv");
  ASSERT_EQ(ts.rows(), 6000u);
  const LoadedScenario ls = load_scenario(sc.string());
  int finite = 0;
  for (const Requirement& req : ls.scenario.requirements) {
    const json& e = q.at(req.name);
    EXPECT_EQ(e.at("formula"), req.formula);
    const double rho = rho_of(e.at("robustness"));
    const double want = rho_from_csv(ts, req.formula, 0.001);
    if (std::isfinite(want)) {
      EXPECT_NEAR(rho, want, 1e-12) << req.name;
      ++finite;
    } else {
      EXPECT_EQ(rho, want) << req.name;
    }
    EXPECT_EQ(e.at("holds").get<bool>(), rho >= 0.0) << req.name;
  }
  EXPECT_EQ(finite, 4);
  // The logged e_p and tilt_deg are ‖p − p_d‖ and acos(cos φ cos θ) in degrees (tilt to 1e-6°:
  // acos is ill-conditioned near zero tilt, one ulp of the cosine is 8.5e-7° there).
  {
    const auto col = [&](const char* n) -> const std::vector<double>& {
      for (std::size_t i = 0; i < ts.names.size(); ++i) {
        if (ts.names[i] == n) return ts.values[i];
      }
      throw std::runtime_error(std::string("no column ") + n);
    };
    for (std::size_t k = 0; k < ts.rows(); k += 7) {
      const double ex = col("x")[k] - col("x_d")[k], ey = col("y")[k] - col("y_d")[k],
                   ez = col("z")[k] - col("z_d")[k];
      EXPECT_NEAR(col("e_p")[k], std::sqrt(ex * ex + ey * ey + ez * ez), 1e-15) << k;
      const double tilt =
          std::acos(std::clamp(std::cos(col("phi")[k]) * std::cos(col("theta")[k]), -1.0, 1.0)) *
          180.0 / M_PI;
      EXPECT_NEAR(col("tilt_deg")[k], tilt, 2e-6) << k;
    }
  }
  // The window of `late` lies past the end of the 6-s run: eventually over nothing is −∞.
  EXPECT_EQ(q["late"]["robustness"], "-inf");
  EXPECT_FALSE(q["late"]["holds"].get<bool>());
  // The dead-band law tracks the helix to millimetres after 2 s.
  EXPECT_TRUE(q["tracks"]["holds"].get<bool>());
  EXPECT_GT(rho_of(q["tracks"]["robustness"]), 0.03);
}

TEST(Requirements, DecimationAndTheResolvedScenarioKeepTheRobustness) {
  const fs::path dir = test::fresh_dir("req_decimation");
  const fs::path sc = write_scenario(dir, kScenario, "req.yaml");
  ASSERT_EQ(test::run_cli("run '" + sc.string() + "' --out '" + (dir / "a").string() +
                          "' --no-plots --no-timeseries")
                .exit_code,
            0);
  ASSERT_EQ(test::run_cli("run '" + sc.string() + "' --out '" + (dir / "b").string() +
                          "' --no-plots --set output.decimation=10")
                .exit_code,
            0);
  const auto c = test::run_cli("run '" + (dir / "a" / "scenario.yaml").string() + "' --out '" +
                               (dir / "c").string() + "' --no-plots --no-timeseries");
  ASSERT_EQ(c.exit_code, 0) << c.err;
  const json a = json::parse(test::read_text(dir / "a" / "summary.json"))["requirements"];
  const json b = json::parse(test::read_text(dir / "b" / "summary.json"))["requirements"];
  const json cc = json::parse(test::read_text(dir / "c" / "summary.json"))["requirements"];
  EXPECT_EQ(a.dump(), b.dump());   // every sample, whatever the file's decimation
  EXPECT_EQ(a.dump(), cc.dump());  // scenario.yaml keeps the requirements
  EXPECT_NE(test::read_text(dir / "a" / "scenario.yaml").find("requirements:"), std::string::npos);
}

TEST(Requirements, ADivergedRunHoldsNothing) {
  // The paper's own law diverges on its scenario (docs/cascade-finding.md).
  const Scenario sc = load_scenario("paper", {}).scenario;
  Scenario with = sc;
  with.requirements = {{"loose", "always (e_p <= 1e9)"}, {"trivial", "1 <= 2"}};
  const RunResult r = simulate(with);
  ASSERT_EQ(r.status, RunStatus::kDiverged);
  ASSERT_EQ(r.requirements.size(), 2u);
  for (const RequirementResult& q : r.requirements) {
    EXPECT_EQ(q.robustness, -std::numeric_limits<double>::infinity()) << q.name;
    EXPECT_FALSE(q.holds);
  }
  // Requirements do not change the flight.
  const RunResult plain = simulate(sc);
  EXPECT_EQ(plain.diverged_at, r.diverged_at);
  EXPECT_EQ(plain.final_state, r.final_state);
  EXPECT_TRUE(plain.requirements.empty());
}

struct BadCase {
  std::string requirements;  // YAML of the key
  std::string set;           // --set of the run
  std::string key;
  std::string reason;
};

TEST(Requirements, BadInputIsExitTwoWithTheKeyAndACaret) {
  const fs::path dir = test::fresh_dir("req_bad");
  const std::vector<BadCase> cases = {
      {"{tracks: \"always (ep <= 0.05)\"}", "", "requirements.tracks",
       "unknown signal 'ep' (nearest: 'e_p'"},
      {"{tracks: \"e_p == 0.05\"}", "", "requirements.tracks", "'=='"},
      {"{tracks: \"always[3, 1] (e_p <= 1)\"}", "", "requirements.tracks", "after its end"},
      {"{tracks: \"always[inf, inf] (e_p <= 1)\"}", "", "requirements.tracks", "finite"},
      {"{surf: \"always (abs(s_x) <= 1)\"}", "controller.type=pid", "requirements.surf",
       "empty for controller type pid"},
      {"{gust: \"always (wind_x <= 1)\"}", "", "requirements.gust", "layer that is off"},
      {"{\"a b\": \"e_p <= 1\"}", "", "requirements.a b", "letters, digits"},
      {"[e_p <= 1]", "", "requirements", "expected a map"},
      {"{tracks: [1, 2]}", "", "requirements.tracks", "expected a formula"},
  };
  for (const BadCase& c : cases) {
    const fs::path sc =
        write_scenario(dir, "duration: 1.0\nrequirements: " + c.requirements + "\n", "bad.yaml");
    const auto r = test::run_cli("run '" + sc.string() + "' --out '" + (dir / "out").string() +
                                 "' --no-plots" + (c.set.empty() ? "" : " --set " + c.set));
    EXPECT_EQ(r.exit_code, 2) << c.requirements << ": " << r.err;
    EXPECT_NE(r.err.find(c.key + ": "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.reason), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("bad.yaml"), std::string::npos) << r.err;
  }
  // A caret under the fault: "always (ep" — the signal starts at column 9.
  const fs::path sc =
      write_scenario(dir, "duration: 1.0\nrequirements: {t: \"always (ep <= 0.05)\"}\n", "c.yaml");
  const auto r = test::run_cli("run '" + sc.string() + "' --out '" + (dir / "out").string() + "'");
  EXPECT_NE(r.err.find("(at column 9):\n  always (ep <= 0.05)\n          ^"), std::string::npos)
      << r.err;
}

}  // namespace
}  // namespace quadtwist
