// Adversarial inputs found in review: each must be bad input (exit 2, one line) or handled.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "quadtwist/io/results.hpp"
#include "quadtwist/io/scenario_io.hpp"
#include "test_util.hpp"

namespace quadtwist::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::size_t lines(const std::string& s) {
  return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

TEST(Hardening, ScenarioNameCannotRunCommandsThroughGnuplot) {
  const fs::path d = fresh_dir("harden_inject");
  const fs::path marker = d / "PWNED";
  write(d / "inj.yaml",
        "name: \"x'; system('touch " + marker.string() + "'); print '\"\nduration: 0.3\n");
  const auto r =
      run_cli("run '" + (d / "inj.yaml").string() + "' --out '" + (d / "out").string() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(marker)) << "a scenario name ran a shell command";
  EXPECT_TRUE(fs::exists(d / "out" / "figures" / "position.png"))
      << r.err;  // and O'Brien gets figures
}

TEST(Hardening, TemporaryNamesAreUniquePerCall) {
  const fs::path p = "/tmp/x/timeseries.csv";
  EXPECT_NE(partial_name(p), partial_name(p));
  EXPECT_NE(partial_name(p).string().find(".partial-"), std::string::npos);
}

TEST(Hardening, BadInputsAreOneLineExitTwo) {
  const fs::path d = fresh_dir("harden_bad");
  struct Case {
    const char* name;
    std::string text;
    const char* expect;
  };
  std::string laughs = "l0: &l0 [a,a,a,a,a,a,a,a,a,a]\n";
  for (int i = 1; i <= 8; ++i) {
    const std::string prev = std::to_string(i - 1), cur = std::to_string(i);
    std::string l = "l";
    l += cur;
    l += ": &l";
    l += cur;
    l += " [";
    for (int k = 0; k < 10; ++k) {
      if (k > 0) l += ',';
      l += "*l";
      l += prev;
    }
    l += "]\n";
    laughs += l;
  }
  const Case cases[] = {
      {"utf8", "name: \"bad\xff\xfe\"\nduration: 0.2\n", "UTF-8"},
      {"laughs", laughs, "too many YAML nodes"},
      {"multidoc", "--- {}\n--- {duration: 1}\n", "YAML documents"},
      {"substeps", "substeps: 1000000\n", "RK4 steps"},
      {"huge_duration", "duration: 1e16\n", "1e10 samples"},
  };
  for (const Case& c : cases) {
    write(d / (std::string(c.name) + ".yaml"), c.text);
    const auto r = run_cli("run '" + (d / (std::string(c.name) + ".yaml")).string() +
                           "' --no-plots --no-html --out '" + (d / c.name).string() + "'");
    EXPECT_EQ(r.exit_code, 2) << c.name << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1u) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.name << ": " << r.err;
    EXPECT_FALSE(fs::exists(d / c.name / "summary.json")) << c.name;
  }
}

TEST(Hardening, UnwritableOutputDirectoryIsBadInput) {
  const auto r = run_cli("run paper --no-plots --no-html --out /proc/self");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("not writable"), std::string::npos) << r.err;
}

TEST(Hardening, DefaultOutputDirectoryStaysUnderResults) {
  const fs::path d = fresh_dir("harden_name");
  write(d / "s.yaml", "name: \"../../escaped\"\nduration: 0.01\n");
  const std::string cmd =
      "cd '" + d.string() + "' && '" + QUADTWIST_BIN + "' run s.yaml --no-plots --no-html";
  ASSERT_EQ(std::system((cmd + " >/dev/null 2>&1").c_str()), 0);
  EXPECT_FALSE(fs::exists(d.parent_path().parent_path() / "escaped"));
  EXPECT_TRUE(fs::exists(d / "results" / "_.._.._escaped" / "summary.json"));
}

TEST(Hardening, ZeroSampleRunHasNullMetrics) {
  const fs::path d = fresh_dir("harden_zero");
  const auto r =
      run_cli("run paper --no-plots --no-html --set 'initial_state.position=[2000,0,0]' --out '" +
              d.string() + "'");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  const json s = json::parse(read_text(d / "summary.json"));
  EXPECT_EQ(s["samples_run"], 0);
  EXPECT_TRUE(s["metrics"]["axes"]["x"]["rmse"].is_null());
  EXPECT_TRUE(s["metrics"]["chattering"]["u1"].is_null());
  EXPECT_NE(r.out.find("RMSE [m]        x —"), std::string::npos) << r.out;
}

TEST(Hardening, HugeJobsIsClamped) {
  const fs::path d = fresh_dir("harden_jobs");
  const auto r = run_cli(
      "compare paper-deadband --controllers smc,pid --no-plots --no-html --no-timeseries --set "
      "duration=1 "
      "--jobs 4096 --out '" +
      d.string() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(d / "comparison.json"));
}

TEST(Hardening, StaleFiguresAreRemovedOnARerun) {
  const fs::path d = fresh_dir("harden_stale") / "run";
  ASSERT_EQ(run_cli("run paper-deadband --set duration=0.5 --out '" + d.string() + "'").exit_code,
            0);
  ASSERT_TRUE(fs::exists(d / "figures" / "gains.png"));
  ASSERT_EQ(
      run_cli(
          "run paper-deadband --set duration=0.5 --no-plots --no-html --controller pid --out '" +
          d.string() + "'")
          .exit_code,
      0);
  EXPECT_FALSE(fs::exists(d / "figures"));
}

TEST(Hardening, FiguresWithCoarseDecimationAndShortComparisons) {
  const fs::path d = fresh_dir("harden_figs");
  const auto r = run_cli("run paper-deadband --set output.decimation=500 --no-html --out '" +
                         (d / "dec").string() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(d / "dec" / "figures" / "inputs_zoom.png")) << r.err;
  const auto c =
      run_cli("compare paper-deadband --controllers astsmc,smc --set duration=4 --no-html --out '" +
              (d / "cmp").string() + "'");
  EXPECT_EQ(c.exit_code, 0) << c.err;
  EXPECT_EQ(c.err.find("warning"), std::string::npos) << c.err;
  EXPECT_TRUE(fs::exists(d / "cmp" / "figures" / "compare_metrics.png")) << c.err;
  EXPECT_TRUE(fs::exists(d / "cmp" / "figures" / "compare_inputs_zoom.png")) << c.err;
}

TEST(Hardening, SetOfAWholeReferenceMapStartsFromItsType) {
  const std::string file = to_yaml(load_scenario("paper").scenario);
  const Scenario sc =
      parse_scenario(file, "s.yaml", {"reference={type: setpoint, position: [1, 2, 3]}"});
  EXPECT_EQ(sc.reference.type, ReferenceType::kSetpoint);
  EXPECT_EQ(sc.reference.position, Vec3(1, 2, 3));
  const Scenario y = parse_scenario(file, "s.yaml", {"reference.yaw={type: sine, amplitude: 0.2}"});
  EXPECT_EQ(y.reference.yaw.type, YawType::kSine);
  EXPECT_EQ(y.reference.yaw.amplitude, 0.2);
}

TEST(Hardening, CheckFailsWhenThePaperLawNeverReachesTheBound) {
  const auto r = run_cli("check '" + std::string(QUADTWIST_SOURCE_DIR) +
                         "/scenarios/setpoint-step-disturbance.yaml' --set "
                         "controller.adaptation=paper --set controller.mu=0");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("exceeds the eq. (24) bound"), std::string::npos) << r.out;
  EXPECT_EQ(run_cli("check paper").exit_code, 0);
}

}  // namespace
}  // namespace quadtwist::test
