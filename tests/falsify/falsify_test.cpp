// Falsification (docs/falsify.md): the designs, a problem whose answer a grid of runs maps
// (found by `auto`, and one with nothing to find), counterexamples that re-run bit for bit,
// --jobs and a kill + --resume byte-identical, and bad input naming the key.
#include "quadtwist/falsify/falsify.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "cli/campaign_cli_util.hpp"
#include "quadtwist/report/falsify.hpp"
#include "quadtwist/sim/simulator.hpp"

namespace quadtwist {
namespace {

namespace fs = std::filesystem;
using campaign_cli::Child;
using campaign_cli::spawn;
using campaign_cli::wait_exit;

/// The problem: the dead-band law on the helix for 8 s, its estimate of the mass and the
/// vehicle's drag searched; "within C of the helix from 5 s on".
std::string problem_text(double c, const std::string& algorithm, int budget, int runs,
                         const std::string& stop = "first") {
  return fmt::format(R"yaml(falsify:
  base: paper-deadband
  set: {{duration: 8}}
  requirements: {{near: "always[5, 8] (e_p <= {})", calm: "always (tilt_deg <= 60)"}}
  requirement: near
  search:
    controller.model.mass: [0.5, 1.5]
    vehicle.drag: [0, 1.5]
  optimizer: {{algorithm: {}, max_evaluations: {}, seed: 3}}
  runs: {}
  stop: {}
)yaml",
                     c, algorithm, budget, runs, stop);
}

falsify::Problem problem(double c, const std::string& algorithm, int budget, int runs,
                         const std::string& stop = "first") {
  return falsify::parse_problem(problem_text(c, algorithm, budget, runs, stop), "test.yaml", {});
}

/// The minimum robustness over an 11 × 11 grid of the box (the grid's own map of the answer).
double grid_minimum(const falsify::Problem& p, int* falsifying = nullptr) {
  double lo = std::numeric_limits<double>::infinity();
  int n = 0;
  for (int i = 0; i <= 10; ++i) {
    for (int j = 0; j <= 10; ++j) {
      const auto x = falsify::flown_values(p, {i / 10.0, j / 10.0});
      const double rho = falsify::evaluate(p, 0, x).rho[p.requirement_index];
      lo = std::min(lo, rho);
      n += rho < 0.0;
    }
  }
  if (falsifying != nullptr) *falsifying = n;
  return lo;
}

const falsify::Parallel kSequential = [](std::size_t n,
                                         const std::function<void(std::size_t)>& task) {
  for (std::size_t i = 0; i < n; ++i) task(i);
};

TEST(FalsifyDesigns, LatinHypercubeFillsEveryStratumOnceAndIsAFunctionOfTheSeed) {
  const std::int64_t n = 37;
  const auto a = falsify::latin_hypercube(5, n, 3);
  ASSERT_EQ(a.size(), 37u);
  for (std::size_t j = 0; j < 3; ++j) {
    std::set<int> strata;
    for (const auto& y : a) {
      ASSERT_GT(y[j], 0.0);
      ASSERT_LT(y[j], 1.0);
      strata.insert(static_cast<int>(std::floor(y[j] * static_cast<double>(n))));
    }
    EXPECT_EQ(strata.size(), 37u) << j;
  }
  EXPECT_EQ(falsify::latin_hypercube(5, n, 3), a);
  EXPECT_NE(falsify::latin_hypercube(6, n, 3), a);
  // Uniform points: point e does not depend on how many are asked.
  EXPECT_EQ(falsify::random_point(5, 11, 4), falsify::random_point(5, 11, 4));
  EXPECT_NE(falsify::random_point(5, 11, 4), falsify::random_point(5, 12, 4));
  EXPECT_EQ(falsify::auto_design_size(200, 5), 50);
  EXPECT_EQ(falsify::auto_design_size(8, 5), 8);
  EXPECT_EQ(falsify::auto_design_size(20, 5), 12);
}

TEST(Falsify, AutoFindsTheRegionAGridOfRunsMaps) {
  // At C = 1.6 cm only a corner of the box falsifies (a mass estimate near half the vehicle's).
  const falsify::Problem p = problem(0.016, "auto", 40, 10);
  int falsifying = 0;
  const double lo = grid_minimum(p, &falsifying);
  ASSERT_LT(lo, 0.0) << "the grid finds no falsifying point: the test's problem changed";
  ASSERT_LE(falsifying, 30) << "the falsifying region is not small (of 121 grid points)";
  int found = 0;
  for (std::int64_t r = 1; r <= p.runs; ++r) {
    const falsify::RunRecord rec = falsify::search(p, 0, r, kSequential);
    ASSERT_FALSE(rec.evaluations.empty());
    EXPECT_LE(rec.evaluations.size(), 40u);
    if (const auto f = rec.first_falsification(p.requirement_index)) {
      ++found;
      // stop: first — nothing after the first falsification is kept.
      EXPECT_EQ(*f, static_cast<std::int64_t>(rec.evaluations.size()));
      EXPECT_LT(rec.evaluations.back().rho[p.requirement_index], 0.0);
      EXPECT_NE(report::run_verdict(p, rec).find("falsified at evaluation"), std::string::npos);
    }
  }
  // Measured: auto falsifies in 10 of 10 runs at a budget of 40 (the grid needs 121 runs).
  EXPECT_GE(found, 9);
}

TEST(Falsify, NothingToFindSaysNotFalsifiedNeverHolds) {
  const falsify::Problem p = problem(0.03, "auto", 25, 3, "worst");
  const double lo = grid_minimum(p);
  ASSERT_GT(lo, 0.0) << "the grid falsifies: the test's problem changed";
  for (std::int64_t r = 1; r <= p.runs; ++r) {
    const falsify::RunRecord rec = falsify::search(p, 0, r, kSequential);
    EXPECT_EQ(rec.evaluations.size(), 25u);  // stop: worst spends the budget
    EXPECT_FALSE(rec.first_falsification(p.requirement_index));
    const double best = rec.evaluations[rec.best].rho[p.requirement_index];
    EXPECT_GE(best, 0.0);
    for (const auto& e : rec.evaluations) EXPECT_GE(e.rho[p.requirement_index], best);
    const std::string v = report::run_verdict(p, rec);
    EXPECT_NE(v.find("not falsified in 25 evaluations; closest ρ = "), std::string::npos) << v;
    EXPECT_EQ(v.find("holds"), std::string::npos) << v;
  }
}

TEST(Falsify, EveryAlgorithmKeepsTheBudgetAndTheBox) {
  for (const std::string& a : falsify::algorithm_names()) {
    const falsify::Problem p = problem(0.001, a, 12, 1, "worst");
    const falsify::RunRecord rec = falsify::search(p, 0, 1, kSequential);
    EXPECT_EQ(rec.evaluations.size(), 12u) << a;
    for (std::size_t i = 0; i < rec.evaluations.size(); ++i) {
      const auto& e = rec.evaluations[i];
      EXPECT_EQ(e.number, static_cast<std::int64_t>(i) + 1) << a;
      EXPECT_GE(e.values[0], 0.5) << a;
      EXPECT_LE(e.values[0], 1.5) << a;
      EXPECT_GE(e.values[1], 0.0) << a;
      EXPECT_LE(e.values[1], 1.5) << a;
      EXPECT_EQ(e.rho.size(), 2u);
    }
    // The same seed, the same search.
    const falsify::RunRecord again = falsify::search(p, 0, 1, kSequential);
    for (std::size_t i = 0; i < rec.evaluations.size(); ++i) {
      EXPECT_EQ(again.evaluations[i].values, rec.evaluations[i].values) << a;
    }
  }
}

TEST(Falsify, WholeSampleKeysAreRoundedToTheSampleTime) {
  const falsify::Problem p = falsify::parse_problem(R"yaml(falsify:
  base: paper-realistic
  set: {duration: 2}
  requirements: {calm: "always (tilt_deg <= 60)"}
  search:
    sensor_delay: {keys: [sensors.position.delay, sensors.velocity.delay], range: [0, 0.02]}
  optimizer: {max_evaluations: 3}
)yaml",
                                                    "t.yaml", {});
  ASSERT_TRUE(p.search[0].whole_samples);
  EXPECT_EQ(p.search[0].targets.size(), 2u);
  const auto x = falsify::flown_values(p, {0.4321});
  EXPECT_EQ(x[0], 0.009);  // 8.642 ms → 9 samples of 1 ms, written 0.009
  const Scenario sc = falsify::point_scenario(p, 0, x);
  EXPECT_EQ(sc.sensors.position.delay, 0.009);
  EXPECT_EQ(sc.sensors.velocity.delay, 0.009);
}

