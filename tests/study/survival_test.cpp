// Which law survives (docs/campaigns.md#which-law-survives): margins from tallies, the widest
// contender per axis, "an adaptive law beats every fixed-gain law on every axis", and claim 6
// judged absolutely and relatively against smc — on constructed envelopes whose answers are
// worked out by hand.
#include "quadtwist/study/survival.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace quadtwist::study {
namespace {

/// A curve of 40 flights per value with these successes.
SurvivalCurve curve40(const std::vector<std::int64_t>& k) {
  return survival_curve(std::vector<std::int64_t>(k.size(), 40), k, 0.9);
}

TEST(Survival, MarginNeedsFortyOfFortyAndThePointMarginThirtySix) {
  // Wilson low of 40/40 is 0.912, of 39/40 0.871: only 40/40 clears 0.9. Point margin: ≥ 36.
  const SurvivalCurve c = curve40({40, 40, 39, 40, 36, 35});
  EXPECT_EQ(c.m.margin, 1) << "39/40 at index 2 stops the margin, later 40/40 does not help";
  EXPECT_EQ(c.m.point_margin, 4);
  EXPECT_NEAR(c.low[0], 0.9124, 1e-4);
  EXPECT_DOUBLE_EQ(c.rate[2], 39.0 / 40.0);
  EXPECT_EQ(curve40({39, 40}).m.margin, -1);
}

SurvivalTable table(const std::vector<std::vector<SurvivalCurve>>& by_sweep,
                    const std::vector<std::string>& names, const std::vector<bool>& adaptive) {
  SurvivalTable t;
  t.contenders = names;
  t.adaptive = adaptive;
  t.criteria = {"flies"};
  for (std::size_t s = 0; s < by_sweep.size(); ++s) {
    t.sweeps.push_back("axis" + std::to_string(s));
    std::vector<std::string> v;
    for (std::size_t k = 0; k < by_sweep[s][0].flights.size(); ++k) v.push_back(std::to_string(k));
    t.values.push_back(v);
  }
  t.curves = {by_sweep};
  return t;
}

TEST(Survival, WidestComparesMarginsThenPointMarginsAndKeepsTies) {
  const SurvivalTable t = table({{curve40({40, 40, 30}), curve40({40, 40, 37}),
                                  curve40({40, 40, 38}), curve40({40, 20, 20})}},
                                {"a", "b", "c", "d"}, {true, true, false, false});
  EXPECT_EQ(widest(t, 0, 0), (std::vector<std::size_t>{1, 2})) << "margin 1, point margin 2";
  EXPECT_EQ(margin_text(t, 0, t.at(0, 0, 3).m.margin), "0");
  EXPECT_EQ(margin_text(t, 0, -1), "none");
}

TEST(Survival, AnAdaptiveWinnerMustBeatEveryFixedGainLawOnEveryAxis) {
  // a beats f on axis 0 and ties on axis 1: no winner; b beats f on both: the winner.
  const SurvivalTable t =
      table({{curve40({40, 40, 40}), curve40({40, 40, 40}), curve40({40, 30, 30})},
             {curve40({40, 20}), curve40({40, 40}), curve40({40, 20})}},
            {"a", "b", "f"}, {true, true, false});
  EXPECT_FALSE(beats(t.at(0, 1, 0), t.at(0, 1, 2)));
  EXPECT_EQ(adaptive_winners(t, 0), (std::vector<std::size_t>{1}));
  // With no fixed-gain contender there is nothing to beat.
  const SurvivalTable only = table({{curve40({40})}}, {"a"}, {true});
  EXPECT_TRUE(adaptive_winners(only, 0).empty());
}

TEST(Survival, MoreRobustThanSmcFollowsMarginsThenWilsonOverlap) {
  const SurvivalCurve smc = curve40({40, 40, 20});  // margin 1
  // Reaches as far and equals smc at smc's margin (what follows does not count): robust.
  EXPECT_TRUE(more_robust_than(curve40({40, 40, 0}), smc));
  // Reaches further: robust.
  EXPECT_TRUE(more_robust_than(curve40({40, 40, 40}), smc));
  // Stops earlier: not.
  EXPECT_FALSE(more_robust_than(curve40({40, 30, 40}), smc));
  // Two nones: the first value decides, by overlap: 30/40 vs 10/40 do not overlap.
  const SurvivalCurve smc_none = curve40({10, 0});
  EXPECT_FALSE(more_robust_than(curve40({1, 40}), smc_none)) << "1/40 is below 10/40, apart";
  EXPECT_TRUE(more_robust_than(curve40({8, 0}), smc_none)) << "8/40 and 10/40 overlap";
  EXPECT_TRUE(more_robust_than(curve40({30, 0}), smc_none));
  // A margin against smc's none: reaches further.
  EXPECT_TRUE(more_robust_than(curve40({40, 0}), smc_none));
}

TEST(Survival, AbsoluteVerdictByTheWilsonInterval) {
  EXPECT_EQ(absolute_verdict(40, 40), "holds");
  EXPECT_EQ(absolute_verdict(39, 40), "inconclusive");
  EXPECT_EQ(absolute_verdict(30, 40), "does not hold");  // high 0.86 < 0.9
  EXPECT_EQ(absolute_verdict(0, 2), "does not hold");
}

}  // namespace
}  // namespace quadtwist::study
