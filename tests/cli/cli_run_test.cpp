// `quadtwist run` end to end (docs/metrics.md#outputs-of-a-run): exit codes, summary.json,
// timeseries.csv (columns, decimation, empty columns, exact doubles), --no-timeseries, --set,
// --controller, stdin, atomic writes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "cli/output_files.hpp"
#include "quadtwist/io/results.hpp"
#include "quadtwist/io/scenario_io.hpp"
#include "quadtwist/sim/simulator.hpp"
#include "test_util.hpp"

namespace quadtwist {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::contains;
using test::q;

test::CommandResult run(const std::string& args, const fs::path& out,
                        const std::string& stdin_text = "") {
  return test::run_cli("run " + args + " --no-plots --no-html --out " + q(out), stdin_text);
}

/// Temporaries are named NAME.partial-<pid>-<n> (and figures/.partial-<tag>-<pid>).
std::vector<std::string> files_ending(const fs::path& dir, const std::string& marker) {
  std::vector<std::string> found;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.path().filename().string().find(marker) != std::string::npos) {
      found.push_back(e.path().string());
    }
  }
  return found;
}

void expect_spec_header(const test::Csv& csv) {
  const std::vector<std::string> spec = test::spec_columns();
  ASSERT_GE(csv.header.size(), spec.size());
  for (std::size_t i = 0; i < spec.size(); ++i) EXPECT_EQ(csv.header[i], spec[i]) << "column " << i;
}

void expect_rows_well_formed(const test::Csv& csv) {
  for (std::size_t i = 0; i < csv.rows.size(); ++i) {
    ASSERT_EQ(csv.rows[i].size(), csv.header.size()) << "row " << i;
  }
}

double field(const test::Csv& csv, std::size_t row, const std::string& col) {
  const std::size_t c = csv.col(col);
  EXPECT_LT(c, csv.header.size()) << col;
  double v = NAN;
  EXPECT_TRUE(test::parse_double(csv.rows.at(row).at(c), v))
      << col << " = '" << csv.rows[row][c] << "'";
  return v;
}

TEST(CliRun, PaperDivergesNearFifteenPointFourSeconds) {
  const test::TempDir dir("cli_paper");
  const auto out = dir / "out";
  const test::CommandResult r = run("paper", out);
  EXPECT_EQ(r.exit_code, 3) << r.out << r.err;
  const json s = test::read_json(out / "summary.json");
  EXPECT_EQ(s.at("status"), "diverged");
  const double t_div = s.at("divergence").at("time").get<double>();
  EXPECT_GE(t_div, 15.0);
  EXPECT_LE(t_div, 15.8);
  EXPECT_FALSE(s.at("divergence").at("reason").get<std::string>().empty());
  EXPECT_EQ(s.at("controller"), "astsmc");
  EXPECT_EQ(s.at("samples"), 20000);
  // Outputs up to that point are still written (docs/metrics.md#outputs-of-a-run).
  ASSERT_TRUE(fs::exists(out / "timeseries.csv"));
  EXPECT_TRUE(fs::exists(out / "scenario.yaml"));
  const test::Csv csv = test::read_csv(out / "timeseries.csv");
  expect_spec_header(csv);
  expect_rows_well_formed(csv);
  ASSERT_FALSE(csv.rows.empty());
  EXPECT_EQ(static_cast<std::int64_t>(csv.rows.size()), s.at("samples_run").get<std::int64_t>());
  const double t_last = field(csv, csv.rows.size() - 1, "t");
  EXPECT_LT(t_last, t_div);
  EXPECT_GT(t_last, t_div - 0.01);
  // λ1 grows by ω1 √(γ1/2) = 5 /s on x until divergence: the summary reports the gains.
  const double l1x = s.at("metrics").at("lambda1").at("final").at("x").get<double>();
  EXPECT_NEAR(l1x, 5.0 * t_div, 0.5);
  EXPECT_TRUE(files_ending(out, ".partial").empty());
}

class CliRunStable : public ::testing::TestWithParam<const char*> {};

