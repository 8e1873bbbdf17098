// The writers of reproduce's sections 1–6 (include/quadtwist/report/reproduce_paper.hpp) on
// hand-built data: the three verdict texts, their console form, the console lines of claims
// 1–5, and claim 6's subsection (rows, percentages, "—" for a missing RMSE, both verdicts,
// figure links only with plots).
#include "quadtwist/report/reproduce_paper.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <string>

namespace quadtwist::report {
namespace {

TEST(ReproducePaperReport, ClaimVerdictTexts) {
  EXPECT_EQ(claim_verdict({true, true}), "**holds**");
  EXPECT_EQ(claim_verdict({true, false}), "**holds**");
  EXPECT_EQ(claim_verdict({false, true}),
            "**holds only in the as-printed model** (`coupling: none`)");
  EXPECT_EQ(claim_verdict({false, false}), "**does not hold**");
  EXPECT_EQ(plain(claim_verdict({false, true})),
            "holds only in the as-printed model (coupling: none)");
  EXPECT_EQ(plain("a **b** `c` **"), "a b c ");
}

TEST(ReproducePaperReport, ConsoleLinesOfClaimsOneToFive) {
  study::PaperStudy p;
  p.claim1 = {false, true};
  p.claim3 = {true, false};
  const std::vector<std::string> lines = paper_console(p);
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[0],
            "  claim 1 finite-time convergence of s:  holds only in the as-printed model "
            "(coupling: none)");
  EXPECT_EQ(lines[1], "  claim 2 faster than smc:               does not hold");
  EXPECT_EQ(lines[2], "  claim 3 more accurate than smc:        holds");
}

study::FlightStats stats(const std::string& name, std::int64_t n, std::int64_t ok, double low,
                         double high, double median) {
  study::FlightStats s;
  s.controller = name;
  s.flights = n;
  s.successes = ok;
  s.divergences = n - ok;
  s.wilson = {low, high};
  s.rmse_median = median;
  s.rmse_p95 = 2 * median;
  s.rmse_max = 3 * median;
  return s;
}

TEST(ReproducePaperReport, Claim6Markdown) {
  study::Claim6Study s;
  s.flights = 8;
  s.stats = {
      stats("astsmc, the paper's law", 8, 2, 0.071, 0.591, 0.0123456),
      stats("astsmc, dead band", 8, 8, 0.6756, 1.0, std::numeric_limits<double>::quiet_NaN())};
  s.verdict = study::Claim6Verdict::kDoesNotHold;
  s.dead_band_verdict = study::Claim6Verdict::kInconclusive;
  Claim6Files f;
  const std::string md = claim6_markdown(s, f);
  EXPECT_EQ(md.rfind("### Claim 6 — robust to disturbances and model uncertainty\n\n", 0), 0u);
  EXPECT_NE(md.find("campaign`, docs/campaigns.md): 8 flights of"), std::string::npos);
  EXPECT_NE(md.find("flies the same 8 draws"), std::string::npos);
  EXPECT_NE(md.find("at least 90 % of the flights"), std::string::npos);
  EXPECT_NE(md.find("| astsmc, the paper's law | 2/8 (25.0 %) | 7.1–59.1 % | 6 | 0.01235 | "
                    "0.02469 | 0.03704 |\n"),
            std::string::npos);
  EXPECT_NE(md.find("| astsmc, dead band | 8/8 (100.0 %) | 67.6–100.0 % | 0 | — | — | — |\n"),
            std::string::npos);
  EXPECT_NE(md.find("**Verdict: does not hold** for the paper's law; with the dead band the "
                    "same criterion gives: inconclusive."),
            std::string::npos);
  EXPECT_EQ(md.find("!["), std::string::npos);
  EXPECT_EQ(md.substr(md.size() - 3), ".\n\n");

  f.plots = true;
  f.figures = {{"cdf_steady_rmse", "campaign/others/figures/cdf_steady_rmse.png"}};
  const std::string with = claim6_markdown(s, f);
  EXPECT_EQ(with, md + "![cdf_steady_rmse](campaign/others/figures/cdf_steady_rmse.png)\n\n");
}

}  // namespace
}  // namespace quadtwist::report