TEST(Falsify, AWindProfileIsSearchedAsThreeValuesPerKnot) {
  const falsify::Problem p = falsify::parse_problem(R"yaml(falsify:
  base: paper-deadband
  set: {duration: 2}
  requirements: {near: "always[1, 2] (e_p <= 0.05)"}
  search:
    wind.profile: {times: [0, 1.5], low: [-1, -2, -0.5], high: [1, 2, 0.5]}
    vehicle.drag: [0.1, 0.5]
)yaml",
                                                    "t.yaml", {});
  ASSERT_EQ(p.search.size(), 7u);
  EXPECT_EQ(p.search[0].name, "wind.profile.values[0][0]");
  EXPECT_EQ(p.search[5].name, "wind.profile.values[1][2]");
  EXPECT_EQ(p.search[4].lower, -2.0);
  EXPECT_EQ(p.search[4].upper, 2.0);
  EXPECT_EQ(p.search[6].name, "vehicle.drag");
  const std::vector<double> x = {0.1, -0.2, 0.3, 0.4, -0.5, 0.25, 0.2};
  const Scenario sc = falsify::point_scenario(p, 0, x);
  ASSERT_EQ(sc.wind.profile_times, (std::vector<double>{0.0, 1.5}));
  EXPECT_EQ(sc.wind.profile_values[0], Vec3(0.1, -0.2, 0.3));
  EXPECT_EQ(sc.wind.profile_values[1], Vec3(0.4, -0.5, 0.25));
  EXPECT_EQ(sc.vehicle.drag, 0.2);
  EXPECT_TRUE(sc.wind.active());
  try {
    (void)falsify::parse_problem(R"yaml(falsify:
  base: paper-deadband
  requirements: {near: "always (e_p <= 0.05)"}
  search:
    wind.profile: {times: [0, 1.5], low: [-1, 2, -0.5], high: [1, 2, 0.5]}
)yaml",
                                 "t.yaml", {});
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "falsify.search.wind.profile");
  }
}

