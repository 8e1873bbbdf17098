// `quadtwist campaign` end to end (docs/campaigns.md): the outputs do not depend on --jobs
// or on MPI ranks; a SIGKILLed (even mid-write) or Ctrl-C'd campaign resumed with --resume
// gives byte-identical outputs to an uninterrupted run; a changed campaign or an unfinished
// one without --resume is refused; flights.csv agrees with the library's draws, the
// success criteria and summary.json; worst/ files re-run to their rows; bad input is one
// line naming the key, exit 2, before any flight.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "cli/output_files.hpp"
#include "quadtwist/campaign/campaign.hpp"
#include "quadtwist/io/scenario_io.hpp"
#include "quadtwist/metrics/named.hpp"
#include "test_util.hpp"

extern char** environ;

namespace quadtwist {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::contains;
using test::q;

// Short flights: 2 s with the steady window from 1 s, on the ideal-world dead-band preset.
const std::string kSets = "--set duration=2 --set metrics.steady_after=1";
const std::vector<std::string> kSetsV = {"duration=2", "metrics.steady_after=1"};

/// Two controllers, a scalar, a scaled vector, a vector, two single elements; pid diverges
/// on the flights that draw kp[0] = 3000.
std::string campaign_yaml(int flights, const std::string& mass = "[1.0, 0.1]") {
  return "# a test campaign\ncampaign:\n  base: paper-deadband\n  flights: " +
         std::to_string(flights) +
         "\n  seed: 5\n  controllers: [astsmc, pid]\n  vary:\n"
         "    vehicle.mass: {normal: " +
         mass +
         ", min: 0.7, max: 1.3}\n"
         "    vehicle.inertia: {scale: {uniform: [0.8, 1.2]}}\n"
         "    initial_state.position: {uniform: [-0.3, 0.3]}\n"
         "    controller.beta1[0]: {choice: [0.5, 1, 2]}\n"
         "    controller.kp[0]: {choice: [6, 6, 6, 6, 3000]}\n"
         "  success: {steady_rmse_p: 0.5, max_tilt_deg: 25}\n";
}

test::CommandResult campaign(const std::string& args) { return test::run_cli("campaign " + args); }

/// Every file under `dir` (relative path → bytes), figures/ left out unless `figures`.
std::map<std::string, std::string> tree(const fs::path& dir, bool figures = false) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = fs::relative(e.path(), dir).generic_string();
    if (!figures && rel.starts_with("figures/")) continue;
    out[rel] = test::read_text(e.path());
  }
  return out;
}

void expect_same_outputs(const fs::path& a, const fs::path& b) {
  const auto ta = tree(a), tb = tree(b);
  std::set<std::string> na, nb;
  for (const auto& [k, v] : ta) na.insert(k);
  for (const auto& [k, v] : tb) nb.insert(k);
  EXPECT_EQ(na, nb) << a << " vs " << b;
  for (const char* must : {"flights.csv", "summary.json", "report.md"}) {
    EXPECT_TRUE(ta.count(must)) << a / must;
  }
  for (const auto& [k, v] : ta) {
    const auto it = tb.find(k);
    if (it == tb.end()) continue;
    EXPECT_TRUE(v == it->second) << k << " differs between " << a << " and " << b;
  }
}

std::size_t line_count(const fs::path& p) {
  std::error_code ec;
  if (!fs::exists(p, ec)) return 0;
  return test::count_char(test::read_text(p), '\n');
}

/// Whole records in a partial file: distinct (flight, controller) of the lines that parse.
std::size_t whole_records(const fs::path& p) {
  std::set<std::pair<std::int64_t, std::string>> seen;
  for (const std::string& line : test::lines_of(test::read_text(p))) {
    const json j = json::parse(line, nullptr, /*allow_exceptions=*/false);
    if (j.is_object() && j.contains("success")) {
      seen.insert({j.at("flight").get<std::int64_t>(), j.at("controller").get<std::string>()});
    }
  }
  return seen.size();
}

/// The CLI started in the background (stdout and stderr to files).
struct Child {
  pid_t pid = -1;
  fs::path out, err;
};

