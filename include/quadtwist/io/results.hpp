// quadtwist — the outputs of a run (docs/metrics.md#outputs-of-a-run): timeseries.csv,
// summary.json, scenario.yaml. Every file is written under a temporary name and renamed when
// complete, so a crash or a kill never leaves a partial file that looks complete.
#pragma once

#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "quadtwist/io/series.hpp"
#include "quadtwist/sim/simulator.hpp"

namespace quadtwist {

/// The docs/metrics.md#outputs-of-a-run columns, then the extras (raw eq. 2 commands, floored u_p).
[[nodiscard]] const std::vector<std::string>& timeseries_columns();

/// The base columns, then the groups of the layers that are on (docs/metrics.md#outputs-of-a-run),
/// in this order: wind_x..wind_z; f1..f4, u1_alloc..u4_alloc, u1_act..u4_act; y_x..y_dpsi.
[[nodiscard]] std::vector<std::string> timeseries_columns(const LayerRow& layers);

/// Every value of one row, in the order of `timeseries_columns(layers)`; quantities the
/// controller does not have (s, λ) are NaN. `out` must hold the column count.
void row_values(double t, const Vec12& x, const ControlOutput& c, const LayerRow& layers,
                bool has_surface, bool has_gains, double* out) noexcept;

/// Keeps every logged row in memory, column by column (no CSV round trip): exactly the
/// values CsvSink writes, in its columns, with the s and λ columns blank (NaN) when the
/// controller has none. Memory grows with the rows logged: rows × columns × 8 B
/// (io/series.hpp).
class ColumnRecorder final : public RowSink {
 public:
  ColumnRecorder(const LayerRow& layers, bool has_surface, bool has_gains);
  void on_row(std::int64_t k, double t, const Vec12& x, const ControlOutput& c) override;
  void on_sample(std::int64_t k, double t, const Vec12& x, const ControlOutput& c,
                 const LayerRow& layers) override;
  [[nodiscard]] const std::vector<std::string>& names() const noexcept { return series_.names; }
  [[nodiscard]] const std::vector<std::vector<double>>& columns() const noexcept {
    return series_.values;
  }
  [[nodiscard]] const SeriesColumns& series() const noexcept { return series_; }
  /// Moves the columns out (the recorder is empty afterwards).
  [[nodiscard]] SeriesColumns take() noexcept { return std::move(series_); }
  void reserve(std::size_t rows);

 private:
  LayerRow layers_;
  bool has_surface_, has_gains_;
  SeriesColumns series_;
  std::vector<double> row_;
};

/// Which columns of `timeseries_columns(layers)` are empty cells: the s columns without a
/// surface, the λ columns without gains.
[[nodiscard]] std::vector<bool> blank_columns(const LayerRow& layers, bool has_surface,
                                              bool has_gains);

/// Streams rows to `DIR/timeseries.csv` through a `.partial` file and a fixed-size buffer.
/// Doubles are printed in the shortest form that round-trips exactly; the s and λ columns of a
/// controller without them are empty cells. With `every` > 1 only the header and the logged
/// rows k = 0, every, 2·every, … (k counts the rows this sink is given, from 0) are written —
/// the same bytes as the full file with every other line dropped; the rows left out are not
/// formatted.
class CsvSink final : public RowSink {
 public:
  CsvSink(const std::filesystem::path& path, bool has_surface, bool has_gains,
          const LayerRow& layers = {}, std::int64_t every = 1);
  ~CsvSink() override;
  CsvSink(const CsvSink&) = delete;
  CsvSink& operator=(const CsvSink&) = delete;
  void on_row(std::int64_t k, double t, const Vec12& x, const ControlOutput& c) override;
  void on_sample(std::int64_t k, double t, const Vec12& x, const ControlOutput& c,
                 const LayerRow& layers) override;
  /// Flushes, closes and renames the file into place.
  void finish();

 private:
  void flush();
  std::filesystem::path path_, tmp_;
  std::FILE* file_ = nullptr;
  fmt::memory_buffer buf_;
  bool has_surface_, has_gains_;
  LayerRow layers_;
  std::int64_t every_ = 1, row_ = 0;
  std::vector<double> values_;
  std::vector<bool> blank_;
};

/// A fresh temporary name beside `path` (`path.partial-<pid>-<n>`).
[[nodiscard]] std::filesystem::path partial_name(const std::filesystem::path& path);

/// Writes `text` to `path` atomically (temporary file + rename). Throws std::runtime_error.
void write_file_atomic(const std::filesystem::path& path, const std::string& text);

struct RunInfo {
  std::string scenario_name;
  std::string source;
  std::string version;
};

/// summary.json (docs/metrics.md#outputs-of-a-run) as text.
[[nodiscard]] std::string summary_json(const Scenario& sc, const RunResult& r, const RunInfo& info);

/// The resolved scenario as a JSON value (text), for embedding.
[[nodiscard]] std::string scenario_json(const Scenario& sc);

}  // namespace quadtwist
