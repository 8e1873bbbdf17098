// The data of `reproduce` sections 7, 8 and 9 (study/reproduce_realistic.hpp,
// study/reproduce_tuned.hpp, study/reproduce_survival.hpp), in process: the realistic world's
// outcome thresholds and its plan, the tuned claims' criteria, the section-8 tuning file, and
// section 9's small form of the compiled-in study file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "quadtwist/study/reproduce_realistic.hpp"
#include "quadtwist/study/reproduce_survival.hpp"
#include "quadtwist/study/reproduce_tuned.hpp"

namespace quadtwist::study {
namespace {

RunRecord run(double rmse, double tilt, bool ok = true) {
  RunRecord r;
  r.result.status = ok ? RunStatus::kOk : RunStatus::kDiverged;
  r.result.metrics.steady_samples = 10;
  r.result.metrics.axes[0].rmse_steady = rmse;
  r.result.metrics.max_tilt_deg = tilt;
  return r;
}

TEST(ReproduceRealistic, TracksUpToFiveCentimetresAndSixtyDegreesInclusive) {
  EXPECT_EQ(realistic_outcome(run(0.05, 60.0)), RealisticOutcome::kTracks);
  EXPECT_EQ(realistic_outcome(run(0.0500001, 10.0)), RealisticOutcome::kLoses);
  EXPECT_EQ(realistic_outcome(run(0.01, 60.001)), RealisticOutcome::kLoses);
  EXPECT_EQ(realistic_outcome(run(0.01, 10.0, false)), RealisticOutcome::kDiverges);
  RunRecord none = run(0.0, 0.0);
  none.result.metrics.steady_samples = 0;  // no steady window: RMSE +∞
  EXPECT_EQ(realistic_outcome(none), RealisticOutcome::kLoses);
}

TEST(ReproduceRealistic, PlanPutsTheUserSetsFirstAndEachRunInItsFolder) {
  ReproduceOptions o;
  o.out = "/tmp/qt-plan";
  o.sets = {"duration=3", "controller.mu=0.5"};
  const RealisticRuns p = realistic_plan(o);
  const std::size_t nc = realistic_controllers().size();
  ASSERT_EQ(nc, 5U);
  ASSERT_EQ(p.main.size(), 2 * nc);
  ASSERT_EQ(p.removed.size(), realistic_removals().size() * nc);
  ASSERT_EQ(p.added.size(), realistic_additions().size() * nc);
  EXPECT_EQ(realistic_removals().front().key, "none");
  EXPECT_EQ(realistic_additions().front().key, "none");
  EXPECT_EQ(p.main[nc + 1].dir,
            std::filesystem::path("/tmp/qt-plan/runs/paper-realistic/astsmc-deadband"));
  EXPECT_EQ(p.main[nc + 1].label, "paper-realistic · astsmc, dead band");
  EXPECT_EQ(p.main[1].colour_key, "astsmc-deadband");
  EXPECT_EQ(p.main[0].colour_key, "");
  EXPECT_DOUBLE_EQ(p.main[0].loaded.scenario.duration, 3.0);
  // The controller's own sets come last: the paper's law keeps μ = 0, the dead band 0.05.
  EXPECT_DOUBLE_EQ(p.main[0].loaded.scenario.controller.mu[0], 0.0);
  EXPECT_DOUBLE_EQ(p.main[1].loaded.scenario.controller.mu[0], 0.05);
  // removed[v·c + i]: variant 1 (no motor lag) for pid.
  const RunRecord& lag_pid = p.removed[1 * nc + 4];
  EXPECT_EQ(lag_pid.dir, std::filesystem::path("/tmp/qt-plan/runs/realistic-without/lag/pid"));
  EXPECT_EQ(lag_pid.label, "without lag · pid");
  EXPECT_EQ(lag_pid.loaded.scenario.controller.type, ControllerType::kPid);
  EXPECT_EQ(p.added[2 * nc].scenario, "paper-wind") << "the wind addition flies paper-wind";
  EXPECT_EQ(p.added[2 * nc].dir,
            std::filesystem::path("/tmp/qt-plan/runs/ideal-plus/wind/astsmc-paper"));
}

TEST(ReproduceTuned, ClaimsUseTheirCriteria) {
  TunedSectionData d;
  d.astsmc.settling_median = 0.95;
  d.smc.settling_median = 1.0;
  d.astsmc.rmse_median_all = 0.02;
  d.smc.rmse_median_all = 0.02;
  for (int u = 0; u < 4; ++u) {
    d.astsmc.chattering_median[u] = 1.0;
    d.smc.chattering_median[u] = 2.0;
  }
  d.astsmc.successes = 8;
  d.astsmc.flights = 8;
  judge_tuned_claims(d);
  EXPECT_TRUE(d.claim2) << "exactly 5 % earlier is enough";
  EXPECT_FALSE(d.claim3) << "equal RMSE is not lower";
  EXPECT_TRUE(d.claim4) << "exactly half on every input";
  EXPECT_EQ(d.claim6, "inconclusive") << "8 of 8: Wilson 95 % low ≈ 0.68";
  d.astsmc.settling_median = 0.951;
  d.astsmc.rmse_median_all = 0.019;
  d.astsmc.chattering_median[3] = 1.01;
  d.astsmc.successes = 0;
  judge_tuned_claims(d);
  EXPECT_FALSE(d.claim2);
  EXPECT_TRUE(d.claim3);
  EXPECT_FALSE(d.claim4) << "u4 is more than half of smc's";
  EXPECT_EQ(d.claim6, "does not hold");
  // An infinite median (no steady samples) never wins claim 3.
  d.astsmc.rmse_median_all = std::numeric_limits<double>::infinity();
  judge_tuned_claims(d);
  EXPECT_FALSE(d.claim3);
}

TEST(ReproduceTuned, TheTuningFileHasTheSectionsBudgetAndFlights) {
  const tune::Tuning t = tune::parse_tuning(tuned_section_tuning_text(3), "section 8", {},
                                            tuned_section_controllers());
  EXPECT_EQ(t.optimizer.max_evaluations, 3);
  EXPECT_EQ(t.optimizer.algorithm, "bobyqa");
  EXPECT_EQ(t.evaluation.size(), 4);
  EXPECT_EQ(t.validation.campaign.flights, 8);
  ASSERT_EQ(t.tunings.size(), 4U);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(t.tunings[k].controller, tuned_section_controllers()[k]);
  }
  ReproduceOptions o;
  o.tune_budget = 0;
  const TunedRuns none = run_tuned(o, [](const std::string&) { FAIL() << "nothing to log"; });
  EXPECT_TRUE(none.tuned.empty());
  EXPECT_TRUE(tuned_section_data(none).skipped);
}

TEST(ReproduceSurvival, SuccessesNeededIsTheWilsonThreshold) {
  EXPECT_EQ(successes_needed(40, 0.9), 40) << "39/40 has Wilson low 0.871";
  EXPECT_EQ(successes_needed(10, 0.9), -1) << "10/10 has Wilson low 0.72";
  EXPECT_EQ(successes_needed(100, 0.9), 96) << "95/100 has Wilson low 0.888";
  EXPECT_EQ(successes_needed(10, 0.5), 9) << "8/10 has Wilson low 0.49";
}

TEST(ReproduceSurvival, CriterionSuccessesCountsOnlyPresentTrueCriteria) {
  std::vector<campaign::FlightRecord> rs(3);
  rs[0].criteria = {true, false};
  rs[1].criteria = {true, true};
  rs[2].criteria = {};  // a single-criterion record
  EXPECT_EQ(criterion_successes(rs, 0), 2);
  EXPECT_EQ(criterion_successes(rs, 1), 1);
  EXPECT_EQ(criterion_successes(rs, 2), 0);
}

TEST(ReproduceSurvival, SmallFormOfTheStudyFile) {
  ReproduceOptions o;
  o.survival_flights = 3;
  o.sets = {"vehicle.mass=1.1"};
  const SurvivalPlan p = survival_plan(o);
  const campaign::Campaign& c = p.campaign;
  EXPECT_EQ(c.flights, 3);
  EXPECT_DOUBLE_EQ(c.duration, 10.0);
  EXPECT_DOUBLE_EQ(p.steady_after, 5.0);
  EXPECT_GT(p.full_flights, 3);
  ASSERT_EQ(c.controllers.size(), 9U);
  const std::vector<bool> adaptive = survival_adaptive_flags(c);
  EXPECT_EQ(std::count(adaptive.begin(), adaptive.end(), true), 6)
      << "paper, dead band, dual-layer and barrier with and without the freeze";
  EXPECT_FALSE(adaptive.back()) << "the fixed-gain laws come last";
  // The base point's value is the base scenario's own on every key of its sweep.
  const campaign::SweepPoint bp = survival_base_point(c);
  ASSERT_GE(bp.sweep, 0);
  const campaign::Sweep& sw = c.sweeps[static_cast<std::size_t>(bp.sweep)];
  const std::vector<double>& v = sw.values[static_cast<std::size_t>(bp.index)];
  for (std::size_t j = 0; j < sw.keys.size(); ++j) {
    for (double b : sw.keys[j].base) EXPECT_EQ(b, v.size() == 1 ? v[0] : v[j]);
  }
  const tune::Tuning t = survival_tuning([] {
    ReproduceOptions q;
    q.tune_budget = 2;
    q.survival_flights = 3;
    return q;
  }());
  EXPECT_EQ(t.optimizer.max_evaluations, 2);
  EXPECT_EQ(t.validation.campaign.flights, 3);
  ReproduceOptions skip;
  skip.survival_flights = 0;
  EXPECT_TRUE(run_survival(skip, [](const std::string&) {}).skipped);
  EXPECT_TRUE(survival_section_data(SurvivalRuns{}).skipped);
}

}  // namespace
}  // namespace quadtwist::study
