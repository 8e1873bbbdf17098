// quadtwist — several runs of one study side by side: `compare` (every controller on the
// identical scenario) and the runs of `reproduce` and `tune`. Each run is written into its
// own folder (io/run_output.hpp) and its result kept in memory for the reports
// (report/comparison.hpp) and figures; a run's logged rows are kept only when asked
// (RunOptions::keep_series), for the figures to be drawn from memory
// (docs/figures.md#from-memory).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "quadtwist/io/scenario_io.hpp"
#include "quadtwist/io/series.hpp"
#include "quadtwist/metrics/windows.hpp"
#include "quadtwist/sim/simulator.hpp"
#include "quadtwist/study/controller_name.hpp"

namespace quadtwist::study {

/// One finished run of a comparison or a reproduction.
struct RunRecord {
  std::string label;       ///< e.g. "astsmc" or "paper / astsmc"
  std::string colour_key;  ///< figure colour (default: the controller type)
  std::string scenario;    ///< scenario name
  LoadedScenario loaded;   ///< what ran
  std::filesystem::path dir;
  RunResult result;
  WindowStats windows;
  /// The logged rows (what a full-rate timeseries.csv holds), when RunOptions::keep_series;
  /// null otherwise. Free it (reset) once the figures are drawn.
  std::shared_ptr<const SeriesColumns> series;
};

/// What run_all keeps of each run's logged rows.
struct RunOptions {
  bool timeseries = true;  ///< write each run's timeseries.csv
  /// Each CSV holds the logged rows 0, every, 2·every, … (io/run_output.hpp); 1: all.
  std::int64_t every = 1;
  /// Keep every logged row in RunRecord::series, for figures from memory: about
  /// rows × columns × 8 B per run (io/series.hpp). Off, memory stays flat.
  bool keep_series = false;
};

/// Called once per finished run (from the worker thread, one call at a time) with the
/// number finished so far.
using RunDone = std::function<void(const RunRecord& r, std::size_t finished)>;

/// Runs every record (its `loaded` and `dir` set) on up to `jobs` threads (0 = all cores,
/// study/executor.hpp); results are the same as a sequential run.
void run_all(std::vector<RunRecord>& runs, const RunOptions& options, int jobs,
             const RunDone& done = {});
/// The same with RunOptions{timeseries} (full-rate CSV or none, no series kept).
void run_all(std::vector<RunRecord>& runs, bool timeseries, int jobs, const RunDone& done = {});

/// ‖(rmse_steady_x, _y, _z)‖, or +∞ when diverged or without steady samples.
[[nodiscard]] double steady_rmse_norm(const RunRecord& r);

/// The records of `compare`: `base` flown by each controller into `out/<file name>`, not yet
/// run. Bad or repeated names throw InputError naming `--controllers`.
[[nodiscard]] std::vector<RunRecord> comparison_runs(const LoadedScenario& base,
                                                     const std::vector<std::string>& controllers,
                                                     const std::filesystem::path& out);

}  // namespace quadtwist::study