std::map<std::string, std::string> files_of(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) out[fs::relative(e.path(), dir).string()] = test::read_text(e.path());
  }
  return out;
}

TEST(FalsifyCli, CounterexamplesReRunBitForBitAndJobsDoNotChangeAByte) {
  const fs::path dir = test::fresh_dir("falsify_jobs");
  const fs::path file = dir / "f.yaml";
  test::write_text(file, problem_text(0.016, "auto", 20, 3));
  const auto a = test::run_cli("falsify " + file.string() + " --out " + (dir / "a").string() +
                               " --jobs 1 --no-plots --no-html");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const auto b = test::run_cli("falsify " + file.string() + " --out " + (dir / "b").string() +
                               " --jobs 2 --no-plots --no-html -q");
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_NE(a.err.find("falsify astsmc run 1/3: "), std::string::npos) << a.err;
  const auto fa = files_of(dir / "a"), fb = files_of(dir / "b");
  ASSERT_EQ(fa.size(), fb.size());
  for (const auto& [name, text] : fa) EXPECT_EQ(fb.at(name), text) << name;
  EXPECT_FALSE(fs::exists(dir / "a" / "falsify.partial"));  // finished: no journal left
  // Every run's best point re-runs to the same robustness, bit for bit.
  const nlohmann::json s = nlohmann::json::parse(fa.at("summary.json"));
  const nlohmann::json& c = s["controllers"]["astsmc"];
  ASSERT_EQ(c["best"].size(), 3u);
  for (const auto& best : c["best"]) {
    const std::string yaml =
        (dir / "a" / fmt::format("counterexamples/astsmc-run{}.yaml", best["run"].get<int>()))
            .string();
    const auto r = test::run_cli("run " + yaml + " --out " + (dir / "rerun").string() +
                                 " --no-plots --no-timeseries");
    ASSERT_LE(r.exit_code, 3) << r.err;
    const nlohmann::json rs = nlohmann::json::parse(test::read_text(dir / "rerun/summary.json"));
    EXPECT_EQ(rs["requirements"]["near"]["robustness"], best["robustness"]) << yaml;
  }
  EXPECT_GE(c["falsified"].get<int>(), 2);
  EXPECT_NE(fa.at("report.md").find("| astsmc | "), std::string::npos);
}

