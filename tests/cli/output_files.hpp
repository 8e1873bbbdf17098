// Helpers shared by the scenario-I/O and CLI tests: temporary directories, writing inputs,
// reading the outputs of a run (summary.json, timeseries.csv) and comparing JSON numbers.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "test_util.hpp"

namespace quadtwist::test {

/// A fresh empty directory, removed when the object goes out of scope.
class TempDir {
 public:
  explicit TempDir(const std::string& name) : path_(fresh_dir(name)) {}
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  [[nodiscard]] std::filesystem::path operator/(const std::string& leaf) const {
    return path_ / leaf;
  }

 private:
  std::filesystem::path path_;
};

inline void write_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

/// Single-quoted for the shell (the paths used here never contain a quote).
inline std::string q(const std::filesystem::path& p) {
  std::string s(1, '\'');
  s.append(p.string());
  s.push_back('\'');
  return s;
}

/// Names of the entries of `dir` (empty if it does not exist).
inline std::set<std::string> list_dir(const std::filesystem::path& dir) {
  std::set<std::string> names;
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    names.insert(e.path().filename().string());
  }
  return names;
}

inline std::size_t count_char(const std::string& s, char c) {
  return static_cast<std::size_t>(std::count(s.begin(), s.end(), c));
}

inline bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

inline nlohmann::json read_json(const std::filesystem::path& p) {
  return nlohmann::json::parse(read_text(p));
}

inline std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char ch : line) {
    if (ch == sep) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += ch;
    }
  }
  out.push_back(cur);
  return out;
}

inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  [[nodiscard]] std::size_t col(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    return it == header.end() ? header.size() : static_cast<std::size_t>(it - header.begin());
  }
};

inline Csv read_csv(const std::filesystem::path& p) {
  Csv csv;
  const std::vector<std::string> lines = lines_of(read_text(p));
  if (lines.empty()) return csv;
  csv.header = split(lines[0], ',');
  for (std::size_t i = 1; i < lines.size(); ++i) csv.rows.push_back(split(lines[i], ','));
  return csv;
}

/// Parses a whole CSV field as a double; false if it is not exactly one number.
inline bool parse_double(const std::string& s, double& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

/// The docs/metrics.md#outputs-of-a-run required columns, in order.
inline std::vector<std::string> spec_columns() {
  std::vector<std::string> c = {"t",   "x",   "y",     "z",       "phi",    "theta", "psi",
                                "vx",  "vy",  "vz",    "dphi",    "dtheta", "dpsi",  "x_d",
                                "y_d", "z_d", "phi_d", "theta_d", "psi_d",  "e_p",   "tilt_deg",
                                "u1",  "u2",  "u3",    "u4"};
  for (const char* prefix : {"s_", "lambda1_", "lambda2_"}) {
    for (const char* a : {"x", "y", "z", "phi", "theta", "psi"})
      c.push_back(std::string(prefix) + a);
  }
  return c;
}

/// Every number of `actual` equals the one of `expected` at the same place to 1e-9 relative
/// or 1e-12 absolute; every other value (null, string, bool) is equal; same keys.
inline void expect_json_near(const nlohmann::json& expected, const nlohmann::json& actual,
                             const std::string& where) {
  if (expected.is_number()) {
    ASSERT_TRUE(actual.is_number()) << where << ": expected a number, got " << actual.dump();
    const double e = expected.get<double>(), a = actual.get<double>();
    const double tol = std::max(1e-12, 1e-9 * std::abs(e));
    EXPECT_NEAR(a, e, tol) << where;
    return;
  }
  if (expected.is_object()) {
    ASSERT_TRUE(actual.is_object()) << where << ": expected an object, got " << actual.dump();
    for (const auto& [k, v] : expected.items()) {
      ASSERT_TRUE(actual.contains(k)) << where << "." << k << " is missing";
      expect_json_near(v, actual.at(k), where + "." + k);
    }
    for (const auto& [k, v] : actual.items()) {
      EXPECT_TRUE(expected.contains(k)) << where << "." << k << " is new: " << v.dump();
    }
    return;
  }
  if (expected.is_array()) {
    ASSERT_TRUE(actual.is_array()) << where;
    ASSERT_EQ(actual.size(), expected.size()) << where;
    for (std::size_t i = 0; i < expected.size(); ++i) {
      expect_json_near(expected[i], actual[i], where + "[" + std::to_string(i) + "]");
    }
    return;
  }
  EXPECT_EQ(actual, expected) << where;
}

}  // namespace quadtwist::test
