// quadtwist — a run's time series in memory (io/series.hpp).
#include "quadtwist/io/series.hpp"

#include <fmt/format.h>

#include <charconv>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string_view>

#include "csv_row.hpp"

namespace quadtwist {

namespace fs = std::filesystem;

const std::vector<double>* SeriesColumns::column(const std::string& name) const noexcept {
  for (std::size_t i = 0; i < names.size() && i < values.size(); ++i) {
    if (names[i] == name) return &values[i];
  }
  return nullptr;
}

std::string SeriesColumns::header_line() const {
  std::string h;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i) h += ',';
    h += names[i];
  }
  return h;
}

std::string SeriesColumns::row_line(std::size_t row) const {
  const std::size_t n = values.size();
  std::vector<double> v(n);
  for (std::size_t c = 0; c < n; ++c) v[c] = values[c][row];
  std::vector<bool> b(n, false);  // `blank` may be left empty: no blank column
  for (std::size_t c = 0; c < n && c < blank.size(); ++c) b[c] = blank[c];
  fmt::memory_buffer buf;
  detail::append_csv_values(buf, v.data(), b, n);
  return fmt::to_string(buf);
}

namespace {

/// The cells of one line (views into it).
void split_cells(std::string_view line, std::vector<std::string_view>& cells) {
  cells.clear();
  std::size_t from = 0;
  for (std::size_t at; (at = line.find(',', from)) != std::string_view::npos; from = at + 1)
    cells.push_back(line.substr(from, at - from));
  cells.push_back(line.substr(from));
}

}  // namespace

SeriesColumns read_series(const fs::path& csv) {
  std::ifstream in(csv, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("cannot read {}", csv.string()));
  SeriesColumns s;
  std::string line;
  std::vector<std::string_view> cells;
  std::vector<bool> any_value;
  bool header = true;
  std::size_t line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    split_cells(line, cells);
    if (header) {
      for (std::string_view c : cells) s.names.emplace_back(c);
      s.values.resize(s.names.size());
      any_value.assign(s.names.size(), false);
      header = false;
      continue;
    }
    if (cells.size() != s.names.size()) {
      throw std::runtime_error(fmt::format("{} line {}: {} cells, the header has {}", csv.string(),
                                           line_no, cells.size(), s.names.size()));
    }
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const std::string_view cell = cells[c];
      double v = std::numeric_limits<double>::quiet_NaN();
      if (!cell.empty()) {
        // from_chars is exact: the shortest round-trip text gives back the double written.
        const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
        if (ec != std::errc() || end != cell.data() + cell.size()) {
          throw std::runtime_error(fmt::format("{} line {}, column {}: '{}' is not a number",
                                               csv.string(), line_no, s.names[c], cell));
        }
        any_value[c] = true;
      }
      s.values[c].push_back(v);
    }
  }
  s.blank.assign(s.names.size(), false);
  for (std::size_t c = 0; c < s.names.size(); ++c) s.blank[c] = !any_value[c];
  return s;
}

}  // namespace quadtwist