Child spawn(const std::vector<std::string>& args, const fs::path& log_dir) {
  Child c;
  c.out = log_dir / "child.out";
  c.err = log_dir / "child.err";
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, c.out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, c.err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> all = {QUADTWIST_BIN};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& s : all) argv.push_back(s.data());
  argv.push_back(nullptr);
  const int rc = posix_spawn(&c.pid, QUADTWIST_BIN, &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  EXPECT_EQ(rc, 0);
  return c;
}

/// Waits until `file` holds at least `lines` lines; false if the child ended first.
bool wait_for_lines(const Child& c, const fs::path& file, std::size_t lines) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline) {
    if (line_count(file) >= lines) return true;
    int status = 0;
    if (waitpid(c.pid, &status, WNOHANG) == c.pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return false;
}

int wait_exit(const Child& c) {
  int status = 0;
  waitpid(c.pid, &status, 0);
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

std::vector<std::string> campaign_args(const fs::path& file, const fs::path& out) {
  return {"campaign",   file.string(), "--out", out.string(), "--jobs", "1",      "--quiet",
          "--no-plots", "--no-html",   "--set", kSetsV[0],    "--set",  kSetsV[1]};
}

std::string row_key(const test::Csv& csv, std::size_t r) {
  return csv.rows[r][csv.col("flight")] + "/" + csv.rows[r][csv.col("controller")];
}

double cell(const test::Csv& csv, std::size_t r, const std::string& col) {
  const std::size_t c = csv.col(col);
  EXPECT_LT(c, csv.header.size()) << col;
  double v = NAN;
  if (c < csv.header.size() && !csv.rows[r][c].empty()) {
    EXPECT_TRUE(test::parse_double(csv.rows[r][c], v));
  }
  return v;
}

// --- Threads -----------------------------------------------------------------------------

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

TEST(CampaignCli, KilledMidWriteThenResumedEqualsAnUninterruptedRun) {
  const test::TempDir dir("campaign_kill");
  const fs::path file = dir / "c.yaml";
  test::write_text(file, campaign_yaml(60));
  const fs::path ref = dir / "ref", out = dir / "out";
  const auto r0 =
      campaign(q(file) + " --out " + q(ref) + " --jobs 1 --quiet --no-plots --no-html " + kSets);
  ASSERT_EQ(r0.exit_code, 0) << r0.err;

  // 1. SIGKILL after some flights are recorded.
  const fs::path part = out / "flights.partial.jsonl";
  {
    const Child c = spawn(campaign_args(file, out), dir.path());
    ASSERT_TRUE(wait_for_lines(c, part, 9)) << "the campaign ended before the kill";
    kill(c.pid, SIGKILL);
    EXPECT_EQ(wait_exit(c), 128 + SIGKILL);
  }
  ASSERT_TRUE(fs::exists(part));
  EXPECT_TRUE(fs::exists(out / "campaign.manifest.json"));
  EXPECT_FALSE(fs::exists(out / "flights.csv"));
  // Keep an odd number of whole records (flight k's astsmc without its pid), then a torn
  // half of the next one: a write cut by the kill.
  {
    const std::vector<std::string> lines = test::lines_of(test::read_text(part));
    ASSERT_GE(lines.size(), 9u);
    std::size_t keep = lines.size() - 2;
    if (keep % 2 == 0) --keep;
    std::string text;
    for (std::size_t i = 0; i < keep; ++i) text += lines[i] + "\n";
    text += lines[keep].substr(0, lines[keep].size() / 2);
    test::write_text(part, text);
  }
  const std::string recorded = test::read_text(part);

  // 2. Refusals leave the record alone.
  {
    const auto r =
        campaign(q(file) + " --out " + q(out) + " --jobs 1 --quiet --no-plots --no-html " + kSets);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "unfinished")) << r.err;
    EXPECT_TRUE(contains(r.err, "--resume")) << r.err;
    EXPECT_EQ(test::count_char(r.err, '\n'), 1u) << r.err;
  }
  const fs::path changed = dir / "changed.yaml";
  struct Change {
    std::string yaml, sets, names;
  };
  for (const Change& ch :
       {Change{campaign_yaml(61), kSets, "flights"},
        Change{campaign_yaml(60, "[1.0, 0.11]"), kSets, "vary"},
        Change{campaign_yaml(60), "--set duration=2 --set metrics.steady_after=1.5", "sets"},
        Change{campaign_yaml(60), "--set duration=3 --set metrics.steady_after=1", "sets"}}) {
    test::write_text(changed, ch.yaml);
    // The report names the campaign file, so the changed text goes into the same path.
    const fs::path f = ch.yaml == campaign_yaml(60) ? file : changed;
    const auto r = campaign(q(f) + " --out " + q(out) +
                            " --resume --jobs 1 --quiet --no-plots --no-html " + ch.sets);
    EXPECT_EQ(r.exit_code, 2) << ch.names << ": " << r.err;
    EXPECT_TRUE(contains(r.err, "changed")) << r.err;
    EXPECT_TRUE(contains(r.err, ch.names)) << r.err;
    EXPECT_EQ(test::count_char(r.err, '\n'), 1u) << r.err;
  }
  EXPECT_TRUE(test::read_text(part) == recorded) << "a refused start changed the record";

  // 3. Resume, killed again, resumed again: the same outputs as the uninterrupted run.
  {
    const std::size_t before = line_count(part);
    std::vector<std::string> args = campaign_args(file, out);
    args.emplace_back("--resume");
    const Child c = spawn(args, dir.path());
    if (wait_for_lines(c, part, before + 6)) {
      kill(c.pid, SIGKILL);
      EXPECT_EQ(wait_exit(c), 128 + SIGKILL);
    } else {
      ADD_FAILURE() << "the resumed campaign ended before the second kill: "
                    << test::read_text(c.err);
    }
  }
  // The resume skips exactly the whole records (the torn and the glued lines are flown again).
  const std::size_t whole = whole_records(part);
  EXPECT_GE(whole, 12u);
  const auto r =
      campaign(q(file) + " --out " + q(out) + " --resume --jobs 1 --no-plots --no-html " + kSets);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.err, "(" + std::to_string(whole) + " already done)")) << r.err;
  expect_same_outputs(ref, out);
  EXPECT_FALSE(fs::exists(part));
}

