// The numbers behind reproduce's claims 1–6 (include/quadtwist/study/reproduce_paper.hpp,
// reproduce_claim6.hpp) on hand-built runs: λ1 at a time, the late growth (≈ 0.25 for a
// linear gain, ≈ 0 for a constant or falling one, the worst axis), the 5 % rule of
// "settles faster", max |s| in the last second, the chattering factor and ratio, the nine
// runs' records, and claim 6's Wilson verdict and campaign file.
#include "quadtwist/study/reproduce_paper.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "quadtwist/campaign/campaign.hpp"
#include "quadtwist/study/reproduce_claim6.hpp"

namespace quadtwist::study {
namespace {

constexpr double kDt = 0.01;

double zero(double) { return 0.0; }

/// A run whose λ1 on `axis` follows lambda(t) (the other axes `other`) and whose max |s| on
/// the position axes follows s(t), logged every kDt for `duration` seconds.
RunRecord run_with(
    double duration, const std::function<double(double)>& lambda,
    const std::function<double(double)>& s = [](double) { return 0.0; }, int axis = 0,
    double other = 1.0) {
  RunRecord r;
  Vec6 l_max = Vec6::Constant(other);
  const auto rows = static_cast<std::int64_t>(std::llround(duration / kDt));
  for (std::int64_t k = 0; k < rows; ++k) {
    const double t = static_cast<double>(k) * kDt;
    ControlOutput c;
    c.lambda1 = Vec6::Constant(other);
    c.lambda1[axis] = lambda(t);
    c.s = Vec6::Zero();
    c.s[1] = s(t);
    l_max[axis] = std::max(k == 0 ? c.lambda1[axis] : l_max[axis], c.lambda1[axis]);
    r.windows.on_row(k, t, Vec12::Zero(), c);
  }
  r.result.metrics.lambda1_max = l_max;
  r.result.metrics.lambda1_final = Vec6::Constant(other);
  return r;
}

RunRecord settling(std::optional<double> t, bool ok = true) {
  RunRecord r;
  r.result.metrics.settling_time = t;
  r.result.status = ok ? RunStatus::kOk : RunStatus::kDiverged;
  return r;
}

RunRecord chattering(const Vec4& c) {
  RunRecord r;
  r.result.metrics.chattering = c;
  return r;
}

TEST(ReproducePaper, Lambda1AtReadsTheLastSampleOfTheWindowContainingT) {
  const RunRecord r = run_with(10.0, [](double t) { return 2.0 * t; });
  EXPECT_NEAR(lambda1_at(r, 4.5), 2.0 * 4.99, 1e-9);
  EXPECT_NEAR(lambda1_at(r, 0.0), 2.0 * 0.99, 1e-9);
  EXPECT_NEAR(lambda1_at(r, -3.0), 2.0 * 0.99, 1e-9);  // before the run: the first window
  EXPECT_NEAR(lambda1_at(r, 9.99), 2.0 * 9.99, 1e-9);
  EXPECT_DOUBLE_EQ(lambda1_at(r, 4.5, 1), 1.0);
  EXPECT_TRUE(std::isnan(lambda1_at(r, 10.0)));  // the run did not get there
  EXPECT_TRUE(std::isnan(lambda1_at(RunRecord(), 0.5)));
}

TEST(ReproducePaper, LateGrowthIsAQuarterForALinearGainAndZeroForASettledOne) {
  EXPECT_NEAR(late_growth(run_with(20.0, [](double t) { return 3.0 * t; })), 0.25, 0.01);
  EXPECT_NEAR(late_growth(run_with(40.0, [](double t) { return 1.0 + t; })), 0.25, 0.01);
  EXPECT_NEAR(late_growth(run_with(20.0, [](double) { return 7.0; })), 0.0, 1e-12);
  // Oscillating around a level averages out.
  const double osc = late_growth(
      run_with(20.0, [](double t) { return 5.0 + std::sin(2.0 * 3.14159265358979 * t / 0.7); }));
  EXPECT_LT(osc, 0.05);
  // A falling gain is no growth.
  EXPECT_DOUBLE_EQ(late_growth(run_with(20.0, [](double t) { return 30.0 - t; })), 0.0);
}

TEST(ReproducePaper, LateGrowthTakesTheWorstPositionAxisOnly) {
  EXPECT_NEAR(late_growth(run_with(
                  20.0, [](double t) { return t; }, zero, 2)),
              0.25, 0.01);
  // An attitude axis growing does not count.
  EXPECT_DOUBLE_EQ(late_growth(run_with(
                       20.0, [](double t) { return t; }, zero, 3)),
                   0.0);
}

TEST(ReproducePaper, LateGrowthNeedsFourWindows) {
  EXPECT_TRUE(std::isnan(late_growth(run_with(3.0, [](double t) { return t; }))));
  EXPECT_FALSE(std::isnan(late_growth(run_with(4.0, [](double t) { return t; }))));
}

TEST(ReproducePaper, SettlesFasterNeedsFivePercent) {
  EXPECT_TRUE(settles_faster(settling(1.0), settling(1.06)));
  EXPECT_FALSE(settles_faster(settling(1.0), settling(1.04)));  // a few samples: no difference
  EXPECT_FALSE(settles_faster(settling(1.06), settling(1.0)));
  EXPECT_TRUE(settles_faster(settling(5.0), settling(std::nullopt)));  // b never settles
  EXPECT_FALSE(settles_faster(settling(std::nullopt), settling(1.0)));
  EXPECT_FALSE(settles_faster(settling(std::nullopt), settling(std::nullopt)));
  EXPECT_FALSE(settles_faster(settling(0.5, false), settling(1.0)));  // diverged
}

TEST(ReproducePaper, MaxAbsSInTheLastSecond) {
  const RunRecord r = run_with(
      5.0, [](double) { return 1.0; }, [](double t) { return t < 4.0 ? 9.0 : -(t - 3.0); });
  EXPECT_NEAR(max_abs_s_last_second(r), 1.99, 1e-9);
  EXPECT_EQ(max_abs_s_last_second(RunRecord()), std::numeric_limits<double>::infinity());
}

TEST(ReproducePaper, LessChatteringOnEveryInput) {
  const RunRecord a = chattering(Vec4(1, 2, 3, 4));
  EXPECT_TRUE(less_chattering(a, chattering(Vec4(2, 4, 6, 8)), 2.0));
  EXPECT_FALSE(less_chattering(a, chattering(Vec4(2, 4, 6, 7.9)), 2.0));
  EXPECT_TRUE(less_chattering(a, chattering(Vec4(2, 4, 6, 7.9)), 1.5));
  EXPECT_FALSE(
      less_chattering(chattering(Vec4(1, std::nan(""), 1, 1)), chattering(Vec4(9, 9, 9, 9)), 2.0));
  const Vec4 ratio = chattering_ratio(a, chattering(Vec4(2, 3, 12, 2)));
  EXPECT_DOUBLE_EQ(ratio[0], 2.0);
  EXPECT_DOUBLE_EQ(ratio[1], 1.5);
  EXPECT_DOUBLE_EQ(ratio[2], 4.0);
  EXPECT_DOUBLE_EQ(ratio[3], 0.5);
}

TEST(ReproducePaper, TheNineRunsInPaperRunOrder) {
  const std::vector<RunRecord> runs = paper_runs({"duration=2"}, "out");
  ASSERT_EQ(runs.size(), static_cast<std::size_t>(kPaperRunCount));
  EXPECT_EQ(runs[kEq1Astsmc].label, "paper-eq1 · astsmc");
  EXPECT_EQ(runs[kDeadbandAstsmc].label, "paper-deadband · astsmc");
  EXPECT_EQ(runs[kPaperSmc].dir, std::filesystem::path("out/runs/paper/smc"));
  EXPECT_EQ(runs[kEq1Pid].dir, std::filesystem::path("out/runs/paper-eq1/pid"));
  EXPECT_EQ(runs[kEq1Smc].loaded.scenario.controller.type, ControllerType::kSmc);
  EXPECT_EQ(runs[kPaperStsmc].loaded.scenario.controller.type, ControllerType::kStsmc);
  EXPECT_EQ(runs[kEq1Astsmc].loaded.scenario.coupling, Coupling::kNone);
  EXPECT_EQ(runs[kPaperAstsmc].loaded.scenario.coupling, Coupling::kAttitude);
  for (const RunRecord& r : runs) EXPECT_DOUBLE_EQ(r.loaded.scenario.duration, 2.0);
  // The controller is set after the overrides.
  EXPECT_EQ(paper_runs({"controller.type=pid"}, "o")[kPaperSmc].loaded.scenario.controller.type,
            ControllerType::kSmc);
  EXPECT_THROW((void)paper_runs({"no.such.key=1"}, "o"), InputError);
}

FlightStats wilson(double low, double high) {
  FlightStats s;
  s.wilson.low = low;
  s.wilson.high = high;
  return s;
}

TEST(ReproduceClaim6, VerdictFromTheWilsonInterval) {
  EXPECT_EQ(claim6_verdict(wilson(0.91, 0.99)), Claim6Verdict::kHolds);
  EXPECT_EQ(claim6_verdict(wilson(0.9, 0.99)), Claim6Verdict::kHolds);
  EXPECT_EQ(claim6_verdict(wilson(0.7, 0.89)), Claim6Verdict::kDoesNotHold);
  EXPECT_EQ(claim6_verdict(wilson(0.7, 0.9)), Claim6Verdict::kInconclusive);
  EXPECT_EQ(claim6_verdict(wilson(0.85, 0.95)), Claim6Verdict::kInconclusive);
  EXPECT_EQ(to_string(Claim6Verdict::kHolds), "holds");
  EXPECT_EQ(to_string(Claim6Verdict::kDoesNotHold), "does not hold");
  EXPECT_EQ(to_string(Claim6Verdict::kInconclusive), "inconclusive");
}

TEST(ReproduceClaim6, TheCampaignFileParses) {
  const campaign::Campaign c = campaign::parse_campaign(claim6_campaign_text(7, "astsmc, smc"),
                                                        "claim 6", {"duration=0.5"}, false);
  EXPECT_EQ(c.flights, 7);
  EXPECT_EQ(c.seed, 2026u);
  ASSERT_EQ(c.controllers.size(), 2u);
  EXPECT_EQ(c.controllers[1], "smc");
  EXPECT_EQ(c.vary.size(), 5u);
}

// Claim 6 draws exactly what campaigns/realistic.yaml draws: the same keys in the same order
// with the same distributions (the file is the one source).
TEST(ReproduceClaim6, TheDrawsAreThoseOfTheRealisticCampaignFile) {
  const campaign::Campaign mine =
      campaign::parse_campaign(claim6_campaign_text(7, "astsmc"), "claim 6", {}, false);
  std::ifstream in(std::string(QUADTWIST_SOURCE_DIR) + "/campaigns/realistic.yaml");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const campaign::Campaign file =
      campaign::parse_campaign(text, "campaigns/realistic.yaml", {}, false);
  ASSERT_EQ(mine.vary.size(), file.vary.size());
  for (std::size_t i = 0; i < file.vary.size(); ++i) {
    const campaign::VaryKey &a = mine.vary[i], &b = file.vary[i];
    EXPECT_EQ(a.path, b.path);
    EXPECT_EQ(a.dist.kind, b.dist.kind) << b.path;
    EXPECT_EQ(a.dist.a, b.dist.a) << b.path;
    EXPECT_EQ(a.dist.b, b.dist.b) << b.path;
    EXPECT_EQ(a.dist.scale, b.dist.scale) << b.path;
    EXPECT_EQ(a.size, b.size) << b.path;
  }
  EXPECT_EQ(file.vary.size(), 5u);
  // Re-indented for section 8's tuning file: `vary:` at 6 spaces, its keys at 8, no comments.
  const std::string y = realistic_uncertainty_yaml(6);
  EXPECT_EQ(y.rfind("      vary:\n", 0), 0u) << y;
  EXPECT_NE(y.find("\n        vehicle.inertia:"), std::string::npos) << y;
  EXPECT_EQ(y.find('#'), std::string::npos) << y;
}

}  // namespace
}  // namespace quadtwist::study
