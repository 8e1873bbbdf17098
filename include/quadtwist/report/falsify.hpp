// quadtwist — the files of a falsification (docs/falsify.md#outputs): history.csv, summary.json,
// counterexamples/LABEL-runR.yaml, the worst point's run per controller (worst/LABEL/),
// figures/ and report.md; and the journal of finished runs that --resume reads.
#pragma once

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "quadtwist/falsify/falsify.hpp"
#include "quadtwist/requirements/robustness_json.hpp"

namespace quadtwist::report {

/// A robustness as text: the shortest round trip, or `inf`, `-inf`, `nan`.
using requirements::robustness_text;

/// What one controller's runs found (the statistics of summary.json).
struct FalsifyStats {
  std::int64_t falsified = 0, runs = 0;
  std::vector<std::optional<std::int64_t>> to_falsify;  ///< per run
  double mean = 0.0, median = 0.0, max = 0.0;           ///< over the falsified runs
  std::size_t worst = 0;                                ///< index of the run with the lowest best
};
/// `runs` are one controller's, in run order.
[[nodiscard]] FalsifyStats falsify_stats(const falsify::Problem& p,
                                         const std::vector<const falsify::RunRecord*>& runs);

/// The console and report line of one run: "falsified at evaluation 12: ρ = … at k = v, …" or
/// "not falsified in 200 evaluations; closest ρ = … at …".
[[nodiscard]] std::string run_verdict(const falsify::Problem& p, const falsify::RunRecord& r);

/// history.csv: controller, run, evaluation, every searched value as flown, ρ of every
/// requirement, status — runs in (controller, run) order.
[[nodiscard]] std::string falsify_history_csv(const falsify::Problem& p,
                                              const std::vector<falsify::RunRecord>& runs);

/// summary.json.
[[nodiscard]] std::string falsify_summary_json(const falsify::Problem& p,
                                               const std::vector<falsify::RunRecord>& runs);

/// counterexamples/LABEL-runR.yaml's name (LABEL made file-safe).
[[nodiscard]] std::string counterexample_name(const falsify::Problem& p,
                                              const falsify::RunRecord& r);

/// Writes every file into dir; `runs` hold every (controller, run) pair in that order. The
/// worst point of each controller is flown again into dir/worst/LABEL (its run outputs and,
/// with `plots`, figures). A missing gnuplot is one warning line on `log`.
/// How the worst point's flight is written: its timeseries.csv keeps every n-th row (1: all;
/// the figures are drawn from every row), and the figures as PNG and SVG or PNG only.
struct FalsifyOutputOptions {
  std::int64_t timeseries_every = 1;
  bool svg = true;
};
void write_falsify_outputs(const std::filesystem::path& dir, const falsify::Problem& p,
                           const std::vector<falsify::RunRecord>& runs, bool plots,
                           std::ostream* log, const FalsifyOutputOptions& options = {});

/// The journal of one finished run (JSON, exact: the resumed outputs are the same bytes).
[[nodiscard]] std::string run_record_json(const falsify::RunRecord& r);
/// Reads it back; false when the text is not a run record of p.
[[nodiscard]] bool parse_run_record(const falsify::Problem& p, const std::string& text,
                                    falsify::RunRecord& r);

}  // namespace quadtwist::report
