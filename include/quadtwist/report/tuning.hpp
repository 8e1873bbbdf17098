// quadtwist — the files of `tune` (docs/tuning.md#outputs): tuned.yaml, history.csv, the
// convergence figure, summary.json, report.md, and the before/after comparisons (written as
// `compare` and `campaign` write theirs); for several controllers tuned with one budget, the
// comparison of the tuned controllers. Every number is printed round-trip exact.
#pragma once

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "quadtwist/study/tuning.hpp"
#include "quadtwist/tune/tune.hpp"

namespace quadtwist::report {

/// history.csv: every evaluation in the order NLopt asked for it (the values, the objective,
/// its parts, the aggregate, the diverged and failed flights, the best so far).
[[nodiscard]] std::string tuning_history_csv(const tune::Tuning& t,
                                             const study::TunedController& tc);

/// summary.json of one controller's tuning, as written (ends with a newline).
[[nodiscard]] std::string tuning_summary_json(const tune::Tuning& t,
                                              const study::TunedController& tc);

/// Writes dir/{tuned.yaml, history.csv, summary.json, report.md, figures/convergence.*} and,
/// when measured, the comparisons' outputs under dir/{nominal,evaluation,validation}
/// (figures when `plots`, on up to `jobs` threads). Warnings (no gnuplot) go to `log`.
void write_tune_outputs(const std::filesystem::path& dir, const tune::Tuning& t,
                        const study::TunedController& tc, bool plots, int jobs, std::ostream* log);

/// summary.json of several tuned controllers compared (measured), as written.
[[nodiscard]] std::string tuned_comparison_summary_json(
    const tune::Tuning& t, const std::vector<study::TunedController>& tcs);

/// Writes the comparison of several tuned controllers into dir (comparison.*, figures,
/// validation/, report.md, summary.json).
void write_tuned_comparison(const std::filesystem::path& dir, const tune::Tuning& t,
                            const std::vector<study::TunedController>& tcs, bool plots,
                            std::ostream* log);

}  // namespace quadtwist::report
