// `quadtwist campaign` interrupted and resumed (docs/campaigns.md): a SIGKILLed (even mid-write) or
// Ctrl-C'd campaign resumed with --resume gives byte-identical outputs to an uninterrupted run;
// --resume without a campaign is refused; MPI ranks give the outputs of one thread; bad input is
// one line naming the key, exit 2, before any flight.
#include <gtest/gtest.h>

#include "cli/campaign_cli_util.hpp"

namespace quadtwist::campaign_cli {
namespace {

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
#ifndef QUADTWIST_MPI_PLUGIN
  GTEST_SKIP() << "quadtwist is built without MPI";
#endif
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

TEST(CampaignCli, NoCommandLoadsMpiAtStartUp) {
  // docs/performance.md#start-up: MPI is in the module quadtwist-mpi.so, opened under a
  // launcher only, so the binary itself does not need libmpi.
  const int status =
      std::system(("ldd '" + std::string(QUADTWIST_BIN) + "' | grep -q libmpi").c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 1) << "quadtwist links libmpi";
}

TEST(CampaignCli, ALauncherWithoutTheMpiModuleIsOneLineAndExit2) {
#ifndef QUADTWIST_MPI_PLUGIN
  GTEST_SKIP() << "quadtwist is built without MPI";
#endif
  // A copy of the binary in a folder without the module, told by the environment that mpirun
  // started it: the campaign must not run as K independent copies writing one --out.
  const test::TempDir dir("campaign_no_module");
  const fs::path bin = dir / "quadtwist";
  fs::copy_file(QUADTWIST_BIN, bin);
  fs::permissions(bin, fs::perms::owner_all);
  const fs::path file = dir / "c.yaml";
  test::write_text(file, campaign_yaml(3));
  const std::string cmd = "OMPI_COMM_WORLD_SIZE=2 '" + bin.string() + "' campaign " + q(file) +
                          " --out " + q(dir / "out") + " --quiet --no-plots --no-html " + kSets +
                          " >" + q(dir / "log") + " 2>&1";
  const int status = std::system(cmd.c_str());
  const std::string log = test::read_text(dir / "log");
  ASSERT_TRUE(WIFEXITED(status)) << log;
  EXPECT_EQ(WEXITSTATUS(status), 2) << log;
  EXPECT_EQ(test::count_char(log, '\n'), 1u) << log;
  EXPECT_TRUE(contains(log, "quadtwist-mpi.so")) << log;
  EXPECT_TRUE(contains(log, (dir / "quadtwist-mpi.so").string())) << log;
  EXPECT_FALSE(fs::exists(dir / "out" / "flights.partial.jsonl")) << "flights ran";
  // And its help says so before anyone starts mpirun.
  const std::string help_cmd = "'" + bin.string() + "' campaign --help >" + q(dir / "help");
  ASSERT_EQ(std::system(help_cmd.c_str()), 0);
  EXPECT_TRUE(contains(test::read_text(dir / "help"), "will stop with exit code 2"));
}

TEST(CampaignCli, HelpNamesTheMpiModule) {
  const auto r = campaign("--help");
  ASSERT_EQ(r.exit_code, 0) << r.err;
#ifdef QUADTWIST_MPI_PLUGIN
  EXPECT_TRUE(contains(r.out, std::string("MPI: under mpirun or srun the flights are shared "
                                          "among the ranks (module ") +
                                  QUADTWIST_MPI_PLUGIN + ")"))
      << r.out;
#else
  EXPECT_TRUE(contains(r.out, "MPI: this build has none")) << r.out;
#endif
}

// --- Lanes ---------------------------------------------------------------------------------

TEST(CampaignCli, NoLanesGivesTheSameFiles) {
  // docs/performance.md#lanes: flights fly in SIMD lane groups unless --no-lanes. This campaign
  // draws two gains, so some neighbours share a group and some fly alone; pid diverges on some.
  const test::TempDir dir("campaign_lanes");
  const fs::path file = dir / "c.yaml";
  test::write_text(file, campaign_yaml(15));
  const auto lanes = campaign(q(file) + " --out " + q(dir / "lanes") +
                              " --jobs 2 --quiet --no-plots --no-html " + kSets);
  ASSERT_EQ(lanes.exit_code, 0) << lanes.err;
  const auto alone = campaign(q(file) + " --out " + q(dir / "alone") +
                              " --jobs 2 --quiet --no-plots --no-html --no-lanes " + kSets);
  ASSERT_EQ(alone.exit_code, 0) << alone.err;
  for (const char* f : {"flights.csv", "summary.json", "report.md"}) {
    EXPECT_TRUE(test::read_text(dir / "lanes" / f) == test::read_text(dir / "alone" / f)) << f;
  }
  expect_same_outputs(dir / "lanes", dir / "alone");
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
}  // namespace quadtwist::campaign_cli
