// quadtwist — `reproduce`, section 10 "The worst world for each law" (docs/falsify.md#the-worst-
// world-for-each-law): after section 9 has measured each contender's margin along each axis
// alone, each contender with a `tracks` margin on at least one axis is falsified on the
// requirement
//   tracks: always[steady_after, duration] (e_p <= 0.05) and always (tilt_deg <= 60)
// over its own margin box — every axis of the study's sweeps from its base value to that
// contender's margin there (the sensor delays tied as one value, as in the sweep; the two mass
// sweeps one value from the low margin to the high; an axis without a margin beyond the base
// stays at the base) — at the study's base point with the nominal inertia, the start at the
// origin and seed 1, `auto`, o.falsify_budget evaluations, one run. Each axis is also flown
// alone at its margin (the others at the base) on the same requirement: a law that holds every
// axis alone there and is falsified inside the box is broken by a combination.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "quadtwist/falsify/falsify.hpp"
#include "quadtwist/study/reproduce_options.hpp"
#include "quadtwist/study/reproduce_survival.hpp"

namespace quadtwist::study {

/// One contender's search.
struct WorstContender {
  std::string contender;
  bool searched = false;          ///< it has a tracks margin on at least one axis
  falsify::Problem problem;       ///< when searched
  falsify::RunRecord run;         ///< when searched
  double rho_base = 0.0;          ///< tracks at the base point
  std::vector<double> rho_alone;  ///< per searched value: at its margin, the others at base
  [[nodiscard]] bool holds_alone() const;  ///< every ρ_alone ≥ 0 (and the base)
  [[nodiscard]] bool falsified() const;
};

struct WorstRuns {
  bool skipped = true;  ///< section 9 skipped or o.falsify_budget ≤ 0
  std::int64_t budget = 0;
  std::string formula;                     ///< the tracks requirement
  std::vector<WorstContender> contenders;  ///< in the study's order
};

/// The falsification problem of contender k over its margin box (section 9's table), or
/// nothing (searched = false) when it has no tracks margin beyond the base on any axis.
[[nodiscard]] WorstContender worst_problem(const ReproduceOptions& o, const SurvivalRuns& r,
                                           const SurvivalSectionData& d, std::size_t k);

/// Every contender's search, on o.jobs threads; a line per contender on `log`.
[[nodiscard]] WorstRuns run_worst(const ReproduceOptions& o, const SurvivalRuns& r,
                                  const LogFn& log);

}  // namespace quadtwist::study
