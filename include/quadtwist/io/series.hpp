// quadtwist — a run's time series in memory, column by column (docs/figures.md#from-memory):
// the values `timeseries.csv` holds (docs/metrics.md#outputs-of-a-run), for drawing figures
// without writing or reading the file. The CSV's numbers are the shortest form that
// round-trips, so reading a file quadtwist wrote gives back exactly these doubles, and
// formatting a row gives back exactly its line.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace quadtwist {

/// The columns of a time series: the CSV's header names and, per column, one double per row.
///
/// Memory: rows × columns × 8 bytes (plus the names). A 30 s run logged at 1 kHz with the
/// 46 base columns holds 30 000 × 46 × 8 B ≈ 11 MB; the realistic-world layers add up to
/// 27 columns.
struct SeriesColumns {
  std::vector<std::string> names;           ///< the CSV header, in order
  std::vector<std::vector<double>> values;  ///< values[c][row]; every column has rows() values
  /// Columns written as empty cells: the quantities a controller does not have (s, λ). Their
  /// values are NaN. Any other NaN is written `nan`, as the CSV writer does.
  std::vector<bool> blank;

  [[nodiscard]] std::size_t rows() const noexcept {
    return values.empty() ? 0 : values.front().size();
  }
  [[nodiscard]] std::size_t columns() const noexcept { return names.size(); }
  /// rows() × columns() × 8: the bytes the values take.
  [[nodiscard]] std::size_t value_bytes() const noexcept {
    return rows() * columns() * sizeof(double);
  }
  /// The column of that name, or null.
  [[nodiscard]] const std::vector<double>* column(const std::string& name) const noexcept;
  /// The header line, without the newline: the names joined by commas.
  [[nodiscard]] std::string header_line() const;
  /// Row `row` as the CSV line `timeseries.csv` holds for it, without the newline.
  [[nodiscard]] std::string row_line(std::size_t row) const;
};

/// Reads a `timeseries.csv` (any header: the columns are those of the file). An empty cell is
/// NaN; a column whose every cell is empty is blank. Throws std::runtime_error naming the file
/// when it cannot be read or a cell is not a number.
[[nodiscard]] SeriesColumns read_series(const std::filesystem::path& csv);

}  // namespace quadtwist
