// quadtwist — one run written to a directory (SPEC §7): DIR/timeseries.csv (optional),
// DIR/summary.json, DIR/scenario.yaml. Shared by `run`, `compare` and `reproduce`.
#pragma once

#include <filesystem>
#include <vector>

#include "quadtwist/io/scenario_io.hpp"
#include "quadtwist/sim/simulator.hpp"

namespace quadtwist {

/// Forwards each row to several sinks.
class TeeSink final : public RowSink {
 public:
  explicit TeeSink(std::vector<RowSink*> sinks) : sinks_(std::move(sinks)) {}
  void on_row(std::int64_t k, double t, const Vec12& x, const ControlOutput& c) override {
    for (RowSink* s : sinks_) {
      if (s != nullptr) s->on_row(k, t, x, c);
    }
  }

 private:
  std::vector<RowSink*> sinks_;
};

/// Creates `dir`, simulates, writes the files (each atomically). `extra` also sees the
/// logged rows. Throws InputError when `dir` cannot be created.
RunResult run_and_write(const LoadedScenario& ls, const std::filesystem::path& dir, bool timeseries,
                        RowSink* extra = nullptr, const ProgressFn* progress = nullptr);

}  // namespace quadtwist