TEST(CampaignCli, CtrlCExits130WithAResumeHintAndTheResumeCompletesIdentically) {
  const test::TempDir dir("campaign_sigint");
  const fs::path file = dir / "c.yaml";
  test::write_text(file, campaign_yaml(40));
  const fs::path ref = dir / "ref", out = dir / "out";
  const auto r0 =
      campaign(q(file) + " --out " + q(ref) + " --jobs 2 --quiet --no-plots --no-html " + kSets);
  ASSERT_EQ(r0.exit_code, 0) << r0.err;
  const fs::path part = out / "flights.partial.jsonl";
  {
    std::vector<std::string> args = campaign_args(file, out);
    args[5] = "2";  // --jobs 2: the interrupt reaches both threads
    const Child c = spawn(args, dir.path());
    ASSERT_TRUE(wait_for_lines(c, part, 5)) << "the campaign ended before Ctrl-C";
    kill(c.pid, SIGINT);
    EXPECT_EQ(wait_exit(c), 130);
    const std::string err = test::read_text(c.err);
    EXPECT_TRUE(contains(err, "interrupted")) << err;
    EXPECT_TRUE(contains(err, "--resume")) << err;
    EXPECT_TRUE(contains(err, out.string())) << err;
  }
  EXPECT_TRUE(fs::exists(part));
  EXPECT_LT(line_count(part), 80u);
  EXPECT_FALSE(fs::exists(out / "flights.csv"));
  const std::size_t whole = whole_records(part);
  EXPECT_GE(whole, 5u);
  const auto r =
      campaign(q(file) + " --out " + q(out) + " --resume --jobs 1 --no-plots --no-html " + kSets);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.err, "(" + std::to_string(whole) + " already done)")) << r.err;
  expect_same_outputs(ref, out);
}

