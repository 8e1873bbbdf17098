#include "csv.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>

#include "quadtwist/io/scenario_io.hpp"

namespace quadtwist::html::detail {

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.push_back(std::move(cell));
      cell.clear();
    } else if (c != '\r') {
      cell += c;
    }
  }
  cells.push_back(std::move(cell));
  return cells;
}

double parse(const std::string& s) {
  double v = std::numeric_limits<double>::quiet_NaN();
  if (s.empty()) return v;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size())
    return std::numeric_limits<double>::quiet_NaN();
  return v;
}

}  // namespace

int CsvText::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

CsvText read_csv_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  if (!in || !std::getline(in, line))
    throw InputError(file.string(), "", "cannot read the CSV header");
  CsvText t;
  t.header = split(line);
  while (std::getline(in, line)) {
    if (line.empty() || line == "\r") continue;
    auto row = split(line);
    row.resize(t.header.size());
    t.rows.push_back(std::move(row));
  }
  return t;
}

std::map<std::string, std::vector<double>> read_csv_columns(const std::filesystem::path& file,
                                                            const std::vector<std::string>& wanted,
                                                            std::vector<std::string>& order) {
  std::ifstream in(file);
  std::string line;
  if (!in || !std::getline(in, line))
    throw InputError(file.string(), "", "cannot read the CSV header");
  const auto header = split(line);
  std::vector<std::pair<std::size_t, std::vector<double>*>> take;
  std::map<std::string, std::vector<double>> out;
  order.clear();
  for (const auto& w : wanted) {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == w) {
        order.push_back(w);
        take.emplace_back(i, &out[w]);
        break;
      }
    }
  }
  std::vector<std::size_t> starts;
  while (std::getline(in, line)) {
    if (line.empty() || line == "\r") continue;
    // Cell boundaries without copying the row (numeric files have no quotes).
    starts.clear();
    starts.push_back(0);
    for (std::size_t i = 0; i < line.size(); ++i)
      if (line[i] == ',') starts.push_back(i + 1);
    for (auto& [col, vec] : take) {
      if (col >= starts.size()) {
        vec->push_back(std::numeric_limits<double>::quiet_NaN());
        continue;
      }
      std::size_t b = starts[col];
      std::size_t e = col + 1 < starts.size() ? starts[col + 1] - 1 : line.size();
      while (e > b && (line[e - 1] == '\r' || line[e - 1] == ' ')) --e;
      vec->push_back(parse(line.substr(b, e - b)));
    }
  }
  return out;
}

}  // namespace quadtwist::html::detail
