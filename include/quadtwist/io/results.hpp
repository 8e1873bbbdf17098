// quadtwist — the outputs of a run (SPEC §7): timeseries.csv, summary.json, scenario.yaml.
// Every file is written under a temporary name and renamed when complete, so a crash or a
// kill never leaves a partial file that looks complete.
#pragma once

#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "quadtwist/sim/simulator.hpp"

namespace quadtwist {

/// The SPEC §7 columns, then the extras (raw eq. 2 commands, floored u_p).
[[nodiscard]] const std::vector<std::string>& timeseries_columns();

/// Streams rows to `DIR/timeseries.csv` through a `.partial` file and a fixed-size buffer.
/// Doubles are printed in the shortest form that round-trips exactly.
class CsvSink final : public RowSink {
 public:
  CsvSink(const std::filesystem::path& path, bool has_surface, bool has_gains);
  ~CsvSink() override;
  CsvSink(const CsvSink&) = delete;
  CsvSink& operator=(const CsvSink&) = delete;
  void on_row(std::int64_t k, double t, const Vec12& x, const ControlOutput& c) override;
  /// Flushes, closes and renames the file into place.
  void finish();

 private:
  void flush();
  std::filesystem::path path_, tmp_;
  std::FILE* file_ = nullptr;
  fmt::memory_buffer buf_;
  bool has_surface_, has_gains_;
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

/// summary.json (SPEC §7) as text.
[[nodiscard]] std::string summary_json(const Scenario& sc, const RunResult& r, const RunInfo& info);

/// The resolved scenario as a JSON value (text), for embedding.
[[nodiscard]] std::string scenario_json(const Scenario& sc);

}  // namespace quadtwist