TEST(CampaignCli, ResumeWithoutACampaignIsBadInput) {
  const test::TempDir dir("campaign_noresume");
  const fs::path file = dir / "c.yaml";
  test::write_text(file, campaign_yaml(4));
  const auto r = campaign(q(file) + " --out " + q(dir / "empty") + " --resume --quiet " + kSets);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "no campaign to resume")) << r.err;
}

// --- MPI -----------------------------------------------------------------------------------

TEST(CampaignCli, MpiRanksGiveTheSameOutputsAsOneThread) {
#if defined(__SANITIZE_ADDRESS__)
  // OpenMPI's own allocations are reported as leaks under ASan; .ci/run checks MPI against
  // threads with the release build.
  GTEST_SKIP() << "MPI under the address sanitizer: checked by the release build";
#endif
  if (std::system("command -v mpirun >/dev/null 2>&1") != 0) GTEST_SKIP() << "no mpirun";
  if (std::system(("ldd '" + std::string(QUADTWIST_BIN) + "' | grep -q libmpi").c_str()) != 0)
    GTEST_SKIP() << "quadtwist is built without MPI";
  const test::TempDir dir("campaign_mpi");
  const fs::path file = dir / "c.yaml";
  test::write_text(file, campaign_yaml(15));
  const auto r1 = campaign(q(file) + " --out " + q(dir / "j1") +
                           " --jobs 1 --quiet --no-plots --no-html " + kSets);
  ASSERT_EQ(r1.exit_code, 0) << r1.err;
  const std::string cmd = "mpirun --oversubscribe --allow-run-as-root -np 2 '" +
                          std::string(QUADTWIST_BIN) + "' campaign " + q(file) + " --out " +
                          q(dir / "mpi") + " --jobs 1 --quiet --no-plots --no-html " + kSets +
                          " >" + q(dir / "mpi.log") + " 2>&1";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << test::read_text(dir / "mpi.log");
  for (const char* f : {"flights.csv", "summary.json", "report.md"}) {
    EXPECT_TRUE(test::read_text(dir / "j1" / f) == test::read_text(dir / "mpi" / f)) << f;
  }
  expect_same_outputs(dir / "j1", dir / "mpi");
}

// --- Bad input -----------------------------------------------------------------------------

struct Bad {
  std::string what, yaml;
  std::vector<std::string> expected;  ///< substrings of the one error line
};

std::string with_vary(const std::string& vary, const std::string& more = "") {
  return "campaign:\n  base: paper-deadband\n  flights: 5\n" + more + "  vary:\n    " + vary + "\n";
}

