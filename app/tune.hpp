// quadtwist CLI — `tune` (docs/tuning.md): NLopt over a fixed set of flights, the outputs
// (tuned.yaml, history.csv, convergence figure, before/after comparisons, report.md,
// summary.json), several controllers with one budget, and what `reproduce` reuses.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "campaign.hpp"
#include "commands.hpp"
#include "quadtwist/study/stats.hpp"
#include "quadtwist/tune/tune.hpp"

namespace quadtwist::app {

struct TuneArgs {
  std::string file;
  std::string out;
  std::vector<std::string> sets;
  std::vector<std::string> controllers;  ///< empty: the file's controller
  int jobs = 0;
  std::int64_t budget = 0;  ///< > 0: replaces tune.optimizer.max_evaluations
  bool quiet = false, no_plots = false;
  bool no_html = false;
};
int cmd_tune(const TuneArgs& a);

/// The flights of one set flown with the default and the tuned values.
struct SetComparison {
  bool present = false;  ///< false for a nominal evaluation set (the nominal runs cover it)
  campaign::Campaign def, tuned;
  std::vector<FlightRecord> def_runs, tuned_runs;
  double def_objective = 0.0, tuned_objective = 0.0;
};

/// One controller's tuning and what was measured afterwards.
struct TunedController {
  tune::ControllerTuning ct;
  tune::OptimizationResult opt;
  std::vector<tune::Evaluation> history;  ///< one per evaluation, in order
  std::vector<double> default_x, best_x;
  double seconds = 0.0;
  bool interrupted = false;
  bool measured = false;  ///< the comparisons below were made
  RunRecord nominal_default, nominal_tuned;
  double nominal_default_objective = 0.0, nominal_tuned_objective = 0.0;
  SetComparison evaluation, validation;
};

/// Flights on `jobs` oneTBB threads (0 = all cores); tasks write their own slots.
[[nodiscard]] tune::Executor study_executor(int jobs);

/// Runs the optimization of one controller (progress on stderr unless quiet; `stop` ends it
/// early, keeping the record).
[[nodiscard]] TunedController run_tuning(const tune::Tuning& t, const tune::ControllerTuning& ct,
                                         int jobs, bool quiet, const std::atomic<bool>* stop);

/// Flies the default and tuned values on the nominal scenario (run folders under
/// dir/nominal, with time series when `timeseries`), the evaluation set and the validation
/// set.
void measure(const tune::Tuning& t, TunedController& tc, const std::filesystem::path& dir,
             bool timeseries, int jobs);

/// A copy of campaign c flown by `controllers`, each with its own extra --set (tuned values).
[[nodiscard]] campaign::Campaign campaign_variant(
    const campaign::Campaign& c,
    const std::vector<std::pair<std::string, std::vector<std::string>>>& controllers);

/// J aggregated over records of one controller (the tuning objective, from their metrics).
[[nodiscard]] double records_objective(const tune::Tuning& t, const std::vector<FlightRecord>& r,
                                       double duration);

/// Writes dir/{tuned.yaml, history.csv, summary.json, report.md, figures/convergence.*} and,
/// when measured, the comparisons' outputs under dir/{nominal,evaluation,validation}.
void write_tune_outputs(const std::filesystem::path& dir, const tune::Tuning& t,
                        const TunedController& tc, bool plots, int jobs);

/// Writes the comparison of several tuned controllers into dir (comparison.*, figures,
/// validation/, report.md, summary.json).
void write_tuned_comparison(const std::filesystem::path& dir, const tune::Tuning& t,
                            const std::vector<TunedController>& tcs, bool plots, int jobs);

/// Per controller on a set of records: what the tables show (study/stats.hpp), with the
/// tuning objective aggregated over the set.
using SetStats = study::FlightStats;
[[nodiscard]] SetStats set_stats(const tune::Tuning& t, const std::vector<FlightRecord>& r,
                                 double duration);

}  // namespace quadtwist::app

namespace quadtwist::app {

/// `reproduce`, section 8: every controller tuned with the same budget on a small realistic
/// campaign, compared on held-back validation flights; claims 2–4 and 6 restated.
struct TunedSection {
  std::string markdown;
  std::vector<std::string> console;
};
[[nodiscard]] TunedSection tuned_section(const ReproduceArgs& a, const std::filesystem::path& out);

}  // namespace quadtwist::app
