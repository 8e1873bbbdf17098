// quadtwist — `reproduce`, section 8: tuned against tuned, its runs and verdicts
// (study/reproduce_tuned.hpp; docs/tuning.md).
#include "quadtwist/study/reproduce_tuned.hpp"

#include <fmt/format.h>

#include <string>
#include <vector>

#include "quadtwist/study/reproduce_claim6.hpp"
#include "quadtwist/study/survival.hpp"

namespace quadtwist::study {

namespace {

constexpr double kRequired = 0.9;  // claim 6, as in section 3

}  // namespace

const std::vector<std::string>& tuned_section_controllers() {
  static const std::vector<std::string> k = {"astsmc", "stsmc", "smc", "pid"};
  return k;
}

// The claim-6 draws (realistic_uncertainty_yaml: mass, inertia, drag, turbulence, start position),
// fewer flights and other seeds: 4 to tune on, 8 held back.
std::string tuned_section_tuning_text(std::int64_t budget) {
  return fmt::format(
      "tune:\n"
      "  base: paper-realistic\n"
      "  controller: astsmc\n"
      "  objective: {{metric: itae_p, plus: {{chattering_u1: 0.001}}}}\n"
      "  aggregate: mean\n"
      "  evaluate_on:\n"
      "    campaign:\n"
      "      flights: 4\n"
      "      seed: 31\n"
      "{}"
      "      success: {{steady_rmse_p: 0.05, max_tilt_deg: 60}}\n"
      "  validate_on: {{flights: 8, seed: 32}}\n"
      "  optimizer: {{algorithm: bobyqa, max_evaluations: {}, seed: 1}}\n",
      realistic_uncertainty_yaml(6), budget);
}

TunedRuns run_tuned(const ReproduceOptions& o, const LogFn& log) {
  TunedRuns r;
  if (o.tune_budget <= 0) return r;
  r.tuning = tune::parse_tuning(tuned_section_tuning_text(o.tune_budget), "reproduce section 8",
                                o.sets, tuned_section_controllers());
  log(fmt::format(
      "reproduce: section 8, 4 controllers tuned with {} evaluations each on {} flights",
      o.tune_budget, r.tuning.evaluation.size()));
  const std::filesystem::path dir = o.out / "tuned";
  for (const tune::ControllerTuning& ct : r.tuning.tunings) {
    TunedController tc = run_tuning(r.tuning, ct, o.jobs);
    measure(r.tuning, tc, dir / ct.controller, false, o.jobs);
    r.tuned.push_back(std::move(tc));
  }
  return r;
}

void judge_tuned_claims(TunedSectionData& d) {
  const FlightStats& ast = d.astsmc;
  const FlightStats& smc = d.smc;
  d.claim2 = ast.settling_median <= 0.95 * smc.settling_median;
  d.claim3 = ast.rmse_median_all < smc.rmse_median_all;
  d.claim4 = true;
  for (int u = 0; u < 4; ++u) {
    d.claim4 = d.claim4 && 2.0 * ast.chattering_median[u] <= smc.chattering_median[u];
  }
  d.claim6 = absolute_verdict(ast.successes, ast.flights, kRequired);
}

TunedSectionData tuned_section_data(const TunedRuns& r) {
  TunedSectionData d;
  if (r.tuned.empty()) return d;
  const tune::Tuning& t = r.tuning;
  d.skipped = false;
  d.budget = t.optimizer.max_evaluations;
  d.evaluation_flights = t.evaluation.size();
  d.validation_flights = t.validation.campaign.flights;
  const double dur = t.validation.campaign.duration;
  for (const TunedController& tc : r.tuned) {
    TunedSectionRow row;
    row.controller = tc.ct.controller;
    row.def = set_stats(t, tc.validation.def_runs, dur);
    row.tuned = set_stats(t, tc.validation.tuned_runs, dur);
    for (std::size_t p = 0; p < tc.ct.parameters.size(); ++p) {
      row.values.emplace_back(tc.ct.parameters[p].path, tc.best_x[p]);
    }
    d.rows.push_back(std::move(row));
  }
  d.astsmc = d.rows[0].tuned;
  d.smc = d.rows[2].tuned;
  judge_tuned_claims(d);
  return d;
}

}  // namespace quadtwist::study