TEST_P(CliRunStable, ExitsZeroAndSettlesInAboutTwoPointThreeSeconds) {
  const std::string preset = GetParam();
  const test::TempDir dir("cli_stable_" + preset);
  const auto out = dir / "out";
  const test::CommandResult r = run(preset, out);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  const json s = test::read_json(out / "summary.json");
  EXPECT_EQ(s.at("status"), "ok");
  EXPECT_TRUE(s.at("divergence").is_null());
  EXPECT_EQ(s.at("scenario_name"), preset);
  EXPECT_EQ(s.at("source"), "preset " + preset);
  EXPECT_EQ(s.at("samples_run"), 20000);
  const json& st = s.at("metrics").at("settling_time");
  ASSERT_TRUE(st.is_number()) << st.dump();
  EXPECT_GE(st.get<double>(), 2.0);
  EXPECT_LE(st.get<double>(), 2.7);
  const test::Csv csv = test::read_csv(out / "timeseries.csv");
  expect_spec_header(csv);
  expect_rows_well_formed(csv);
  EXPECT_EQ(csv.rows.size(), 20000u);
  EXPECT_EQ(field(csv, 0, "t"), 0.0);
  EXPECT_EQ(field(csv, 19999, "t"), 19999 * 0.001);
  EXPECT_TRUE(files_ending(out, ".partial").empty());
}

INSTANTIATE_TEST_SUITE_P(Presets, CliRunStable, ::testing::Values("paper-eq1", "paper-deadband"),
                         [](const ::testing::TestParamInfo<const char*>& info) {
                           std::string n = info.param;
                           for (char& ch : n) {
                             if (ch == '-') ch = '_';
                           }
                           return n;
                         });

TEST(CliRun, SummaryHasTheSpecSevenContent) {
  const test::TempDir dir("cli_summary_content");
  const auto out = dir / "out";
  ASSERT_EQ(run("paper-deadband --set duration=6 --no-timeseries", out).exit_code, 0);
  const json s = test::read_json(out / "summary.json");
  // The fully resolved scenario, the controller, the status, events, metrics.
  EXPECT_EQ(s.at("scenario").at("duration"), 6);
  EXPECT_EQ(s.at("scenario").at("controller").at("adaptation"), "shtessel");
  EXPECT_EQ(s.at("controller"), "astsmc");
  for (const char* e : {"thrust_floor", "asin_clamp", "max_tilt_phi", "max_tilt_theta"}) {
    EXPECT_TRUE(s.at("events").at(e).is_number_integer()) << e;
  }
  const json& m = s.at("metrics");
  EXPECT_EQ(m.at("steady_after"), 5.0);
  EXPECT_EQ(m.at("settle_band"), 0.05);
  for (const char* axis : {"x", "y", "z", "phi", "theta", "psi"}) {
    for (const char* k : {"rmse", "rmse_steady", "iae", "itae", "max_abs_steady"}) {
      EXPECT_TRUE(m.at("axes").at(axis).at(k).is_number()) << axis << "." << k;
    }
    EXPECT_TRUE(m.at("axes").at(axis).contains("settling_time")) << axis;
    EXPECT_TRUE(m.at("lambda1").at("final").at(axis).is_number()) << axis;
    EXPECT_TRUE(m.at("lambda1").at("max").at(axis).is_number()) << axis;
    EXPECT_TRUE(m.at("lambda2").at("final").at(axis).is_number()) << axis;
    EXPECT_TRUE(m.at("lambda2").at("max").at(axis).is_number()) << axis;
  }
  for (const char* u : {"u1", "u2", "u3", "u4"}) {
    EXPECT_GE(m.at("chattering").at(u).get<double>(), 0.0) << u;
    EXPECT_GE(m.at("energy").at(u).get<double>(), 0.0) << u;
  }
  for (const char* x :
       {"x", "y", "z", "phi", "theta", "psi", "vx", "vy", "vz", "dphi", "dtheta", "dpsi"}) {
    EXPECT_TRUE(s.at("final_state").at(x).is_number()) << x;
  }
  EXPECT_EQ(s.at("final_time"), 6.0);
}

