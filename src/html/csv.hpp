// Reading the CSV files quadtwist writes (header row, comma-separated, no embedded commas
// except inside double quotes) for report.html.
#pragma once

#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace quadtwist::html::detail {

struct CsvText {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;               ///< each padded to header.size()
  [[nodiscard]] int column(const std::string& name) const;  ///< -1 if absent
};

/// Every cell as text; throws quadtwist::InputError naming the file on a missing header.
CsvText read_csv_text(const std::filesystem::path& file);

/// The listed columns that the file has, parsed as doubles (empty or non-numeric → NaN),
/// in file order of `wanted`; `order` receives the names found.
std::map<std::string, std::vector<double>> read_csv_columns(const std::filesystem::path& file,
                                                            const std::vector<std::string>& wanted,
                                                            std::vector<std::string>& order);

}  // namespace quadtwist::html::detail
