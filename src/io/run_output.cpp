#include "quadtwist/io/run_output.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <optional>

#include "quadtwist/io/results.hpp"

namespace quadtwist {

namespace fs = std::filesystem;

namespace {

/// Hands each logged row to the CSV writer and to the recorder (either may be null).
class TeeSink final : public RowSink {
 public:
  TeeSink(RowSink* a, RowSink* b) : a_(a), b_(b) {}
  void on_row(std::int64_t k, double t, const Vec12& x, const ControlOutput& c) override {
    if (a_ != nullptr) a_->on_row(k, t, x, c);
    if (b_ != nullptr) b_->on_row(k, t, x, c);
  }
  void on_sample(std::int64_t k, double t, const Vec12& x, const ControlOutput& c,
                 const LayerRow& layers) override {
    if (a_ != nullptr) a_->on_sample(k, t, x, c, layers);
    if (b_ != nullptr) b_->on_sample(k, t, x, c, layers);
  }

 private:
  RowSink *a_, *b_;
};

}  // namespace

RunResult run_and_write(const LoadedScenario& ls, const fs::path& dir, bool timeseries,
                        RowSink* extra, const ProgressFn* progress) {
  return run_and_write(ls, dir, RunOutputOptions{timeseries, 1, nullptr}, extra, progress);
}

RunResult run_and_write(const LoadedScenario& ls, const fs::path& dir,
                        const RunOutputOptions& options, RowSink* extra,
                        const ProgressFn* progress) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw InputError("--out " + dir.string(), "",
                     fmt::format("cannot create the directory: {}",
                                 ec ? ec.message() : "a file of that name exists"));
  }
  if (::access(dir.c_str(), W_OK) != 0) {
    throw InputError("--out " + dir.string(), "",
                     fmt::format("the directory is not writable: {}", std::strerror(errno)));
  }
  // Figures of an earlier run in this directory would no longer match its files.
  fs::remove_all(dir / "figures", ec);
  if (!options.timeseries) {
    fs::remove(dir / "timeseries.csv", ec);  // never leave a stale series beside a new summary
  }
  RunResult r;
  if (!options.timeseries && options.series == nullptr) {
    r = simulate(ls.scenario, nullptr, progress, extra);
  } else {
    // Columns of quantities a controller does not have stay empty
    // (docs/metrics.md#outputs-of-a-run).
    const auto probe = make_controller(ls.scenario.controller);
    const LayerRow layers = layers_of(ls.scenario);
    std::optional<CsvSink> csv;
    if (options.timeseries) {
      csv.emplace(dir / "timeseries.csv", probe->has_surface(), probe->has_gains(), layers,
                  options.every);
    }
    std::optional<ColumnRecorder> rec;
    if (options.series != nullptr) {
      rec.emplace(layers, probe->has_surface(), probe->has_gains());
      // Rows k = 0, d, 2d, … < N are logged (sim/simulator.hpp).
      const std::int64_t d = std::max<std::int64_t>(1, ls.scenario.decimation);
      rec->reserve(static_cast<std::size_t>((ls.scenario.samples() + d - 1) / d));
    }
    TeeSink tee(csv ? &*csv : nullptr, rec ? &*rec : nullptr);
    RowSink* sink = &tee;
    if (!rec) sink = &*csv;  // one sink: no tee in the sample loop
    if (!csv) sink = &*rec;
    r = simulate(ls.scenario, sink, progress, extra);
    if (csv) csv->finish();
    if (rec) *options.series = rec->take();
  }
  write_file_atomic(dir / "scenario.yaml", to_yaml(ls.scenario));
  write_file_atomic(dir / "summary.json",
                    summary_json(ls.scenario, r, {ls.name, ls.source, QUADTWIST_VERSION}));
  return r;
}

}  // namespace quadtwist
