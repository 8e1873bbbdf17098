// quadtwist — the tuning driver (docs/tuning.md): one controller's optimization over a fixed
// set of flights (tune/tune.hpp: the file, the objective, NLopt), then the runs made after it
// — default against tuned values on the nominal scenario, on the evaluation set and on the
// held-back validation set. Flights run on the experiment layer's executor
// (study/executor.hpp); the files are report/tuning.hpp's.
#pragma once

#include <atomic>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "quadtwist/campaign/campaign.hpp"
#include "quadtwist/campaign/flight.hpp"
#include "quadtwist/study/compare.hpp"
#include "quadtwist/study/stats.hpp"
#include "quadtwist/tune/tune.hpp"

namespace quadtwist::study {

/// The flights of one set flown with the default and the tuned values.
struct SetComparison {
  bool present = false;  ///< false for a nominal evaluation set (the nominal runs cover it)
  campaign::Campaign def, tuned;
  std::vector<campaign::FlightRecord> def_runs, tuned_runs;
  double def_objective = 0.0, tuned_objective = 0.0;
};

/// One controller's tuning and what was measured afterwards.
struct TunedController {
  tune::ControllerTuning ct;
  tune::OptimizationResult opt;
  std::vector<tune::Evaluation> history;  ///< one per evaluation, in order
  std::vector<double> default_x, best_x;
  double seconds = 0.0;  ///< wall-clock time of the optimization
  bool interrupted = false;
  bool measured = false;  ///< the comparisons below were made
  RunRecord nominal_default, nominal_tuned;
  double nominal_default_objective = 0.0, nominal_tuned_objective = 0.0;
  SetComparison evaluation, validation;
};

/// Flights on `jobs` threads of the executor (0 = all cores); tasks write their own slots.
[[nodiscard]] tune::Executor tuning_executor(int jobs);

/// Called after each evaluation with (evaluations done, best objective so far).
using TuneProgress = std::function<void(std::size_t done, double best)>;

/// Runs the optimization of one controller; `stop` (may be null) ends it early, keeping the
/// record.
[[nodiscard]] TunedController run_tuning(const tune::Tuning& t, const tune::ControllerTuning& ct,
                                         int jobs, const TuneProgress& progress = {},
                                         const std::atomic<bool>* stop = nullptr);

/// Flies the default and tuned values on the nominal scenario, the evaluation set and the
/// validation set. The nominal runs are written as run folders dir/nominal/{default,tuned}
/// (with time series when `timeseries`); with an empty `dir` they are only simulated.
void measure(const tune::Tuning& t, TunedController& tc, const std::filesystem::path& dir,
             bool timeseries, int jobs);

/// Only the nominal runs of `measure` (what a record measured earlier needs to be written into
/// a folder again: the flight sets do not change).
void measure_nominal(const tune::Tuning& t, TunedController& tc, const std::filesystem::path& dir,
                     bool timeseries, int jobs);

/// A copy of campaign c flown by `controllers`, each with its own extra --set (tuned values).
[[nodiscard]] campaign::Campaign campaign_variant(
    const campaign::Campaign& c,
    const std::vector<std::pair<std::string, std::vector<std::string>>>& controllers);

/// J aggregated over records of one controller (the tuning objective, from their metrics).
[[nodiscard]] double records_objective(const tune::Tuning& t,
                                       const std::vector<campaign::FlightRecord>& r,
                                       double duration);

/// The statistics of a set of records (study/stats.hpp) with the tuning objective
/// aggregated over the set.
[[nodiscard]] FlightStats set_stats(const tune::Tuning& t,
                                    const std::vector<campaign::FlightRecord>& r, double duration);

}  // namespace quadtwist::study
