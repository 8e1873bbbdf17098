// quadtwist — one run written to a directory (docs/metrics.md#outputs-of-a-run): DIR/timeseries.csv
// (optional), DIR/summary.json, DIR/scenario.yaml. Shared by `run`, `compare` and `reproduce`.
#pragma once

#include <filesystem>
#include <vector>

#include "quadtwist/io/scenario_io.hpp"
#include "quadtwist/sim/simulator.hpp"

namespace quadtwist {

/// Creates `dir`, simulates, writes the files (each atomically). `extra` (may be null) sees
/// every sample, logged or not. Throws InputError when `dir` cannot be created.
RunResult run_and_write(const LoadedScenario& ls, const std::filesystem::path& dir, bool timeseries,
                        RowSink* extra = nullptr, const ProgressFn* progress = nullptr);

}  // namespace quadtwist