TEST(FalsifyCli, KilledThenResumedEqualsAnUninterruptedRun) {
  const fs::path dir = test::fresh_dir("falsify_resume");
  const fs::path file = dir / "f.yaml";
  test::write_text(file, problem_text(0.001, "lhs", 60, 8, "worst"));
  const auto ref = test::run_cli("falsify " + file.string() + " --out " + (dir / "ref").string() +
                                 " --jobs 1 --no-plots -q");
  ASSERT_EQ(ref.exit_code, 0) << ref.err;
  const fs::path out = dir / "out";
  // Killed once three runs are in the journal, then resumed.
  {
    const Child c = spawn(
        {"falsify", file.string(), "--out", out.string(), "--jobs", "1", "-q", "--no-plots"}, dir);
    bool seen = false;
    for (int i = 0; i < 20000 && !seen; ++i) {
      seen = fs::exists(out / "falsify.partial" / "astsmc-run3.json");
      if (!seen) usleep(500);
    }
    ASSERT_TRUE(seen) << "the falsification ended before the kill";
    kill(c.pid, SIGKILL);
    EXPECT_EQ(wait_exit(c), 128 + SIGKILL);
  }
  const auto resumed = test::run_cli("falsify " + file.string() + " --out " + out.string() +
                                     " --jobs 2 --no-plots --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("runs already done"), std::string::npos) << resumed.err;
  for (const char* f : {"history.csv", "summary.json", "report.md"}) {
    EXPECT_EQ(test::read_text(out / f), test::read_text(dir / "ref" / f)) << f;
  }
  const auto res = test::run_cli("falsify " + file.string() + " --out " + out.string() +
                                 " --jobs 2 --no-plots -q --resume");
  EXPECT_EQ(res.exit_code, 2) << "a finished falsification has nothing to resume";
  EXPECT_NE(res.err.find("holds no falsification to resume"), std::string::npos) << res.err;
  // Another problem in the same folder is refused.
  test::write_text(file, problem_text(0.002, "lhs", 60, 8, "worst"));
  fs::create_directories(out / "falsify.partial");
  test::write_text(out / "falsify.partial" / "manifest.txt", "something else\n");
  const auto other = test::run_cli("falsify " + file.string() + " --out " + out.string() +
                                   " --resume -q --no-plots");
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_NE(other.err.find("holds a different falsification"), std::string::npos) << other.err;
}

struct BadCase {
  const char* what;
  const char* body;  ///< replaces the `search:` section and after
  const char* key;
  const char* reason;
};

TEST(FalsifyInput, BadInputNamesTheKey) {
  const std::string head = R"yaml(falsify:
  base: paper-deadband
  set: {duration: 4, vehicle.drag: 0.1}
  requirements: {near: "always[2, 4] (e_p <= 0.01)"}
)yaml";
  const BadCase cases[] = {
      {"unknown key", "  search: {vehicle.dragg: [0, 1]}\n", "falsify.search.vehicle.dragg",
       "vehicle.drag"},
      {"integer key", "  search: {output.decimation: [1, 5]}\n", "falsify.search.output.decimation",
       "integer key"},
      {"low >= high", "  search: {vehicle.mass: [2, 1]}\n", "falsify.search.vehicle.mass",
       "low must be less than high"},
      {"outside the range", "  search: {vehicle.mass: [-1, 2]}\n", "falsify.search.vehicle.mass",
       "outside the valid range"},
      {"searched and set", "  search: {vehicle.drag: [0, 1]}\n", "falsify.search.vehicle.drag",
       "both searched and set"},
      {"runs", "  search: {vehicle.mass: [0.9, 1.1]}\n  runs: 0\n", "falsify.runs", ""},
      {"budget", "  search: {vehicle.mass: [0.9, 1.1]}\n  optimizer: {max_evaluations: 0}\n",
       "falsify.optimizer.max_evaluations", ""},
      {"algorithm", "  search: {vehicle.mass: [0.9, 1.1]}\n  optimizer: {algorithm: randm}\n",
       "falsify.optimizer.algorithm", "did you mean 'random'"},
      {"requirement", "  search: {vehicle.mass: [0.9, 1.1]}\n  requirement: nearr\n",
       "falsify.requirement", "did you mean 'near'"},
      {"element", "  search: {\"vehicle.inertia[3]\": [0.01, 0.02]}\n",
       "falsify.search.vehicle.inertia[3]", "out of range"},
      {"list item", "  search: {\"faults[0].effectiveness\": [0.5, 1]}\n",
       "falsify.search.faults[0].effectiveness", ""},
      {"stop", "  search: {vehicle.mass: [0.9, 1.1]}\n  stop: never\n", "falsify.stop", ""},
  };
  for (const BadCase& c : cases) {
    try {
      (void)falsify::parse_problem(head + c.body, "bad.yaml", {});
      ADD_FAILURE() << c.what << ": accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), c.key) << c.what << ": " << e.what();
      EXPECT_NE(e.reason().find(c.reason), std::string::npos) << c.what << ": " << e.what();
    }
  }
  // A formula of this file is named as this file's key, with its caret.
  try {
    (void)falsify::parse_problem(
        "falsify:\n  base: paper-deadband\n  requirements: {bad: \"always (e_q <= 1)\"}\n"
        "  search: {vehicle.mass: [0.9, 1.1]}\n",
        "bad.yaml", {});
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "falsify.requirements.bad");
    EXPECT_NE(e.reason().find("^"), std::string::npos) << e.what();
  }
  // The CLI: exit 2, one line naming the file and the key.
  const fs::path dir = test::fresh_dir("falsify_bad");
  test::write_text(dir / "b.yaml", head + cases[1].body);
  const auto r =
      test::run_cli("falsify " + (dir / "b.yaml").string() + " --out " + (dir / "o").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("falsify.search.output.decimation"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace quadtwist