TEST(CliRun, SummaryAgreesWithItsTimeSeries) {
  // Metrics are sums over every sample k = 0..N-1; with decimation 1 the CSV holds them all.
  const test::TempDir dir("cli_summary_vs_csv");
  const auto out = dir / "out";
  ASSERT_EQ(run("paper-deadband --set duration=4", out).exit_code, 0);
  const json s = test::read_json(out / "summary.json");
  const test::Csv csv = test::read_csv(out / "timeseries.csv");
  ASSERT_EQ(csv.rows.size(), 4000u);
  double sum_e2 = 0.0, tv_u1 = 0.0, energy_u2 = 0.0;
  for (std::size_t k = 0; k < csv.rows.size(); ++k) {
    const double e = field(csv, k, "x") - field(csv, k, "x_d");
    sum_e2 += e * e;
    const double u2 = field(csv, k, "u2");
    energy_u2 += u2 * u2 * 0.001;
    if (k + 1 < csv.rows.size()) tv_u1 += std::abs(field(csv, k + 1, "u1") - field(csv, k, "u1"));
  }
  const json& m = s.at("metrics");
  EXPECT_NEAR(m.at("axes").at("x").at("rmse").get<double>(), std::sqrt(sum_e2 / 4000.0), 1e-12);
  EXPECT_NEAR(m.at("chattering").at("u1").get<double>(), tv_u1 / 4.0, 1e-9);
  EXPECT_NEAR(m.at("energy").at("u2").get<double>(), energy_u2, 1e-9 * energy_u2);
}

TEST(CliRun, NoTimeseriesWritesOnlySummaryAndScenario) {
  const test::TempDir dir("cli_no_ts");
  const auto out = dir / "out";
  // A previous full run leaves a time series; --no-timeseries must not leave it stale.
  ASSERT_EQ(run("paper-deadband --set duration=1", out).exit_code, 0);
  ASSERT_TRUE(fs::exists(out / "timeseries.csv"));
  const test::CommandResult r = run("paper-deadband --set duration=1 --no-timeseries", out);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(test::list_dir(out), (std::set<std::string>{"scenario.yaml", "summary.json"}));
  // Also without --no-plots (figures need the time series).
  const auto out2 = dir / "out2";
  const test::CommandResult r2 = test::run_cli(
      "run paper-deadband --set duration=1 --no-timeseries --no-html --out " + q(out2));
  EXPECT_EQ(r2.exit_code, 0) << r2.err;
  EXPECT_EQ(test::list_dir(out2), (std::set<std::string>{"scenario.yaml", "summary.json"}));
}

TEST(CliRun, SetOverridesEqualTheDeadbandPreset) {
  const test::TempDir dir("cli_set_deadband");
  const test::CommandResult a =
      run("paper --set controller.mu=0.05 --set controller.adaptation=shtessel --no-timeseries",
          dir / "a");
  const test::CommandResult b = run("paper-deadband --no-timeseries", dir / "b");
  EXPECT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(b.exit_code, 0) << b.err;
  const json sa = test::read_json(dir / "a" / "summary.json");
  const json sb = test::read_json(dir / "b" / "summary.json");
  for (const char* key : {"metrics", "events", "final_state", "status", "samples_run"}) {
    EXPECT_EQ(sa.at(key), sb.at(key)) << key;
  }
  json ca = sa.at("scenario"), cb = sb.at("scenario");
  ca.erase("name");
  cb.erase("name");
  EXPECT_EQ(ca, cb);
  EXPECT_EQ(sa.at("scenario_name"), "paper");
}

