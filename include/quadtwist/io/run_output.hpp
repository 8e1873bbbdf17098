// quadtwist — one run written to a directory (docs/metrics.md#outputs-of-a-run): DIR/timeseries.csv
// (optional, full rate or thinned), DIR/summary.json, DIR/scenario.yaml; the logged rows can
// also be kept in memory for the figures (docs/figures.md#from-memory). Shared by `run`,
// `compare` and `reproduce`.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "quadtwist/io/scenario_io.hpp"
#include "quadtwist/io/series.hpp"
#include "quadtwist/sim/simulator.hpp"

namespace quadtwist {

/// What run_and_write keeps of the logged rows.
struct RunOutputOptions {
  bool timeseries = true;  ///< write DIR/timeseries.csv
  /// The CSV holds the logged rows 0, every, 2·every, … (1: all of them); the same bytes as
  /// the full file with the other rows dropped. The metrics see every sample either way.
  std::int64_t every = 1;
  /// When not null, receives every logged row (whatever `every`, also without
  /// `timeseries`): rows × columns × 8 B of memory (io/series.hpp).
  SeriesColumns* series = nullptr;
};

/// Creates `dir`, simulates, writes the files (each atomically). `extra` (may be null) sees
/// every sample, logged or not. Throws InputError when `dir` cannot be created.
RunResult run_and_write(const LoadedScenario& ls, const std::filesystem::path& dir,
                        const RunOutputOptions& options, RowSink* extra = nullptr,
                        const ProgressFn* progress = nullptr);

/// The same with the full-rate CSV (or none) and no series kept.
RunResult run_and_write(const LoadedScenario& ls, const std::filesystem::path& dir, bool timeseries,
                        RowSink* extra = nullptr, const ProgressFn* progress = nullptr);

}  // namespace quadtwist
