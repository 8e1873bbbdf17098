// `reproduce` section 10, the worst world for each law (study/reproduce_worst.hpp): the margin
// box of a contender from section 9's margins (from the base value to the margin, the delays
// tied, the two mass sweeps one value, an axis without a margin left out), the requirement over
// the steady window, a contender without margins not searched, and the section's verdict.
#include "quadtwist/study/reproduce_worst.hpp"

#include <gtest/gtest.h>

#include "quadtwist/report/reproduce_sections.hpp"

namespace quadtwist::study {
namespace {

/// Section 9's data with every margin −1 except those given: (sweep, contender) → index.
SurvivalSectionData with_margins(const campaign::Campaign& c,
                                 const std::map<std::pair<std::size_t, std::size_t>, int>& m) {
  SurvivalSectionData d;
  d.skipped = false;
  SurvivalTable& t = d.table;
  t.contenders = c.controllers;
  t.criteria = {"tracks", "flies"};
  for (const campaign::Sweep& sw : c.sweeps) t.sweeps.push_back(sw.label);
  t.curves.assign(2, std::vector<std::vector<SurvivalCurve>>(
                         c.sweeps.size(), std::vector<SurvivalCurve>(c.controllers.size())));
  for (auto& per_sweep : t.curves) {
    for (auto& per_contender : per_sweep) {
      for (SurvivalCurve& curve : per_contender) curve.m.margin = -1;
    }
  }
  for (const auto& [k, v] : m) t.curves[0][k.first][k.second].m.margin = v;
  d.tracks = 0;
  d.flies = 1;
  return d;
}

TEST(ReproduceWorst, TheBoxRunsFromTheBaseToEachMarginAndTheVerdictSaysWhatWasFound) {
  ReproduceOptions o;
  o.survival_flights = 2;
  o.sets = {"duration=2", "metrics.steady_after=1"};
  o.falsify_budget = 6;
  SurvivalRuns r;
  r.skipped = false;
  r.plan = survival_plan(o);
  const campaign::Campaign& c = r.plan.campaign;
  ASSERT_EQ(c.sweeps.size(), 7u);
  const std::size_t dual = 2;
  ASSERT_EQ(c.controllers[dual], "dual-layer");
  // Sweeps: lag [0 … 0.08] (base 0.02 at 2), delays [0, 0.005, 0.01, 0.02] (base 0.005 at 1),
  // w20 (base at 1), drag (base 0.4 at 2), mass down, mass up (base 1 at 0), rotor 2 (base 1).
  const SurvivalSectionData d = with_margins(c, {{{0, dual}, 4},
                                                 {{1, dual}, 3},
                                                 {{2, dual}, 1},
                                                 {{3, dual}, 3},
                                                 {{4, dual}, 3},
                                                 {{5, dual}, 4}});
  const WorstContender w = worst_problem(o, r, d, dual);
  ASSERT_TRUE(w.searched);
  const falsify::Problem& p = w.problem;
  EXPECT_EQ(p.formula, "always[1, 2] (e_p <= 0.05) and always (tilt_deg <= 60)");
  EXPECT_EQ(p.controllers, (std::vector<std::string>{"dual-layer"}));
  EXPECT_EQ(p.algorithm, "auto");
  EXPECT_EQ(p.max_evaluations, 6);
  ASSERT_EQ(p.search.size(), 4u);  // w20's margin is its base value; rotor 2 has none
  EXPECT_EQ(p.search[0].name, "actuators.time_constant");
  EXPECT_EQ(p.search[0].lower, 0.02);
  EXPECT_EQ(p.search[0].upper, 0.05);
  EXPECT_EQ(p.search[1].name, "sensor_delay");
  EXPECT_EQ(p.search[1].targets.size(), 3u);
  EXPECT_TRUE(p.search[1].whole_samples);
  EXPECT_EQ(p.search[1].lower, 0.005);
  EXPECT_EQ(p.search[1].upper, 0.02);
  EXPECT_EQ(p.search[2].name, "vehicle.drag");
  EXPECT_EQ(p.search[2].upper, 0.6);
  EXPECT_EQ(p.search[3].name, "controller.model.mass");
  EXPECT_EQ(p.search[3].lower, 0.7);  // the low margin of the mass-down sweep
  EXPECT_EQ(p.search[3].upper, 1.4);  // and the high of the mass-up sweep
  // The base point: the study's base with the start at the origin and seed 1.
  const Scenario sc = falsify::point_scenario(p, 0, {0.02, 0.005, 0.4, 1.0});
  EXPECT_EQ(sc.actuators.time_constant, 0.02);
  EXPECT_EQ(sc.initial_state.position, Vec3::Zero());
  EXPECT_EQ(sc.seed, 1u);
  EXPECT_EQ(sc.faults.size(), 1u);
  // A contender without margins is not searched.
  EXPECT_FALSE(worst_problem(o, r, d, 0).searched);
  // The section, from a search of the box.
  WorstRuns runs;
  runs.skipped = false;
  runs.budget = 6;
  runs.formula = p.formula;
  WorstContender searched = w;
  const falsify::Parallel seq = [](std::size_t n, const std::function<void(std::size_t)>& t) {
    for (std::size_t i = 0; i < n; ++i) t(i);
  };
  searched.run = falsify::search(p, 0, 1, seq);
  EXPECT_LE(searched.run.evaluations.size(), 6u);
  searched.rho_base = 0.01;
  searched.rho_alone = {0.02, 0.03};
  runs.contenders = {worst_problem(o, r, d, 0), searched};
  const std::string md = report::worst_text(runs).markdown;
  EXPECT_NE(md.find("## 10. The worst world for each law"), std::string::npos);
  EXPECT_NE(md.find("| dual-layer | `actuators.time_constant` 0.02–0.05, `sensor_delay` "
                    "0.005–0.02, `vehicle.drag` 0.4–0.6, `controller.model.mass` 0.7–1.4 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("Not searched (no margin): paper."), std::string::npos) << md;
  const bool falsified = searched.falsified();
  EXPECT_NE(md.find(falsified ? "Broken by a combination inside their own margins"
                              : "Not falsified in 6 evaluations"),
            std::string::npos)
      << md;
}

}  // namespace
}  // namespace quadtwist::study
