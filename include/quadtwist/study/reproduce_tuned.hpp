// quadtwist — `reproduce`, section 8 "tuned against tuned" (docs/tuning.md): astsmc (with the
// dead band of paper-realistic), stsmc, smc and pid each tuned with the same small budget on the
// same few realistic flights (the claim-6 draws of section 3), then flown, default and tuned, on
// held-back validation flights. The verdicts on claims 2–4 and 6 restated for tuned astsmc
// against tuned smc, on the validation flights (medians of study/stats.hpp):
//   claim 2, faster:         settling_median(astsmc) ≤ 0.95 · settling_median(smc)
//   claim 3, more accurate:  rmse_median_all(astsmc) < rmse_median_all(smc)
//   claim 4, less chatter:   2 · chattering_median_u(astsmc) ≤ chattering_median_u(smc), u = 1..4
//   claim 6, robust:         study::absolute_verdict of the successes (Wilson low ≥ 0.9 holds)
// The runs and the numbers as data; the files and the Markdown are report/reproduce_sections.hpp's.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "quadtwist/study/reproduce_options.hpp"
#include "quadtwist/study/stats.hpp"
#include "quadtwist/study/tuning.hpp"
#include "quadtwist/tune/tune.hpp"

namespace quadtwist::study {

/// The controllers of section 8, in the order of its tables.
[[nodiscard]] const std::vector<std::string>& tuned_section_controllers();

/// The tuning file of section 8 with `budget` evaluations: paper-realistic, objective ITAE of
/// the position plus 0.001 × the chattering of u1 (mean over the flights), 4 flights of the
/// claim-6 draws to tune on (seed 31), 8 held back (seed 32), BOBYQA with seed 1.
[[nodiscard]] std::string tuned_section_tuning_text(std::int64_t budget);

/// The section's tunings, each measured (run folders o.out/tuned/CONTROLLER/nominal/...
/// written by study::measure, without time series). Empty `tuned` when o.tune_budget ≤ 0.
struct TunedRuns {
  tune::Tuning tuning;
  std::vector<TunedController> tuned;  ///< in tuned_section_controllers() order
};

/// Tunes and measures every controller on o.jobs threads; one line on `log` at the start.
[[nodiscard]] TunedRuns run_tuned(const ReproduceOptions& o, const LogFn& log);

/// One controller of the table: its validation statistics with the default and the tuned
/// values (objective = the tuning objective over the set), and the tuned values.
struct TunedSectionRow {
  std::string controller;
  FlightStats def, tuned;
  std::vector<std::pair<std::string, double>> values;  ///< (parameter path, tuned value)
};

/// What section 8 says, as numbers and verdicts.
struct TunedSectionData {
  bool skipped = true;  ///< o.tune_budget ≤ 0
  std::int64_t budget = 0;
  std::int64_t evaluation_flights = 0;
  std::int64_t validation_flights = 0;
  std::vector<TunedSectionRow> rows;
  FlightStats astsmc, smc;  ///< tuned, on the validation flights
  bool claim2 = false, claim3 = false, claim4 = false;
  std::string claim6;  ///< holds | does not hold | inconclusive
};

/// The claims of the header from tuned astsmc's and tuned smc's validation statistics.
void judge_tuned_claims(TunedSectionData& d);

/// The rows and verdicts of finished runs (skipped when none was tuned).
[[nodiscard]] TunedSectionData tuned_section_data(const TunedRuns& r);

}  // namespace quadtwist::study