TEST(CampaignCli, BadInputIsOneLineNamingTheKeyBeforeAnyFlight) {
  const test::TempDir dir("campaign_bad");
  // The first flight whose normal [0, 1] mass is not positive, from the library's draws.
  const std::string neg =
      "campaign:\n  base: paper-deadband\n  flights: 50\n  vary:\n    vehicle.mass: {normal: [0, "
      "1]}\n";
  std::int64_t first_bad = -1;
  {
    const campaign::Campaign c = campaign::parse_campaign(neg, "x.yaml", kSetsV, false);
    for (std::int64_t i = 0; i < c.flights && first_bad < 0; ++i) {
      if (campaign::draw_flight(c, i).values[0] <= 0) first_bad = i;
    }
    ASSERT_GE(first_bad, 0) << "no bad flight among the 50";
  }
  const std::vector<Bad> cases = {
      {"unknown distribution",
       with_vary("vehicle.mass: {gaussian: [1, 0.1]}"),
       {"campaign.vary.vehicle.mass.gaussian", "unknown distribution 'gaussian'"}},
      {"empty range",
       with_vary("vehicle.mass: {uniform: [1, 1]}"),
       {"campaign.vary.vehicle.mass.uniform", "[1, 1]"}},
      {"reversed range",
       with_vary("vehicle.mass: {uniform: [1.2, 0.8]}"),
       {"campaign.vary.vehicle.mass.uniform", "[1.2, 0.8]"}},
      {"negative std",
       with_vary("vehicle.mass: {normal: [1, -0.1]}"),
       {"campaign.vary.vehicle.mass.normal[1]", "-0.1"}},
      {"negative sigma",
       with_vary("vehicle.mass: {lognormal: [0, -1]}"),
       {"campaign.vary.vehicle.mass.lognormal[1]"}},
      {"not a key",
       with_vary("vehicle.mas: {normal: [1, 0.1]}"),
       {"campaign.vary.vehicle.mas", "did you mean 'vehicle.mass'"}},
      {"not a key, nothing close",
       with_vary("wind.speed.of.light: {uniform: [0, 1]}"),
       {"campaign.vary.wind.speed.of.light", "not a numeric scenario key"}},
      {"drawn value invalid",
       neg,
       {"vehicle.mass", "flight " + std::to_string(first_bad) + ":", "fails validation"}},
      {"zero flights", "campaign: {base: paper-deadband, flights: 0}\n", {"campaign.flights"}},
      {"negative flights", "campaign: {base: paper-deadband, flights: -3}\n", {"campaign.flights"}},
      {"no flights", "campaign: {base: paper-deadband}\n", {"campaign.flights"}},
      {"unknown controller",
       "campaign: {base: paper-deadband, flights: 3, controllers: [astsmc, lqr]}\n",
       {"campaign.controllers[1]", "unknown controller 'lqr'"}},
      {"unknown metric",
       "campaign: {base: paper-deadband, flights: 3, success: {steady_rmse: 0.1}}\n",
       {"campaign.success.steady_rmse", "unknown metric", "did you mean 'steady_rmse_p'"}},
      {"element out of range",
       with_vary("vehicle.inertia[3]: {uniform: [0.004, 0.006]}"),
       {"campaign.vary.vehicle.inertia[3]", "out of range"}},
      {"non-numeric key",
       with_vary("controller.adaptation: {uniform: [0, 1]}"),
       {"campaign.vary.controller.adaptation", "not numeric"}},
      {"unknown campaign key",
       "campaign: {base: paper-deadband, flight: 3}\n",
       {"campaign.flight", "unknown key"}},
      {"unknown base",
       "campaign: {base: no-such-preset, flights: 3}\n",
       {"campaign.base", "no-such-preset"}},
      {"two distributions",
       with_vary("vehicle.mass: {uniform: [1, 2], normal: [1, 0.1]}"),
       {"campaign.vary.vehicle.mass", "more than one"}},
      {"varied twice",
       with_vary("vehicle.inertia: {uniform: [0.004, 0.006]}\n    vehicle.inertia[1]: "
                 "{uniform: [0.004, 0.006]}"),
       {"campaign.vary.vehicle.inertia[1]", "twice"}},
      {"max below min",
       with_vary("vehicle.mass: {uniform: [1, 2], min: 1.5, max: 1.2}"),
       {"campaign.vary.vehicle.mass.max"}},
      {"scale of a null",
       with_vary("controller.max_tilt: {scale: {uniform: [0.5, 1]}}"),
       {"campaign.vary.controller.max_tilt", "null"}},
  };
  for (const Bad& b : cases) {
    const fs::path file = dir / "bad.yaml";
    const fs::path out = dir / "out";
    test::write_text(file, b.yaml);
    const auto r =
        campaign(q(file) + " --out " + q(out) + " --quiet --no-plots --no-html " + kSets);
    EXPECT_EQ(r.exit_code, 2) << b.what << ": " << r.err;
    EXPECT_EQ(test::count_char(r.err, '\n'), 1u) << b.what << ": " << r.err;
    EXPECT_TRUE(r.err.starts_with("error: ")) << b.what << ": " << r.err;
    for (const std::string& e : b.expected)
      EXPECT_TRUE(contains(r.err, e)) << b.what << ": expected '" << e << "' in " << r.err;
    // Before any flight: nothing written.
    EXPECT_FALSE(fs::exists(out)) << b.what;
    EXPECT_TRUE(r.out.empty()) << b.what << ": " << r.out;
    fs::remove_all(out);
  }
}

}  // namespace
}  // namespace quadtwist