TEST(CliRun, DashReadsTheScenarioFromStdin) {
  const test::TempDir dir("cli_stdin");
  const auto out = dir / "out";
  const test::CommandResult r =
      run("-", out, "duration: 1.5\nreference: {type: setpoint, position: [0, 0, 1]}\n");
  EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 3) << r.err;
  const json s = test::read_json(out / "summary.json");
  EXPECT_EQ(s.at("source"), "<stdin>");
  EXPECT_EQ(s.at("samples"), 1500);
  EXPECT_EQ(s.at("scenario").at("reference").at("type"), "setpoint");
  EXPECT_EQ(test::read_csv(out / "timeseries.csv").rows.size(), 1500u);
  // A bad scenario on stdin names <stdin>.
  const test::CommandResult bad = run("-", dir / "bad", "vehicle: {mass: 0}\n");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(contains(bad.err, "<stdin>")) << bad.err;
  EXPECT_TRUE(contains(bad.err, "vehicle.mass")) << bad.err;
}

struct ControllerCase {
  const char* type;
  bool has_surface;
  bool has_gains;
};

void PrintTo(const ControllerCase& c, std::ostream* os) { *os << c.type; }

class CliRunController : public ::testing::TestWithParam<ControllerCase> {};

TEST_P(CliRunController, WorksOnThePaperPreset) {
  const ControllerCase& c = GetParam();
  const test::TempDir dir(std::string("cli_ctrl_") + c.type);
  const auto out = dir / "out";
  const test::CommandResult r = run(std::string("paper --controller ") + c.type, out);
  EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 3) << r.exit_code << r.err;
  const json s = test::read_json(out / "summary.json");
  EXPECT_EQ(s.at("controller"), c.type);
  EXPECT_EQ(s.at("scenario").at("controller").at("type"), c.type);
  EXPECT_EQ(s.at("status"), r.exit_code == 0 ? "ok" : "diverged");
  EXPECT_EQ(s.at("metrics").at("lambda1").is_null(), !c.has_gains);
  const test::Csv csv = test::read_csv(out / "timeseries.csv");
  expect_spec_header(csv);
  expect_rows_well_formed(csv);
  ASSERT_GT(csv.rows.size(), 100u);
  for (std::size_t row :
       {std::size_t{0}, std::size_t{1}, csv.rows.size() / 2, csv.rows.size() - 1}) {
    for (const char* axis : {"x", "y", "z", "phi", "theta", "psi"}) {
      const std::string& sv = csv.rows[row][csv.col(std::string("s_") + axis)];
      const std::string& l1 = csv.rows[row][csv.col(std::string("lambda1_") + axis)];
      const std::string& l2 = csv.rows[row][csv.col(std::string("lambda2_") + axis)];
      EXPECT_EQ(sv.empty(), !c.has_surface) << "row " << row << " s_" << axis << " '" << sv << "'";
      EXPECT_EQ(l1.empty(), !c.has_gains) << "row " << row << " lambda1_" << axis;
      EXPECT_EQ(l2.empty(), !c.has_gains) << "row " << row << " lambda2_" << axis;
    }
    for (const char* col : {"t", "x", "u1", "u2", "phi_d", "theta_d", "psi_d"}) {
      EXPECT_FALSE(csv.rows[row][csv.col(col)].empty()) << col;
    }
  }
  if (std::string(c.type) == "stsmc") {
    // Fixed gains (docs/controller.md#stsmc defaults) are logged as the gains in use.
    EXPECT_EQ(field(csv, 0, "lambda1_x"), 2.0);
    EXPECT_EQ(field(csv, 0, "lambda2_phi"), 20.0);
    EXPECT_EQ(field(csv, csv.rows.size() - 1, "lambda1_psi"), 10.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Types, CliRunController,
                         ::testing::Values(ControllerCase{"astsmc", true, true},
                                           ControllerCase{"stsmc", true, true},
                                           ControllerCase{"smc", true, false},
                                           ControllerCase{"pid", false, false}),
                         [](const ::testing::TestParamInfo<ControllerCase>& info) {
                           return std::string(info.param.type);
                         });

TEST(CliRun, DecimationLogsEveryNthSample) {
  const test::TempDir dir("cli_decimation");
  ASSERT_EQ(
      run("paper-deadband --set duration=2 --set output.decimation=10", dir / "d10").exit_code, 0);
  const test::Csv d10 = test::read_csv(dir / "d10" / "timeseries.csv");
  ASSERT_EQ(d10.rows.size(), 200u);  // N / 10
  for (std::size_t i = 0; i < d10.rows.size(); ++i) {
    ASSERT_EQ(field(d10, i, "t"), static_cast<double>(10 * i) * 0.001) << i;
  }
  ASSERT_EQ(run("paper-deadband --set duration=2 --set output.decimation=7", dir / "d7").exit_code,
            0);
  const test::Csv d7 = test::read_csv(dir / "d7" / "timeseries.csv");
  ASSERT_EQ(d7.rows.size(), 286u);  // k = 0, 7, ..., 1995: ceil(2000 / 7)
  EXPECT_EQ(field(d7, 285, "t"), 1995 * 0.001);
  // Decimation changes the log only: metrics use every sample.
  ASSERT_EQ(run("paper-deadband --set duration=2", dir / "d1").exit_code, 0);
  const test::Csv d1 = test::read_csv(dir / "d1" / "timeseries.csv");
  ASSERT_EQ(d1.rows.size(), 2000u);
  for (std::size_t i = 0; i < d7.rows.size(); ++i) ASSERT_EQ(d7.rows[i], d1.rows[7 * i]) << i;
  const json s1 = test::read_json(dir / "d1" / "summary.json");
  const json s7 = test::read_json(dir / "d7" / "summary.json");
  EXPECT_EQ(s1.at("metrics"), s7.at("metrics"));
  EXPECT_EQ(s1.at("final_state"), s7.at("final_state"));
}

/// Collects the rows of an in-process run.
struct Capture final : RowSink {
  struct Row {
    std::int64_t k;
    double t;
    Vec12 x;
    ControlOutput c;
  };
  std::vector<Row> rows;
  void on_row(std::int64_t k, double t, const Vec12& x, const ControlOutput& c) override {
    rows.push_back({k, t, x, c});
  }
};

TEST(CliRun, CsvDoublesRoundTripExactly) {
  const test::TempDir dir("cli_csv_exact");
  const auto out = dir / "out";
  const std::string sets =
      "--set duration=1 --set 'disturbance=[{type: sine, amplitude: 0.3, "
      "omega: 1.7, phase: 0.1}]'";
  ASSERT_EQ(run("paper-deadband " + sets, out).exit_code, 0);
  const test::Csv csv = test::read_csv(out / "timeseries.csv");
  ASSERT_EQ(csv.rows.size(), 1000u);
  // Every field is one number whose %.17g form parses back to the same double.
  std::size_t nontrivial = 0;
  for (const auto& row : csv.rows) {
    for (const std::string& f : row) {
      double v = 0.0;
      ASSERT_TRUE(test::parse_double(f, v)) << "'" << f << "'";
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.17g", v);
      double back = 0.0;
      ASSERT_TRUE(test::parse_double(buf, back));
      ASSERT_EQ(back, v) << f;
      if (f.size() > 10) ++nontrivial;
    }
  }
  EXPECT_GT(nontrivial, 1000u);  // full-precision values are really printed
  // The printed values are exactly the doubles of the same run done in process.
  const LoadedScenario ls =
      load_scenario("paper-deadband", {"duration=1",
                                       "disturbance=[{type: sine, amplitude: 0.3, omega: 1.7, "
                                       "phase: 0.1}]"});
  Capture cap;
  (void)simulate(ls.scenario, &cap);
  ASSERT_EQ(cap.rows.size(), csv.rows.size());
  const char* state_cols[12] = {"x",  "y",  "z",  "phi",  "theta",  "psi",
                                "vx", "vy", "vz", "dphi", "dtheta", "dpsi"};
  const char* desired_cols[6] = {"x_d", "y_d", "z_d", "phi_d", "theta_d", "psi_d"};
  const char* axes[6] = {"x", "y", "z", "phi", "theta", "psi"};
  for (std::size_t k = 0; k < cap.rows.size(); ++k) {
    const Capture::Row& r = cap.rows[k];
    ASSERT_EQ(field(csv, k, "t"), r.t) << k;
    for (int i = 0; i < 12; ++i) ASSERT_EQ(field(csv, k, state_cols[i]), r.x[i]) << k;
    for (int i = 0; i < 6; ++i) {
      ASSERT_EQ(field(csv, k, desired_cols[i]), r.c.desired[i]) << k;
      ASSERT_EQ(field(csv, k, std::string("s_") + axes[i]), r.c.s[i]) << k;
      ASSERT_EQ(field(csv, k, std::string("lambda1_") + axes[i]), r.c.lambda1[i]) << k;
      ASSERT_EQ(field(csv, k, std::string("lambda2_") + axes[i]), r.c.lambda2[i]) << k;
    }
    ASSERT_EQ(field(csv, k, "u1"), r.c.input.u1) << k;
    for (int i = 0; i < 3; ++i) {
      ASSERT_EQ(field(csv, k, "u" + std::to_string(i + 2)), r.c.input.torque[i]) << k;
    }
  }
}

TEST(CliRun, NoPartialFilesAfterRuns) {
  const test::TempDir dir("cli_no_partial");
  // ok, diverged, and a run with figures (default: plots on).
  EXPECT_EQ(run("paper-deadband --set duration=2", dir / "ok").exit_code, 0);
  EXPECT_EQ(run("paper", dir / "div").exit_code, 3);
  EXPECT_EQ(
      test::run_cli("run paper-deadband --set duration=2 --out " + q(dir / "plots")).exit_code, 0);
  EXPECT_TRUE(files_ending(dir.path(), ".partial").empty());
  for (const char* d : {"ok", "div", "plots"}) {
    for (const char* f : {"timeseries.csv", "summary.json", "scenario.yaml"}) {
      EXPECT_TRUE(fs::exists(dir / d / f)) << d << "/" << f;
    }
  }
}

TEST(CliRun, CsvSinkWritesThroughPartialAndRenames) {
  const test::TempDir dir("csv_sink_partial");
  const auto path = dir / "timeseries.csv";
  {
    CsvSink sink(path, true, true);
    ControlOutput c;
    Vec12 x = Vec12::Constant(0.1);
    sink.on_row(0, 0.0, x, c);
    EXPECT_FALSE(fs::exists(path));  // not complete yet
    sink.finish();
  }
  EXPECT_TRUE(fs::exists(path));
  EXPECT_TRUE(files_ending(dir.path(), ".partial").empty());
  const test::Csv csv = test::read_csv(path);
  EXPECT_EQ(csv.header, timeseries_columns());
  ASSERT_EQ(csv.rows.size(), 1u);
  EXPECT_EQ(field(csv, 0, "x"), 0.1);
  // An unfinished sink never leaves a file that looks complete.
  const auto path2 = dir / "unfinished.csv";
  {
    CsvSink sink(path2, true, true);
    ControlOutput c;
    sink.on_row(0, 0.0, Vec12::Zero(), c);
  }
  EXPECT_FALSE(fs::exists(path2));
  EXPECT_TRUE(files_ending(dir.path(), ".partial").empty()) << "an unfinished sink is discarded";
}

TEST(CliRun, OutputDirectoryThatIsAFileIsBadInput) {
  const test::TempDir dir("cli_out_is_file");
  test::write_text(dir / "file", "x");
  const test::CommandResult r = run("paper-deadband --set duration=1", dir / "file");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(test::count_char(r.err, '\n'), 1u) << r.err;
  EXPECT_TRUE(contains(r.err, (dir / "file").string())) << r.err;
}

TEST(CliRun, DefaultOutputDirectoryIsResultsSlashName) {
  const test::TempDir dir("cli_default_out");
  // run_cli runs in the test's working directory; a subshell cd keeps the default inside dir.
  const std::string cmd =
      "cd " + q(dir.path()) + " && '" + std::string(QUADTWIST_BIN) +
      "' run paper-deadband --set duration=1 --no-plots --no-html --no-timeseries "
      ">/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_TRUE(fs::exists(dir / "results" / "paper-deadband" / "summary.json"));
}

}  // namespace
}  // namespace quadtwist
